// A document survives a link and a file: decode(encode(doc)) deep-equals canonicalize(doc).
import fc from 'fast-check';
import { zlibSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, type Key, type Quat, type Track, type Vec3,
} from '../../web/core/types';
import { SMALLEST_KEY_GAP } from '../../web/core/trackLimits';
import { encodeBase64url } from '../../web/state/persistence/base64url';
import { canonicalize } from '../../web/state/persistence/canonicalDocument';
import { decodeHash, encodeToHash, parseDocumentText, serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { MAX_MAGNITUDE, parseDocument } from '../../web/state/persistence/documentSchema';
import { type SavedDocument } from '../../web/state/persistence/savedDocument';
import { DEFAULT_VIEW, MAX_PLAYBACK_SPEED, MIN_PLAYBACK_SPEED } from '../../web/state/document/StudioDocument';
import { keysArb } from '../support/arbitraries';

const magnitudeArb = fc.double({ min: -MAX_MAGNITUDE, max: MAX_MAGNITUDE, noNaN: true });
/** Scene-sized numbers, the whole allowed range, the tiny, and the edges (including -0). */
const numberArb = fc.oneof(
  fc.double({ min: -10, max: 10, noNaN: true }),
  magnitudeArb,
  fc.double({ min: -1e-300, max: 1e-300, noNaN: true }),
  fc.constantFrom(0, -0, MAX_MAGNITUDE, -MAX_MAGNITUDE, 0.1 + 0.2),
);
const vec3Arb: fc.Arbitrary<Vec3> = fc.tuple(numberArb, numberArb, numberArb);
const quatArb: fc.Arbitrary<Quat> = fc.tuple(numberArb, numberArb, numberArb, numberArb).filter((q) => q.some((c) => c !== 0));

/** Keys at any increasing times in the allowed range, at least the smallest gap apart (a closer key is pushed on to it). */
function wideKeysArb(minKeys: number, maxKeys: number): fc.Arbitrary<Key[]> {
  return fc.integer({ min: minKeys, max: maxKeys }).chain((n) =>
    fc.tuple(
      fc.uniqueArray(magnitudeArb, { minLength: n, maxLength: n, comparator: 'SameValueZero' }),
      fc.array(fc.tuple(vec3Arb, quatArb), { minLength: n, maxLength: n }),
    ).map(([times, poses]) => {
      const sorted = [...times].sort((a, b) => a - b);
      sorted.forEach((t, i) => (sorted[i] = i > 0 ? Math.max(t, sorted[i - 1] + SMALLEST_KEY_GAP) : t));
      const within = sorted.filter((t) => t <= MAX_MAGNITUDE);
      return within.map((time, i) => ({ time, position: poses[i][0], rotation: poses[i][1] }));
    }));
}

function trackArb(minKeys: number, maxKeys: number): fc.Arbitrary<Track> {
  return fc.record({
    keys: fc.oneof(keysArb(minKeys, maxKeys), wideKeysArb(minKeys, maxKeys)),
    position: fc.constantFrom(...POSITION_METHODS),
    orientation: fc.constantFrom(...ORIENTATION_METHODS),
    tangents: fc.constantFrom(...TANGENT_MODES),
    eulerOrder: fc.constantFrom(...EULER_ORDERS),
  }, { requiredKeys: ['keys', 'position', 'orientation'] });
}

const viewArb = fc.record({
  showTrajectory: fc.boolean(),
  showKeys: fc.boolean(),
  showLabels: fc.boolean(),
  playbackSpeed: fc.double({ min: MIN_PLAYBACK_SPEED, max: MAX_PLAYBACK_SPEED, noNaN: true }),
  loop: fc.boolean(),
});
const cameraArb = fc.record({ position: vec3Arb, target: vec3Arb }).filter((c) => c.position.some((x, i) => x !== c.target[i]));
const modelArb = fc.record({ kind: fc.constant('builtin' as const), name: fc.stringMatching(/^[A-Za-z0-9_-]{1,64}$/) });

function documentArb(minKeys: number, maxKeys: number): fc.Arbitrary<SavedDocument> {
  return fc.record({
    v: fc.constant(1 as const),
    track: trackArb(minKeys, maxKeys),
    view: viewArb,
    camera: cameraArb,
    model: modelArb,
  }, { requiredKeys: ['v', 'track', 'view'] });
}

/** What a reader gets back: the canonical document, and no notes. */
const accepted = (doc: SavedDocument) => ({ ok: true, document: canonicalize(doc), notes: [] });

/** A pseudo-random generator with a fixed seed (mulberry32), so the measured lengths are stable. */
function seededRandom(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** An animation as a user makes one: n keys at t = 1 … n, within ±10, uniformly random unit rotations (Shoemake). */
function realisticDocument(n: number): SavedDocument {
  const random = seededRandom(n);
  const coordinate = () => (random() - 0.5) * 20;
  const keys = Array.from({ length: n }, (_, i): Key => {
    const [u, a, b] = [random(), 2 * Math.PI * random(), 2 * Math.PI * random()];
    const [s, c] = [Math.sqrt(1 - u), Math.sqrt(u)];
    return { time: i + 1, position: [coordinate(), coordinate(), coordinate()], rotation: [s * Math.sin(a), s * Math.cos(a), c * Math.sin(b), c * Math.cos(b)] };
  });
  return {
    v: 1,
    track: { keys, position: 'hermite', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'XYZ' },
    view: DEFAULT_VIEW,
    camera: { position: [coordinate(), coordinate(), coordinate()], target: [0, 0, 0] },
    model: { kind: 'builtin', name: 'airplane' },
  };
}

describe('link round trip', () => {
  it('is an identity on canonical documents (1–20 keys)', () => {
    fc.assert(fc.property(documentArb(1, 20), (doc) => {
      expect(decodeHash(encodeToHash(doc))).toEqual(accepted(doc));
    }), { numRuns: 500 });
  });

  it('is an identity on canonical documents (1–1000 keys)', () => {
    fc.assert(fc.property(documentArb(1, 1000), (doc) => {
      expect(decodeHash(encodeToHash(doc))).toEqual(accepted(doc));
    }), { numRuns: 15 });
  });

  it('is an identity for every method combination', () => {
    const doc = realisticDocument(7);
    for (const position of POSITION_METHODS) for (const orientation of ORIENTATION_METHODS) {
      for (const tangents of TANGENT_MODES) for (const eulerOrder of EULER_ORDERS) {
        const combination = { ...doc, track: { ...doc.track, position, orientation, tangents, eulerOrder } };
        expect(decodeHash(encodeToHash(combination))).toEqual(accepted(combination));
      }
    }
  });

  it('fits a typical 10-key animation in well under 2,000 characters', () => {
    const lengths = [10, 100, 1000].map((n) => {
      const doc = realisticDocument(n);
      const unrounded = encodeBase64url(zlibSync(new TextEncoder().encode(JSON.stringify(doc)), { level: 9 })).length + 3;
      console.log(`${n} keys: hash ${encodeToHash(doc).length} chars (${unrounded} without rounding)`);
      return encodeToHash(doc).length;
    });
    expect(lengths[0]).toBeLessThan(2000);
  });
});

describe('canonicalize', () => {
  it('is idempotent and its result is accepted as it is', () => {
    fc.assert(fc.property(documentArb(1, 20), (doc) => {
      const canonical = canonicalize(doc);
      expect(canonicalize(canonical)).toEqual(canonical);
      expect(parseDocument(canonical)).toEqual(accepted(doc));
    }), { numRuns: 300 });
  });

  it('drops fields that are not part of the format', () => {
    const doc = { ...realisticDocument(2), extra: true } as SavedDocument;
    expect(canonicalize(doc)).not.toHaveProperty('extra');
  });
});

describe('file round trip', () => {
  it('is an identity on canonical documents', () => {
    fc.assert(fc.property(documentArb(1, 20), (doc) => {
      expect(parseDocumentText(serializeDocument(doc))).toEqual(accepted(doc));
    }), { numRuns: 300 });
  });

  it('reads key by key, one line per number array', () => {
    const text = serializeDocument(realisticDocument(1));
    expect(text).toMatch(/^ {8}"position": \[-?[\d.]+, -?[\d.]+, -?[\d.]+\],$/m);
    expect(parseDocumentText(`\uFEFF${text}`)).toMatchObject({ ok: true });
  });
});
