// Key labels never overlap (web/scene/LabelDeclutter.ts): each keeps its full text where it fits, else its short
// text, else it is hidden; the lower of two gives way, the selected key's label never does. Nor do they meet the
// boxes TagPlacement puts among them: a label gives way to a tag (compare mode's method names) or a fixed box (the
// construction's values); a tag rises over the selected label, the fixed boxes and the tags it meets.
import { describe, expect, it } from 'vitest';
import { LABEL_FULL, LABEL_HIDDEN, LABEL_SHORT, LabelDeclutter } from '../../web/scene/LabelDeclutter';
import { TagPlacement, type FixedBoxes, type TagBoxes } from '../../web/scene/TagPlacement';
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

type Tag = { x: number; y: number; width: number; height: number };

/** Boxes in the declutter's layout (bottom centre, width, height). */
function boxesOf(tags: Tag[]): FixedBoxes {
  return { x: tags.map((t) => t.x), y: tags.map((t) => t.y), width: tags.map((t) => t.width), height: tags.map((t) => t.height), count: tags.length };
}

/**
 * The declutter of `boxes` (labels, H high) among `tags` and `fixed` boxes in a view free from `top` down: each
 * label's state, each tag's lift.
 */
function runWithTags(boxes: { x: number; y: number; full?: number; short?: number }[], tags: Tag[], first = -1, d = new LabelDeclutter(), top = 0, fixed: Tag[] = [], viewWidth = 1e6) {
  const tagBoxes: TagBoxes = { ...boxesOf(tags), top, left: 0, right: viewWidth };
  const placement = new TagPlacement(tagBoxes, boxesOf(fixed));
  const state = d.run(boxes.map((b) => b.x), boxes.map((b) => b.y), boxes.map((b) => b.full ?? 60), boxes.map((b) => b.short ?? 16), boxes.length, H, first, placement);
  const of = (values: Float64Array) => Array.from(values.subarray(0, tags.length));
  return { state: Array.from(state.subarray(0, boxes.length)), lift: of(placement.lift), shift: of(placement.shift) };
}

