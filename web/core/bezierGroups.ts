/** Keys a cubic Bézier group spans after its first: groups are keys 0–3, 3–6, … sharing their end keys. */
const CUBIC = 3;

/** One Bézier group: its first and last key; its degree is last - first (3, or less for a short last group). */
export interface BezierGroup {
  first: number;
  last: number;
}

/** Writes into `out` the group of segment `segment` (keys segment..segment+1) of a `keyCount`-key Bézier track, as the core groups them. */
export function bezierGroup(out: BezierGroup, segment: number, keyCount: number): BezierGroup {
  out.first = CUBIC * Math.floor(segment / CUBIC);
  out.last = Math.min(out.first + CUBIC, keyCount - 1);
  return out;
}

/** The group's curve parameter u in [0, 1] at `time` (clamped to the group's keys). */
export function bezierGroupParameter(group: BezierGroup, times: readonly number[], time: number): number {
  const t0 = times[group.first];
  const t1 = times[group.last];
  return (Math.min(Math.max(time, t0), t1) - t0) / (t1 - t0);
}

/** True when the curve passes through key `index`: a group's end (every third key and the last). */
export function bezierPassesThrough(index: number, keyCount: number): boolean {
  return index % CUBIC === 0 || index === keyCount - 1;
}
