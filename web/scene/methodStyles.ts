// How each method looks wherever methods are compared (paths, ghosts, legend, plots): a colour told apart with
// normal vision and with protanopia or deuteranopia (tests/unit/method-colours.test.ts: lightness does the work
// that red–green cannot), plus a dash pattern and a marker shape, so that no method is recognised by colour alone.
import type { OrientationMethod, PositionMethod } from '../core/types';

export type MarkerShape = 'circle' | 'square' | 'triangle' | 'diamond' | 'star' | 'cross' | 'ring' | 'hexagon';

export interface MethodStyle {
  /** 0xRRGGBB, for three.js. */
  readonly color: number;
  /** The same colour for CSS and canvas. */
  readonly css: string;
  /** Dash and gap in world units on a 3D path; null for solid. */
  readonly dash: { readonly size: number; readonly gap: number } | null;
  /** Dash pattern in CSS pixels on a plot (and the legend swatch); empty for solid. */
  readonly plotDash: readonly number[];
  /** The legend's and tags' shape; a position method's ghost is the same shape in 3D (MARKER_SOLIDS). */
  readonly shape: MarkerShape;
}

/** The 3D marker of each 2D shape a position method has: circle → sphere, square → cube, and so on. */
export const MARKER_SOLIDS = { circle: 'sphere', square: 'cube', triangle: 'cone', diamond: 'octahedron', ring: 'torus' } as const;
export type MarkerSolid = (typeof MARKER_SOLIDS)[keyof typeof MARKER_SOLIDS];

function style(color: number, dash: MethodStyle['dash'], plotDash: number[], shape: MarkerShape): MethodStyle {
  return { color, css: `#${color.toString(16).padStart(6, '0')}`, dash, plotDash, shape };
}

export const POSITION_STYLES: Readonly<Record<PositionMethod, MethodStyle>> = {
  linear: style(0xd55e00, null, [], 'square'), // vermillion (dark for a dichromat, against the light yellow)
  hermite: style(0x5fc0f0, { size: 0.5, gap: 0.18 }, [10, 4], 'circle'), // sky blue
  bezier: style(0x7766ff, { size: 0.22, gap: 0.16 }, [5, 4], 'triangle'), // violet
  bspline: style(0xf0e442, { size: 0.08, gap: 0.14 }, [2, 4], 'diamond'), // yellow
  'bspline-interpolating': style(0x26b890, { size: 0.6, gap: 0.14 }, [12, 3, 2, 3], 'ring'), // green
};

export const ORIENTATION_STYLES: Readonly<Record<OrientationMethod, MethodStyle>> = {
  none: style(0xbbbbbb, null, [2, 3], 'cross'), // grey: nothing is interpolated
  euler: style(0xd55e00, null, [8, 4], 'star'), // vermillion: the one that misbehaves
  slerp: style(0x3d9bdb, null, [], 'hexagon'), // Okabe–Ito blue (0072b2), lightened to read on the dark stage
  squad: style(0x6633ff, { size: 0.3, gap: 0.12 }, [12, 3, 2, 3], 'diamond'), // violet: slerp's blue, apart in lightness and hue
};

/** Naive slerp (no check of the dot product's sign), beside slerp in the q and −q example: a warning yellow. */
export const NAIVE_SLERP_STYLE: MethodStyle = style(0xf0e442, null, [6, 3], 'triangle');

/**
 * The Hermite path with other tangents beside the track (Catmull-Rom beside tension or clamped tangents): Okabe–Ito
 * orange, far from the trajectory's sky blue for everyone; on the position plot a dash-dot unlike x, y and z.
 */
export const BESIDE_TANGENTS_STYLE: MethodStyle = style(0xe69f00, { size: 0.3, gap: 0.15 }, [12, 3, 2, 3], 'cross');

/**
 * The basis plot's four weights (key 1–4, or control point, or tangent): a palette of their own, unlike any
 * method's colour (so that "key 1" is never read as "linear"), light to dark so the order reads without hue too.
 */
export const BASIS_STYLES: readonly { readonly color: number; readonly css: string; readonly dash: readonly number[] }[] = [
  0xf4f7fb, 0xff9eb8, 0xc2a070, 0x7f8cff,
].map((color, k) => ({ color, css: `#${color.toString(16).padStart(6, '0')}`, dash: [[], [8, 4], [3, 3], [12, 3, 2, 3]][k] }));
