// The tests' seeded PRNG is the app's own (the crowd uses it too): one implementation.
export { mulberry32 } from '../../web/core/mulberry32';
