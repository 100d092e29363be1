// `npm run bench`: the WASM batch sampler (SIMD and scalar) against the TS reference and three.js's
// AnimationMixer, one process, the same keys and the same work; then download sizes. Output is Markdown.
import { cpus } from 'node:os';
import { readFileSync } from 'node:fs';
import { loadCore, POSITION_METHODS, ORIENTATION_METHODS, type WasmCore } from '../web/core/index';
import { createBatch } from '../web/core/batches';
import type { Track } from '../web/core/types';
import { benchOffsets, benchTracks, KEYS_PER_TRACK, type MethodPair } from './benchTracks';
import { wasmContender, type Contender, type Prepared } from './contenders';
import { measureDragStep } from './dragStep';
import { measureHandover } from './handover';
import { DEFAULT_MEASURE, measureFrames, QUICK_MEASURE } from './measure';
import { referenceContender } from './referenceContender';
import { formatKiB, formatMs, formatRatio, markdownTable } from './report';
import { appJsSizes, wasmSizes } from './sizes';
import { threeContender } from './threeContender';

const root = process.env.BENCH_ROOT ?? process.cwd();
const SIZES = (process.env.BENCH_SIZES ?? '1000,10000,100000').split(',').map(Number);
const PAIR_SIZE = 10_000;
const MAIN_PAIR: MethodPair = { position: 'hermite', orientation: 'slerp' };
const CHECK_TRACKS = 1000;
const CHECK_TIME = 3.3;

const pairName = (p: MethodPair) => `${p.position} × ${p.orientation}`;

/** This machine, for the report. */
function machine(): string {
  const model = readFileSync('/proc/cpuinfo', 'utf8').match(/model name\s*:\s*(.*)/)?.[1] ?? cpus()[0]?.model ?? 'unknown';
  return `${cpus().length} cores (nproc), ${model}, Node ${process.version} (V8 ${process.versions.v8})`;
}

/** A contender's time: CPU ms per frame (the tables' figure), wall-clock ms per frame, frames timed. */
interface Run {
  ms: number;
  wallMs: number;
  frames: number;
}

/** Rounds per measurement: the machine may be shared, and interference only ever slows a round down. */
const ROUNDS = 3;
/** After a collection, time for V8's concurrent sweeping to finish before timing starts. */
const SETTLE_MS = 300;

/** A full collection of what the previous contender left (node --expose-gc), then a pause for the sweeper. */
async function settle(): Promise<void> {
  (globalThis as { gc?: () => void }).gc?.();
  await new Promise((resolve) => setTimeout(resolve, SETTLE_MS));
}

/**
 * Times each contender on the same tracks, one at a time (so no contender's heap, nor its collection, runs
 * during another's frames): prepared, ROUNDS rounds, disposed. Its time is its best round's median. Null for a
 * contender with no equivalent of the tracks' methods.
 */
async function runAll(contenders: readonly Contender[], tracks: readonly Track[], offsets: Float64Array, options = DEFAULT_MEASURE): Promise<(Run | null)[]> {
  const runs: (Run | null)[] = [];
  for (const contender of contenders) {
    if (!contender.supports(tracks[0])) {
      runs.push(null);
      continue;
    }
    let prepared: Prepared | null = contender.prepare(tracks, offsets);
    await settle();
    let best = null as Run | null;
    for (let round = 0; round < ROUNDS; round++) {
      const r = measureFrames(prepared.frame, round === 0 ? options : { ...options, warmupMs: 50 });
      const frames = (best?.frames ?? 0) + r.frames;
      best = best === null || r.cpuMs < best.ms ? { ms: r.cpuMs, wallMs: r.wallMs, frames } : { ms: best.ms, wallMs: best.wallMs, frames };
    }
    prepared.dispose();
    prepared = null;
    await settle();
    runs.push(best);
  }
  return runs;
}

/** Worst |WASM - reference| over the first tracks' matrices at one time (the bench measures equivalent work). */
function agreement(contender: Contender, tracks: readonly Track[], offsets: Float64Array): number {
  const few = tracks.slice(0, CHECK_TRACKS);
  const a = contender.prepare(few, offsets);
  const b = referenceContender.prepare(few, offsets);
  a.frame(CHECK_TIME);
  b.frame(CHECK_TIME);
  const pa = new Float64Array(16), pb = new Float64Array(16);
  let worst = 0;
  for (let i = 0; i < few.length; i++) {
    a.pose(i, pa);
    b.pose(i, pb);
    for (let k = 0; k < 16; k++) worst = Math.max(worst, Math.abs(pa[k] - pb[k]));
  }
  a.dispose();
  return worst;
}

