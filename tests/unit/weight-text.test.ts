// The construction's and the basis plot's weights (web/scene/weightText.ts): symmetric rounding about zero.
import { describe, expect, it } from 'vitest';
import { hermiteBasis } from '../../web/core/basis';
import { weightText } from '../../web/scene/weightText';

describe('weightText', () => {
  it('rounds ±0.125 to 0.13 and −0.13, as it rounds every half: away from zero', () => {
    expect(weightText(0.125)).toBe('0.13');
    expect(weightText(-0.125)).toBe('\u22120.13');
    expect(weightText(0.375)).toBe('0.38');
    expect(weightText(-0.375)).toBe('\u22120.38');
    expect(weightText(1.005)).toBe('1.01');
    expect(weightText(-1.005)).toBe('\u22121.01');
  });

  it('gives x and −x the same digits for any x', () => {
    for (let i = 0; i <= 2000; i++) {
      const x = (i / 2000) * 1.3;
      const [plus, minus] = [weightText(x), weightText(-x)];
      expect(minus === plus || minus === `\u2212${plus}`, `${x}: ${plus} / ${minus}`).toBe(true);
    }
  });

  it('never shows −0.00, and shows 0, 1 and small numbers plainly', () => {
    expect(weightText(-0.001)).toBe('0.00');
    expect(weightText(-0)).toBe('0.00');
    expect(weightText(0)).toBe('0.00');
    expect(weightText(1)).toBe('1.00');
    expect(weightText(-0.2)).toBe('\u22120.20');
  });

  it('shows Hermite\'s tangent weights at s a rounding error off 1/2 as ±0.13', () => {
    for (const s of [0.5, 0.5 - 2e-16, 0.5 + 2e-16, 2.5000000000000004 - 2]) {
      const w = hermiteBasis(new Float64Array(4), s);
      expect([weightText(w[2]), weightText(w[3])]).toEqual(['0.13', '\u22120.13']);
    }
  });
});
