/**
 * A weight to two decimals, rounded the same way on both sides of zero (half away from zero: ±0.125 → 0.13 and
 * −0.13), with a true minus sign and never "−0.00". A value within 1e-9 of a half counts as the half, so a
 * playhead a rounding error off s = 1/2 shows the weights of s = 1/2.
 */
export function weightText(w: number): string {
  const hundredths = Math.round(Math.abs(w) * 100 + 1e-7);
  const text = (hundredths / 100).toFixed(2);
  return hundredths === 0 || w >= 0 ? text : `\u2212${text}`;
}
