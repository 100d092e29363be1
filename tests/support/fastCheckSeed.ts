// One seed for every property test, so a CI run is reproducible; FC_SEED=<n> explores other cases.
import fc from 'fast-check';

const seed = Number(process.env.FC_SEED ?? 20261213);
fc.configureGlobal({ seed });
