// The small rules of the layout: how far from the keys a click still adds a key, and how much presentation mode
// may scale the UI in a given window.
import { describe, expect, it } from 'vitest';
import { withinReach } from '../../web/scene/KeyPicker';
import { uiScale } from '../../web/ui/editor/PresentationMode';

describe('withinReach', () => {
  const box = [-5, -2, 5, 2]; // keys spread 10 along x, 4 along z
  it('takes a click near the keys, as far out as they spread', () => {
    expect(withinReach(0, 0, box)).toBe(true);
    expect(withinReach(14.9, 0, box)).toBe(true);
    expect(withinReach(0, 11.9, box)).toBe(true);
  });
  it('takes a click far beyond the keys (near the horizon) as a miss', () => {
    expect(withinReach(15.1, 0, box)).toBe(false);
    expect(withinReach(0, -12.5, box)).toBe(false);
  });
  it('reaches at least 4 units from a single key', () => {
    expect(withinReach(3.9, 0, [0, 0, 0, 0])).toBe(true);
    expect(withinReach(4.1, 0, [0, 0, 0, 0])).toBe(false);
  });
});

describe('uiScale', () => {
  it('is the preferred scale where the window is large enough', () => {
    expect(uiScale(1.5, 1920, 1080)).toBe(1.5);
    expect(uiScale(2, 1920, 1080)).toBeCloseTo(2, 6);
  });
  it('shrinks so that the UI keeps enough of its own pixels, never below 1', () => {
    expect(uiScale(2, 1280, 800)).toBeCloseTo(800 / 520, 6);
    expect(uiScale(2, 1000, 1400)).toBeCloseTo(1000 / 560, 6);
    expect(uiScale(1.5, 960, 540)).toBeCloseTo(540 / 520, 6);
    expect(uiScale(1.5, 390, 844)).toBe(1);
  });
});
