// Key labels never overlap (web/scene/LabelDeclutter.ts): each keeps its full text where it fits, else its short
// text, else it is hidden; the lower of two gives way, the selected key's label never does.
import { describe, expect, it } from 'vitest';
import { LABEL_FULL, LABEL_HIDDEN, LABEL_SHORT, LabelDeclutter } from '../../web/scene/LabelDeclutter';
import { mulberry32 } from './random';

const H = 20;

function run(boxes: { x: number; y: number; full?: number; short?: number }[], first = -1) {
  const d = new LabelDeclutter();
  const state = d.run(boxes.map((b) => b.x), boxes.map((b) => b.y), boxes.map((b) => b.full ?? 60), boxes.map((b) => b.short ?? 16), boxes.length, H, first);
  return Array.from(state.subarray(0, boxes.length));
}

/** The shown boxes do not overlap (with their shown widths). */
function expectApart(boxes: { x: number; y: number; full: number; short: number }[], state: number[]): void {
  const shown = boxes.map((b, i) => ({ ...b, w: state[i] === LABEL_FULL ? b.full : b.short, s: state[i] })).filter((b) => b.s !== LABEL_HIDDEN);
  for (let i = 0; i < shown.length; i++) {
    for (let j = i + 1; j < shown.length; j++) {
      const [a, b] = [shown[i], shown[j]];
      const overlap = Math.abs(a.y - b.y) < H && Math.abs(a.x - b.x) < (a.w + b.w) / 2;
      expect(overlap, `${JSON.stringify(a)} ${JSON.stringify(b)}`).toBe(false);
    }
  }
}

describe('LabelDeclutter', () => {
  it('leaves labels that do not meet alone', () => {
    expect(run([{ x: 100, y: 100 }, { x: 300, y: 100 }, { x: 100, y: 200 }])).toEqual([LABEL_FULL, LABEL_FULL, LABEL_FULL]);
  });

  it('shortens the lower of two full labels that would overlap, and hides it when even the short one would', () => {
    // Key 2 hangs 10 px below key 1, 40 px to the right: full labels (60 wide) meet, the short one (16) fits.
    expect(run([{ x: 100, y: 100 }, { x: 140, y: 110 }])).toEqual([LABEL_FULL, LABEL_SHORT]);
    expect(run([{ x: 140, y: 110 }, { x: 100, y: 100 }])).toEqual([LABEL_SHORT, LABEL_FULL]);
    expect(run([{ x: 100, y: 100 }, { x: 110, y: 105 }])).toEqual([LABEL_FULL, LABEL_HIDDEN]);
  });

  it('gives the selected key\'s label its full text first, wherever it is', () => {
    expect(run([{ x: 100, y: 100 }, { x: 110, y: 105 }], 1)).toEqual([LABEL_HIDDEN, LABEL_FULL]);
  });

  it('hides a label behind the camera (x NaN)', () => {
    expect(run([{ x: NaN, y: 0 }, { x: 100, y: 100 }], 0)).toEqual([LABEL_HIDDEN, LABEL_FULL]);
  });

  it('never shows two overlapping labels, for random crowds of up to 1000 keys', () => {
    const rand = mulberry32(7);
    for (let trial = 0; trial < 60; trial++) {
      const count = 1 + Math.floor(rand() * (trial < 50 ? 80 : 1000));
      const spread = 50 + rand() * 1200;
      const boxes = Array.from({ length: count }, () => ({ x: rand() * spread, y: rand() * spread * 0.6, full: 40 + rand() * 50, short: 12 + rand() * 12 }));
      const first = rand() < 0.5 ? Math.floor(rand() * count) : -1;
      const state = run(boxes, first);
      expectApart(boxes, state);
      if (first >= 0) expect(state[first]).toBe(LABEL_FULL);
      // Greedy: every hidden label would meet a shown one even when short.
      boxes.forEach((b, i) => {
        if (state[i] !== LABEL_HIDDEN) return;
        const blocked = boxes.some((o, j) => state[j] !== LABEL_HIDDEN && Math.abs(o.y - b.y) < H && Math.abs(o.x - b.x) < (b.short + (state[j] === LABEL_FULL ? o.full : o.short)) / 2 + 2);
        expect(blocked, `label ${i} hidden without cause`).toBe(true);
      });
    }
  });

  it('keeps one label of 1000 keys at one spot, and every label of 1000 keys in a row far apart', () => {
    const spot = run(Array.from({ length: 1000 }, (_, i) => ({ x: 400 + (i % 3), y: 300 + (i % 5) })));
    expect(spot.filter((s) => s !== LABEL_HIDDEN)).toHaveLength(1);
    const row = run(Array.from({ length: 1000 }, (_, i) => ({ x: i * 70, y: 300 })));
    expect(row.every((s) => s === LABEL_FULL)).toBe(true);
  });
});
