// The method colours (web/scene/methodStyles.ts) stay apart for people with normal colour vision and with
// protanopia or deuteranopia (simulated at full severity): every pair of position methods, and every pair of
// orientation methods (naive slerp of the q and −q example among them), differs by at least ΔE*ab 30 (CIE76) and ΔE00 15 (CIEDE2000), and every colour stands
// out from the dark stage. The two rows are compared each on its own (the legend, paths and plots never mix them).
// The basis plot's weights have a palette of their own.
import { describe, expect, it } from 'vitest';
import { BASIS_STYLES, NAIVE_SLERP_STYLE, ORIENTATION_STYLES, POSITION_STYLES, type MethodStyle } from '../../web/scene/methodStyles';
import { deltaE2000, deltaE76, labOf, type Vision } from '../support/colourVision';

const VISIONS: readonly Vision[] = ['normal', 'protanopia', 'deuteranopia'];
const MIN_CIE76 = 30;
const MIN_CIEDE2000 = 15;
/** The stage's background (Stage.ts). */
const BACKGROUND = 0x161a21;

function pairs(styles: Readonly<Record<string, MethodStyle>>): { a: string; b: string; ca: number; cb: number }[] {
  const entries = Object.entries(styles);
  return entries.flatMap(([a, sa], i) => entries.slice(i + 1).map(([b, sb]) => ({ a, b, ca: sa.color, cb: sb.color })));
}

describe('the colour difference', () => {
  it('CIEDE2000 gives the published values of Sharma, Wu and Dalal (2005)', () => {
    expect(deltaE2000([50, 2.6772, -79.7751], [50, 0, -82.7485])).toBeCloseTo(2.0425, 4);
    expect(deltaE2000([50, 0, 0], [50, -1, 2])).toBeCloseTo(2.3669, 4);
    expect(deltaE2000([50, 2.5, 0], [73, 25, -18])).toBeCloseTo(27.1492, 4);
    expect(deltaE2000([2.0776, 0.0795, -1.135], [0.9033, -0.0636, -0.5514])).toBeCloseTo(0.9082, 4);
  });

  it('the simulation leaves greys grey and merges red with green for both dichromats', () => {
    for (const vision of VISIONS) expect(deltaE76(labOf(0x808080, vision), labOf(0x808080, 'normal'))).toBeLessThan(1);
    // A red and a green of about equal lightness, far apart for normal vision, close for protan and deutan.
    expect(deltaE76(labOf(0xb35900, 'normal'), labOf(0x5e8a00, 'normal'))).toBeGreaterThan(40);
    for (const vision of ['protanopia', 'deuteranopia'] as const) expect(deltaE76(labOf(0xb35900, vision), labOf(0x7f7f00, vision))).toBeLessThan(25);
  });
});

describe.each(VISIONS)('method colours with %s', (vision) => {
  it.each([...pairs(POSITION_STYLES), ...pairs({ ...ORIENTATION_STYLES, 'slerp-naive': NAIVE_SLERP_STYLE })])('$a and $b are told apart', ({ ca, cb }) => {
    const [p, q] = [labOf(ca, vision), labOf(cb, vision)];
    expect(deltaE76(p, q)).toBeGreaterThanOrEqual(MIN_CIE76);
    expect(deltaE2000(p, q)).toBeGreaterThanOrEqual(MIN_CIEDE2000);
  });

  it('every colour stands out from the stage', () => {
    for (const style of [...Object.values(POSITION_STYLES), ...Object.values(ORIENTATION_STYLES)]) {
      expect(deltaE76(labOf(style.color, vision), labOf(BACKGROUND, vision))).toBeGreaterThanOrEqual(40);
    }
  });

  it('the basis plot\'s four weights are apart from each other (ΔE*ab ≥ 20)', () => {
    for (let i = 0; i < BASIS_STYLES.length; i++) {
      for (let j = i + 1; j < BASIS_STYLES.length; j++) expect(deltaE76(labOf(BASIS_STYLES[i].color, vision), labOf(BASIS_STYLES[j].color, vision))).toBeGreaterThanOrEqual(20);
    }
  });
});

it('the basis plot does not reuse a method colour for keys 1–4 (ΔE*ab ≥ 20 from each position method)', () => {
  for (const weight of BASIS_STYLES) {
    for (const method of Object.values(POSITION_STYLES)) expect(deltaE76(labOf(weight.color, 'normal'), labOf(method.color, 'normal'))).toBeGreaterThanOrEqual(20);
  }
});