/** Whether two boxes given by bottom centre, width and height overlap (or come closer than `gap` side by side). */
function meet(a: Tag, b: Tag, gap = 0): boolean {
  return Math.abs(a.x - b.x) < (a.width + b.width) / 2 + gap && a.y - a.height < b.y && b.y - b.height < a.y;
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

  it('shortens or hides a label that would meet a tag, and leaves the tag where it hangs', () => {
    const tag = { x: 100, y: 100, width: 120, height: 18 };
    // Label 1 runs into the tag's right end when full (60 wide), not when short; label 2 sits under the tag's middle.
    const { state, lift } = runWithTags([{ x: 180, y: 105 }, { x: 100, y: 95 }, { x: 400, y: 100 }], [tag]);
    expect(state).toEqual([LABEL_SHORT, LABEL_HIDDEN, LABEL_FULL]);
    expect(lift).toEqual([0]);
  });

  it('raises a tag over the selected label (kept whole), clear of the tags beside it', () => {
    // The selected label at (100, 100); tag 0 hangs on it, tag 1 hangs just above where tag 0 would rise to.
    const tags = [{ x: 100, y: 104, width: 120, height: 18 }, { x: 150, y: 76, width: 100, height: 18 }];
    const { state, lift } = runWithTags([{ x: 100, y: 100 }], tags, 0);
    expect(state).toEqual([LABEL_FULL]);
    expect(lift[1]).toBe(0);
    // Over the label (top 80) it would meet tag 1 (58 to 76): it rises over that too, to 2 px above it.
    expect(lift[0]).toBeCloseTo(104 - (76 - 18 - 2), 9);
  });

  it('raises a tag off the lower tag it meets (a line-up seen from far), the lower one staying where it hangs', () => {
    // Three tags of one line-up 40 px apart but 100 wide, the middle one 15 px higher (the line-up's stagger).
    const tags = [{ x: 100, y: 100, width: 100, height: 18 }, { x: 140, y: 85, width: 100, height: 18 }, { x: 180, y: 100, width: 100, height: 18 }];
    const { lift } = runWithTags([], tags);
    expect(lift[0]).toBe(0);
    // The lowest first: tag 2 meets tag 0 beside it and rises over it (top 82), to 2 px above; then tag 1, which
    // met tag 0 too, rises over tag 0 and then over tag 2 (62 to 80).
    expect(lift[2]).toBeCloseTo(100 - (82 - 2), 9);
    expect(lift[1]).toBeCloseTo(85 - (62 - 2), 9);
  });

  it('shortens or hides a label that would meet a fixed box (a construction value), and raises a tag off one', () => {
    const value = { x: 100, y: 100, width: 50, height: 18 };
    // Label 0 meets the value's right end when full, not when short; label 1 sits on it; label 2 is far.
    const { state, lift } = runWithTags([{ x: 150, y: 104 }, { x: 100, y: 96 }, { x: 400, y: 100 }], [{ x: 100, y: 110, width: 120, height: 18 }], -1, new LabelDeclutter(), 0, [value]);
    expect(state).toEqual([LABEL_SHORT, LABEL_HIDDEN, LABEL_FULL]);
    // The tag hangs over the value (82 to 100 against 92 to 110): it rises to 2 px above it.
    expect(lift[0]).toBeCloseTo(110 - (82 - 2), 9);
  });

  it('moves a tag that would run off the view sideways into it, and centres one wider than the view', () => {
    const tags = [{ x: 20, y: 100, width: 100, height: 18 }, { x: 380, y: 100, width: 100, height: 18 }, { x: 200, y: 60, width: 500, height: 18 }];
    expect(runWithTags([], tags, -1, new LabelDeclutter(), 0, [], 400).shift).toEqual([30, -30, 0]);
    // Moved in (0 to 100), the first one meets a label at 100 that it would have cleared where it hung (-30 to 70).
    const { state } = runWithTags([{ x: 100, y: 100, full: 30, short: 10 }], [tags[0]], -1, new LabelDeclutter(), 0, [], 400);
    expect(state).toEqual([LABEL_HIDDEN]);
  });

  it('lowers a tag that would hang above the free view (under the notes) to just under its top, clear of the tags there', () => {
    // Tag 0 hangs 10 px into the notes (top 50); tag 1 hangs just under the top where tag 0 comes down.
    const tags = [{ x: 100, y: 58, width: 100, height: 18 }, { x: 120, y: 75, width: 100, height: 18 }];
    const { lift } = runWithTags([], tags, -1, new LabelDeclutter(), 50);
    expect(lift[1]).toBe(0);
    expect(lift[0]).toBeCloseTo(58 - (75 + 2 + 18), 9);
  });

  it('lowers a tag under the selected label where rising would take it above the free view', () => {
    // The label's top is at 80: a tag 18 high rising over it would reach 60, above the free view's top (70).
    const tags = [{ x: 100, y: 104, width: 120, height: 18 }];
    expect(runWithTags([{ x: 100, y: 100 }], tags, 0, new LabelDeclutter(), 50).lift[0]).toBeCloseTo(104 - 78, 9);
    const { state, lift } = runWithTags([{ x: 100, y: 100 }], tags, 0, new LabelDeclutter(), 70);
    expect(state).toEqual([LABEL_FULL]);
    expect(lift[0]).toBeCloseTo(104 - (100 + 2 + 18), 9);
  });

  it('leaves out a tag off screen (x NaN), and places the same labels again when only the tags moved', () => {
    const d = new LabelDeclutter();
    const labels = [{ x: 100, y: 100 }];
    expect(runWithTags(labels, [{ x: NaN, y: 100, width: 120, height: 18 }], -1, d).state).toEqual([LABEL_FULL]);
    const x = [100];
    const tags = new TagPlacement({ x, y: [100], width: [120], height: [18], count: 1, top: 0, left: 0, right: 1000 });
    expect(Array.from(d.place([100], [100], [60], [16], H, tags).subarray(0, 1))).toEqual([LABEL_HIDDEN]);
    x[0] = 400;
    expect(Array.from(d.place([100], [100], [60], [16], H, tags).subarray(0, 1))).toEqual([LABEL_FULL]);
  });

  it('never shows a label over a tag or a fixed box, for random keys, line-ups of tags and values', () => {
    const rand = mulberry32(11);
    for (let trial = 0; trial < 200; trial++) {
      const count = 1 + Math.floor(rand() * 30);
      const spread = 100 + rand() * 600;
      const boxes = Array.from({ length: count }, () => ({ x: rand() * spread, y: rand() * spread * 0.6, full: 40 + rand() * 50, short: 12 + rand() * 12 }));
      const first = rand() < 0.6 ? Math.floor(rand() * count) : -1;
      // A line-up: side by side, every other one higher, as CompareGhosts hangs them; often over the selected label.
      const near = first >= 0 && rand() < 0.6 ? boxes[first] : null;
      const base = near ? { x: near.x - rand() * 150, y: near.y + (rand() - 0.5) * 30 } : { x: rand() * spread, y: rand() * spread * 0.6 };
      const spacing = 30 + rand() * 100;
      const tags = Array.from({ length: 1 + Math.floor(rand() * 5) }, (_, i) => ({ x: base.x + i * spacing, y: base.y - (i % 2) * 15, width: 70 + rand() * 60, height: 16 + rand() * 6 }));
      const top = rand() < 0.5 ? 0 : rand() * spread * 0.5;
      // Construction values beside points, often among the keys.
      const fixed = Array.from({ length: rand() < 0.5 ? 0 : Math.floor(rand() * 8) }, () => ({ x: rand() * spread, y: rand() * spread * 0.6, width: 30 + rand() * 30, height: 16 + rand() * 6 }));
      // The view ends a little after the keys' spread: a line-up at its edge moves in.
      const viewWidth = spread + 100;
      const { state, lift, shift } = runWithTags(boxes, tags, first, new LabelDeclutter(), top, fixed, viewWidth);
      const hung = tags.map((t, i) => ({ ...t, x: t.x + shift[i] }));
      const raised = hung.map((t, i) => ({ ...t, y: t.y - lift[i] }));
      raised.forEach((t, i) => {
        expect(t.y - t.height, `tag ${i} is under the free view's top`).toBeGreaterThanOrEqual(top - 1e-9);
        if (t.width <= viewWidth) expect(t.x - t.width / 2 >= -1e-9 && t.x + t.width / 2 <= viewWidth + 1e-9, `tag ${i} ${JSON.stringify(t)} is in the view`).toBe(true);
        expect(shift[i] === 0 || tags[i].x - t.width / 2 < 0 || tags[i].x + t.width / 2 > viewWidth, `tag ${i} moved sideways though it was in the view`).toBe(true);
      });
      if (first >= 0) expect(state[first]).toBe(LABEL_FULL);
      expectApart(boxes, state);
      boxes.forEach((b, i) => {
        if (state[i] === LABEL_HIDDEN) return;
        const box = { x: b.x, y: b.y, width: state[i] === LABEL_FULL ? b.full : b.short, height: H };
        for (const t of raised) expect(meet(box, t), `label ${i} ${JSON.stringify(box)} meets tag ${JSON.stringify(t)}`).toBe(false);
        if (i !== first) for (const f of fixed) expect(meet(box, f), `label ${i} ${JSON.stringify(box)} meets fixed box ${JSON.stringify(f)}`).toBe(false);
      });
      // No two tags meet, nor a tag the selected label; a tag moves only where it hung near one of them, and rises
      // only within the free view.
      const selected = first >= 0 ? { x: boxes[first].x, y: boxes[first].y, width: boxes[first].full, height: H } : null;
      raised.forEach((t, i) => {
        raised.forEach((o, j) => j !== i && expect(meet(t, o), `tag ${i} ${JSON.stringify(t)} meets tag ${j} ${JSON.stringify(o)}`).toBe(false));
        if (selected) expect(meet(t, selected), `tag ${i} meets the selected label`).toBe(false);
        for (const f of fixed) expect(meet(t, f), `tag ${i} meets fixed box ${JSON.stringify(f)}`).toBe(false);
        if (lift[i] > 0) expect(t.y - t.height).toBeGreaterThanOrEqual(top);
        if (lift[i] === 0) return;
        const crowded = (selected !== null && meet(selected, hung[i], 2)) || [...hung.filter((_, j) => j !== i), ...fixed].some((o) => meet(o, hung[i], 2));
        expect(crowded || hung[i].y - hung[i].height < top, `tag ${i} moved though it met nothing where it hangs, under the top`).toBe(true);
      });
    }
  });
});
