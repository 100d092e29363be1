// The numbers of the TCB and clamped formulas at one key, as the explainer shows them: the tangents themselves
// are the reference's (the core's to 1e-12), the factors are worked out here from the key's T, C, B and times.
import type { ReferenceTrack } from '../../core/ReferenceTrack';
import type { Vec3 } from '../../core/types';

export interface KeyTangents {
  /** The key's index. */
  readonly key: number;
  /** Tension, continuity, bias (0, 0, 0 when the key has none). */
  readonly tcb: Vec3;
  /** The formula's k = (1 − T)/(tᵢ₊₁ − tᵢ₋₁) at an inner key; null at an end key. */
  readonly k: number | null;
  /** Catmull-Rom's tangent cᵢ (what clamped limits per coordinate). */
  readonly catmullRom: Vec3;
  readonly leaving: Vec3;
  readonly arriving: Vec3;
}

/** Key `i`'s numbers in `reference` (per unit time). */
export function keyTangents(reference: ReferenceTrack, i: number): KeyTangents {
  const { times, positions } = reference;
  const last = times.length - 1;
  const a = Math.max(i - 1, 0);
  const b = Math.min(i + 1, last);
  const tcb = reference.track.keys[i].tcb ?? [0, 0, 0];
  const span = times[b] - times[a];
  const triple = (v: ArrayLike<number>): Vec3 => [v[0], v[1], v[2]];
  return {
    key: i,
    tcb: triple(tcb),
    k: i > 0 && i < last ? (1 - tcb[0]) / span : null,
    catmullRom: [(positions[b][0] - positions[a][0]) / span, (positions[b][1] - positions[a][1]) / span, (positions[b][2] - positions[a][2]) / span],
    leaving: triple(reference.tangents[i]),
    arriving: triple(reference.incomingTangents[i]),
  };
}