const mposes = (n: number, ms: number) => (n / ms / 1000).toFixed(1);
const cell = (r: Run | null) => (r ? formatMs(r.ms) : '—');

async function main(): Promise<void> {
  const wasmDir = `${root}/public/wasm/`;
  const simdCore: WasmCore = await loadCore({ variant: 'simd', wasmBase: wasmDir });
  const scalarCore: WasmCore = await loadCore({ variant: 'scalar', wasmBase: wasmDir });
  const simd = wasmContender(simdCore, true);
  const scalar = wasmContender(scalarCore, false);
  const contenders = [simd, scalar, referenceContender, threeContender];

  console.log(`# Keyframe Studio benchmark\n\n${machine()}\n`);
  console.log([
    `${KEYS_PER_TRACK} keys per track, per-track time offsets, time advancing 1/60 s a frame, all looping.`,
    `Contenders run one at a time (prepared, a 0.3 s warm-up, ${ROUNDS} rounds, disposed, collected). A round's time is the median`,
    'over ≥20 frames and ≥0.5 s (the survey of every pair: ≥15 frames, ≥0.25 s) of the process\'s CPU time per frame (wall-clock',
    'beside it); the tables show each contender\'s best round. Both because the machine may be shared: CPU time leaves out other',
    'processes\' turns on the core, and interference only ever slows a round down. "frames timed" counts all rounds.',
  ].join('\n'));
  console.log('Scalar = keyframe-core.wasm (what an engine without SIMD runs); SIMD = keyframe-core-simd.wasm.\n');

  console.log(`## ${pairName(MAIN_PAIR)} (three.js: InterpolateSmooth + quaternion slerp, updateMatrix per object)\n`);
  const rows: string[][] = [];
  const ratios: string[][] = [];
  const summary = new Map<number, Record<string, Run | null>>();
  for (const n of SIZES) {
    const tracks = benchTracks(n, MAIN_PAIR);
    const offsets = benchOffsets(n);
    const results: Record<string, Run | null> = {};
    (await runAll(contenders, tracks, offsets)).forEach((r, i) => {
      results[contenders[i].name] = r;
      if (r) rows.push([n.toLocaleString('en'), contenders[i].name, formatMs(r.ms), formatMs(r.wallMs), mposes(n, r.ms), String(r.frames)]);
    });
    summary.set(n, results);
    const s = results[simd.name]!, sc = results[scalar.name]!, ts = results[referenceContender.name]!, three = results[threeContender.name]!;
    ratios.push([n.toLocaleString('en'), formatRatio(three.ms / s.ms), formatRatio(ts.ms / s.ms), formatRatio(three.ms / sc.ms), formatRatio(ts.ms / sc.ms), formatRatio(sc.ms / s.ms)]);
  }
  console.log(markdownTable(['tracks', 'sampler', 'ms / frame (CPU)', 'ms / frame (wall)', 'M poses / s', 'frames timed'], rows));
  console.log('\nSpeed-ups measured in this run (time of the other / time of the WASM batch):\n');
  console.log(markdownTable(['tracks', 'SIMD vs three.js', 'SIMD vs TS ref', 'scalar vs three.js', 'scalar vs TS ref', 'SIMD vs scalar'], ratios));

  const sample = benchTracks(CHECK_TRACKS, MAIN_PAIR);
  const sampleOffsets = benchOffsets(CHECK_TRACKS);
  console.log(`\nSame work: worst |WASM − TS reference| over ${CHECK_TRACKS} tracks' matrices at t = ${CHECK_TIME}: SIMD ${agreement(simd, sample, sampleOffsets).toExponential(1)}, scalar ${agreement(scalar, sample, sampleOffsets).toExponential(1)} (positions span ±10; float matrices).`);

  console.log(`\n## Every method pair at ${PAIR_SIZE.toLocaleString('en')} tracks (Hermite: Catmull-Rom tangents; Euler: XYZ)\n`);
  const pairRows: string[][] = [];
  const offsets = benchOffsets(PAIR_SIZE);
  for (const position of POSITION_METHODS) {
    for (const orientation of ORIENTATION_METHODS) {
      const pair: MethodPair = { position, orientation };
      const tracks = benchTracks(PAIR_SIZE, pair);
      const r = pairName(pair) === pairName(MAIN_PAIR) && SIZES.includes(PAIR_SIZE)
        ? contenders.map((c) => summary.get(PAIR_SIZE)![c.name])
        : await runAll(contenders, tracks, offsets, QUICK_MEASURE);
      const [s, sc, ts, three] = r;
      const vsThree = three ? formatRatio(three.ms / s!.ms) : '—';
      pairRows.push([pairName(pair), ...r.map(cell), vsThree, formatRatio(ts!.ms / s!.ms), formatRatio(sc!.ms / s!.ms)]);
    }
  }
  console.log(markdownTable(['pair', 'SIMD ms', 'scalar ms', 'TS ref ms', 'three.js ms', 'SIMD vs three', 'SIMD vs TS', 'SIMD vs scalar'], pairRows));
  console.log('\n(three.js has no keyframe track that interpolates Euler angles, nor Bézier or B-spline curves: "—".)');

  const handTracks = benchTracks(PAIR_SIZE, MAIN_PAIR);
  const batch = createBatch(simdCore, { loop: true, capacity: PAIR_SIZE });
  for (const track of handTracks) batch.add(track);
  batch.offsets.set(benchOffsets(PAIR_SIZE));
  const hand = measureHandover(batch, ROUNDS);
  batch.dispose();
  console.log(`\n## Into an InstancedMesh (${PAIR_SIZE.toLocaleString('en')} instances, SIMD)\n`);
  console.log(markdownTable(['per frame', 'ms (CPU)'], [
    ['sample only', formatMs(hand.sampleOnly)],
    ['sample + instanceMatrix.array.set(batch.matrices)', formatMs(hand.copy)],
    ['sample + instanceMatrix.array = batch.matrices (a view of WASM memory)', formatMs(hand.view)],
  ]));

  const dragKeys = Math.min(...SIZES, 1000);
  const drag = measureDragStep(simdCore, dragKeys, DEFAULT_MEASURE);
  console.log(`\n## Editing a ${dragKeys.toLocaleString('en')}-key document (SIMD core)\n`);
  console.log(markdownTable(['per step', 'ms (CPU)'], [
    ['drag step (store.preview of a moveKey: edit, canonical key, drag check, compile)', formatMs(drag.step)],
    ['the format\'s whole check alone (checkSavable: on load and at the end of a drag)', formatMs(drag.fullCheck)],
    ['the drag check alone (checkDragStep)', formatMs(drag.dragCheck)],
    ['the WASM compile alone (core.compile + dispose)', formatMs(drag.compile)],
  ]));
  console.log(`\nTarget: a drag step ≤ 0.5 ms at 1,000 keys: ${drag.step <= 0.5 ? 'yes' : 'NO'} (${formatMs(drag.step)} ms).`);

  console.log('\n## Sizes\n');
  const wasm = wasmSizes(wasmDir);
  const app = appJsSizes(`${root}/dist`);
  const sizeRows = wasm.map((f) => [f.name, formatKiB(f.bytes), formatKiB(f.gzipBytes)]);
  if (app) {
    const total = app.files.reduce((sum, f) => ({ bytes: sum.bytes + f.bytes, gzip: sum.gzip + f.gzipBytes }), { bytes: 0, gzip: 0 });
    const label = `app JS (dist/assets/*.js, ${app.files.length} file${app.files.length === 1 ? '' : 's'}, built ${app.built.toISOString().slice(0, 16)}Z)`;
    sizeRows.push([label, formatKiB(total.bytes), formatKiB(total.gzip)]);
  }
  console.log(markdownTable(['file', 'bytes', 'gzip -9'], sizeRows));
  if (!app) console.log('\ndist/ is missing (the app was not built): no app JS size. `npx vite build` makes it.');

  const target = summary.get(10_000);
  if (target) {
    const s = target[simd.name]!.ms, ts = target[referenceContender.name]!.ms, three = target[threeContender.name]!.ms;
    console.log(`\n## Targets at 10,000 tracks\n`);
    console.log(markdownTable(['target', 'measured', 'met'], [
      ['SIMD ≥ 20× three.js', formatRatio(three / s), three / s >= 20 ? 'yes' : 'NO'],
      ['SIMD ≥ 5× TS reference', formatRatio(ts / s), ts / s >= 5 ? 'yes' : 'NO'],
      ['SIMD < 0.5 ms a frame', `${formatMs(s)} ms`, s < 0.5 ? 'yes' : 'NO'],
    ]));
  }
  console.log(`\nWASM memory after the runs: ${(simdCore.memoryBytes / 2 ** 20).toFixed(0)} MiB (SIMD core), ${(scalarCore.memoryBytes / 2 ** 20).toFixed(0)} MiB (scalar core).`);
}

await main();
