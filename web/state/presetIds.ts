// The examples by id, in menu order: what the menus and the clicker need at start. Their documents are built in
// presets.ts, which only the teaching views' chunk loads (an example opens with them).

/** Every example, in menu order (presets.ts builds them in this order). */
export const PRESET_IDS = [
  'bspline-loop', 'bezier-joints', 'euler-long-way', 'gimbal-lock', 'negated-quaternion',
  'tcb-tension', 'tcb-continuity', 'clamped-overshoot', 'squad-smooth', 'bend-speed',
] as const;

export type PresetId = (typeof PRESET_IDS)[number];
