// How each method looks wherever methods are compared (paths, ghosts, legend, plots): a colour from the
// Okabe–Ito palette (told apart with any colour vision) plus a dash pattern and a marker shape, so that
// no method is recognised by its colour alone.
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
  readonly shape: MarkerShape;
}

function style(color: number, dash: MethodStyle['dash'], plotDash: number[], shape: MarkerShape): MethodStyle {
  return { color, css: `#${color.toString(16).padStart(6, '0')}`, dash, plotDash, shape };
}

export const POSITION_STYLES: Readonly<Record<PositionMethod, MethodStyle>> = {
  linear: style(0xe69f00, null, [], 'square'), // orange
  hermite: style(0x56b4e9, { size: 0.5, gap: 0.18 }, [10, 4], 'circle'), // sky blue
  bezier: style(0x009e73, { size: 0.22, gap: 0.16 }, [5, 4], 'triangle'), // bluish green
  bspline: style(0xf0e442, { size: 0.08, gap: 0.14 }, [2, 4], 'diamond'), // yellow
  'bspline-interpolating': style(0xcc79a7, { size: 0.6, gap: 0.14 }, [12, 3, 2, 3], 'star'), // reddish purple
};

export const ORIENTATION_STYLES: Readonly<Record<OrientationMethod, MethodStyle>> = {
  none: style(0xbbbbbb, null, [2, 3], 'cross'), // grey: nothing is interpolated
  euler: style(0xd55e00, null, [8, 4], 'ring'), // vermillion: the one that misbehaves
  slerp: style(0x3d9bdb, null, [], 'hexagon'), // Okabe–Ito blue (0072b2), lightened to read on the dark stage
};
