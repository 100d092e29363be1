// The frame loop every contender runs through: warm up (so V8 has tiered the code up), then time frames with
// time advancing by 1/60 s each, as an app would. Each sample is timed in wall-clock and in this process's CPU
// time (process.cpuUsage, microseconds): on a shared machine a frame longer than a scheduler slice also counts
// other processes' time on the wall clock, never in CPU time. Frames shorter than SAMPLE_MS are timed a few in a
// row, so the timer calls stay a few percent of what they time.

/** What one contender does per frame: everything for all its tracks at `time`. */
export type Frame = (time: number) => void;

/** How long to warm up and to measure. */
export interface MeasureOptions {
  warmupMs: number;
  minFrames: number;
  minMs: number;
  maxFrames: number;
}

/** One round of the main runs: at least 20 frames and 0.5 s. */
export const DEFAULT_MEASURE: MeasureOptions = { warmupMs: 300, minFrames: 20, minMs: 500, maxFrames: 20_000 };
/** One round of the survey of every method pair: at least 15 frames and 0.25 s. */
export const QUICK_MEASURE: MeasureOptions = { warmupMs: 200, minFrames: 15, minMs: 250, maxFrames: 10_000 };

export const FRAME_SECONDS = 1 / 60;
/** Samples shorter than this group several frames. */
const SAMPLE_MS = 0.5;

/** Milliseconds per frame, median over the samples. */
export interface Timing {
  cpuMs: number;
  wallMs: number;
  frames: number;
}

/** The median of `values` (sorted in place). */
export function median(values: number[]): number {
  values.sort((a, b) => a - b);
  const mid = values.length >> 1;
  return values.length % 2 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
}

const cpuMs = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};

/** Runs `frame` at advancing times; returns the median CPU and wall milliseconds per frame. */
export function measureFrames(frame: Frame, options: MeasureOptions = DEFAULT_MEASURE): Timing {
  let f = 0;
  const warmStart = performance.now();
  while (performance.now() - warmStart < options.warmupMs || f < 3) frame(FRAME_SECONDS * f++);
  const perFrame = (performance.now() - warmStart) / f;
  const group = Math.max(1, Math.ceil(SAMPLE_MS / perFrame));
  const cpu: number[] = [];
  const wall: number[] = [];
  const start = performance.now();
  let frames = 0;
  while (frames < options.maxFrames && (frames < options.minFrames || performance.now() - start < options.minMs)) {
    const [w0, c0] = [performance.now(), cpuMs()];
    for (let k = 0; k < group; k++) frame(FRAME_SECONDS * f++);
    const [w1, c1] = [performance.now(), cpuMs()];
    wall.push((w1 - w0) / group);
    cpu.push((c1 - c0) / group);
    frames += group;
  }
  return { cpuMs: median(cpu), wallMs: median(wall), frames };
}
