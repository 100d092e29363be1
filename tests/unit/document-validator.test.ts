// The one validator: every reason code, where it points, and what an accepted document looks like.
import { zlibSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { encodeBase64url } from '../../web/state/persistence/base64url';
import { decodeHash, type LinkResult, MAX_DOCUMENT_BYTES, MAX_FILE_LENGTH, MAX_HASH_LENGTH, parseDocumentText } from '../../web/state/persistence/DocumentCodec';
import { ERROR_REASONS, type ErrorReason, type ReasonParams } from '../../web/state/persistence/documentReasons';
import { MAX_KEYS, parseDocument } from '../../web/state/persistence/documentSchema';
import { CURRENT_VERSION } from '../../web/state/persistence/savedDocument';
import { SMALLEST_KEY_GAP } from '../../web/core/trackLimits';
import { LECTURE_TANGENT_MODES, TANGENT_MODES } from '../../web/core/types';
import { reasonText } from '../../web/ui/documentMessages';
import { isStringId, Localizer } from '../../web/ui/strings';
import { DEFAULT_VIEW, MAX_PLAYBACK_SPEED, MIN_PLAYBACK_SPEED } from '../../web/state/document/StudioDocument';

type Json = Record<string, unknown>;

const key = (time: unknown, extra: Json = {}): Json => ({ time, position: [1, 2, 3], rotation: [0, 0, 0, 1], ...extra });
const track = (extra: Json = {}): Json => ({ keys: [key(1), key(2), key(3)], position: 'hermite', orientation: 'slerp', ...extra });
const doc = (extra: Json = {}): Json => ({ v: 1, track: track(), view: { ...DEFAULT_VIEW }, ...extra });
const withTrack = (extra: Json): Json => doc({ track: track(extra) });
/** A document whose key `index` has `extra` merged in. */
const withKey = (index: number, extra: Json): Json =>
  withTrack({ keys: [key(1), key(2), key(3)].map((k, i) => (i === index ? { ...k, ...extra } : k)) });
const hashOf = (text: string): string => `#d=${encodeBase64url(zlibSync(new TextEncoder().encode(text), { level: 9 }))}`;
const orbit = { position: [0, 5, 10], target: [0, 0, 0] };
/** The link of the bug report: Hermite keys at 0, 1e-310 and 1 s, which once opened and then posed NaN. */
const TOO_CLOSE_LINK = '#d=eNqNy7EKwzAMhOF3uVkFq930KsFDKIKKNHGQRaAYv3vpkNAMhXLb8X8NG4QJ4eN9gjRM-qqQoSFsVkgirKVaWFkgQyKmlAleYjyuzzh32gnr5cZnx3-5E7kSE_8g-bvEQ322UBCKmy57jvpUX9H7G9ZJRuA';

interface Case {
  name: string;
  result: () => LinkResult;
  reason: ErrorReason;
  path: string;
  params?: ReasonParams;
}
const parse = (json: unknown) => () => parseDocument(json);

const CASES: Case[] = [
  { name: 'a number', result: parse(42), reason: 'notADocument', path: '' },
  { name: 'null', result: parse(null), reason: 'notADocument', path: '' },
  { name: 'an array', result: parse([doc()]), reason: 'notADocument', path: '' },
  { name: 'a bare Track (no version 0 exists)', result: parse(track()), reason: 'notADocument', path: '' },
  { name: 'v as a string', result: parse(doc({ v: '1' })), reason: 'notADocument', path: '' },
  { name: 'v = 0', result: parse(doc({ v: 0 })), reason: 'notADocument', path: '' },
  { name: 'v = 1.5', result: parse(doc({ v: 1.5 })), reason: 'notADocument', path: '' },
  { name: 'an inherited v', result: parse(Object.create(doc())), reason: 'notADocument', path: '' },
  { name: 'v = CURRENT_VERSION + 1', result: parse({ v: CURRENT_VERSION + 1, something: 'else' }), reason: 'newerVersion', path: 'v', params: { version: CURRENT_VERSION + 1, supported: CURRENT_VERSION } },
  { name: 'no track', result: parse({ v: 1 }), reason: 'missingField', path: 'track', params: { field: 'track' } },
  { name: 'a key without time', result: parse(withTrack({ keys: [key(1), { position: [0, 0, 0], rotation: [0, 0, 0, 1] }] })), reason: 'missingField', path: 'track.keys[1].time', params: { key: 2, field: 'time' } },
  { name: 'no camera target', result: parse(doc({ camera: { position: [1, 2, 3] } })), reason: 'missingField', path: 'camera.target' },
  { name: 'track is a string', result: parse(doc({ track: 'abc' })), reason: 'badField', path: 'track', params: { expected: 'object' } },
  { name: 'keys is an object', result: parse(withTrack({ keys: { 0: key(1) } })), reason: 'badField', path: 'track.keys' },
  { name: 'a key is an array', result: parse(withTrack({ keys: [[1, [0, 0, 0], [0, 0, 0, 1]]] })), reason: 'badField', path: 'track.keys[0]' },
  { name: 'four-number position', result: parse(withKey(0, { position: [1, 2, 3, 4] })), reason: 'badField', path: 'track.keys[0].position[3]', params: { expected: 'threeNumbers' } },
  { name: 'a string flag', result: parse(doc({ view: { loop: 'yes' } })), reason: 'badField', path: 'view.loop' },
  { name: 'a model from a file', result: parse(doc({ model: { kind: 'file', name: 'plane' } })), reason: 'badField', path: 'model.kind' },
  { name: 'a model name with a path', result: parse(doc({ model: { kind: 'builtin', name: '../x' } })), reason: 'badField', path: 'model.name' },
  { name: '1e999 (Infinity)', result: parse(JSON.parse('{"v":1,"track":{"keys":[{"time":1e999,"position":[0,0,0],"rotation":[0,0,0,1]}],"position":"linear","orientation":"none"}}')), reason: 'badNumber', path: 'track.keys[0].time', params: { key: 1 } },
  { name: 'a tension above 1', result: parse({ ...doc({ v: 2 }), track: track({ keys: [key(1, { tcb: [1.5, 0, 0] })] }) }), reason: 'badTcb', path: 'track.keys[0].tcb', params: { key: 1 } },
  { name: 'a null time', result: parse(withKey(2, { time: null })), reason: 'badNumber', path: 'track.keys[2].time', params: { key: 3 } },
  { name: 'a string coordinate', result: parse(withKey(1, { position: [1, '2', 3] })), reason: 'badNumber', path: 'track.keys[1].position[1]' },
  { name: 'a NaN (from JS)', result: parse(withKey(0, { rotation: [0, NaN, 0, 1] })), reason: 'badNumber', path: 'track.keys[0].rotation[1]' },
  { name: 'a two-number position', result: parse(withKey(0, { position: [1, 2] })), reason: 'badNumber', path: 'track.keys[0].position[2]' },
  { name: 'a string speed', result: parse(doc({ view: { playbackSpeed: '2' } })), reason: 'badNumber', path: 'view.playbackSpeed' },
  { name: 'a huge coordinate', result: parse(withKey(1, { position: [0, 1e300, 0] })), reason: 'outOfRange', path: 'track.keys[1].position[1]', params: { key: 2, min: -1e6, max: 1e6 } },
  { name: 'a huge camera', result: parse(doc({ camera: { position: [0, 0, -2e6], target: [0, 0, 0] } })), reason: 'outOfRange', path: 'camera.position[2]' },
  { name: 'a fast playback', result: parse(doc({ view: { playbackSpeed: 10 } })), reason: 'outOfRange', path: 'view.playbackSpeed', params: { min: MIN_PLAYBACK_SPEED, max: MAX_PLAYBACK_SPEED } },
  { name: 'no keys', result: parse(withTrack({ keys: [] })), reason: 'noKeys', path: 'track.keys' },
  { name: `${MAX_KEYS + 1} keys`, result: parse(withTrack({ keys: Array.from({ length: MAX_KEYS + 1 }, (_, i) => key(i)) })), reason: 'tooManyKeys', path: 'track.keys', params: { count: MAX_KEYS + 1, max: MAX_KEYS } },
  { name: 'duplicate times', result: parse(withKey(2, { time: 2 })), reason: 'timesNotIncreasing', path: 'track.keys[2].time', params: { key: 3, previous: 2 } },
  { name: 'decreasing times', result: parse(withKey(1, { time: 0 })), reason: 'timesNotIncreasing', path: 'track.keys[1].time', params: { key: 2, previous: 1 } },
  { name: 'a shared link with keys 1e-310 s apart', result: () => decodeHash(TOO_CLOSE_LINK), reason: 'keysTooClose', path: 'track.keys[1].time', params: { key: 2, previous: 1, gap: SMALLEST_KEY_GAP } },
  { name: 'keys 1e-300 s apart, forward-axis', result: parse(withTrack({ keys: [key(0), key(1e-300), key(1)], tangents: 'forward-axis' })), reason: 'keysTooClose', path: 'track.keys[1].time', params: { key: 2, previous: 1 } },
  { name: 'keys 0.9e-6 s apart at 1e6 s', result: parse(withTrack({ keys: [key(999999), key(999999.9999991), key(1e6)] })), reason: 'keysTooClose', path: 'track.keys[2].time', params: { key: 3, previous: 2 } },
  { name: 'a time beyond the limit', result: parse(withKey(2, { time: 1e6 + 1 })), reason: 'outOfRange', path: 'track.keys[2].time', params: { key: 3, min: -1e6, max: 1e6 } },
  { name: 'an unknown position method', result: parse(withTrack({ position: 'cubic' })), reason: 'unknownMethod', path: 'track.position', params: { field: 'position', value: 'cubic' } },
  { name: 'an unknown orientation method', result: parse(withTrack({ orientation: 'nlerp' })), reason: 'unknownMethod', path: 'track.orientation', params: { field: 'orientation', value: 'nlerp' } },
  { name: 'an unknown timing', result: parse({ ...doc({ v: 3 }), track: track({ timing: { mode: 'bouncy' } }) }), reason: 'unknownMethod', path: 'track.timing.mode', params: { field: 'timing.mode', value: 'bouncy' } },
  { name: 'an unknown ease', result: parse({ ...doc({ v: 3 }), track: track({ timing: { mode: 'constant-speed', ease: 'elastic' } }) }), reason: 'unknownMethod', path: 'track.timing.ease', params: { field: 'timing.ease', value: 'elastic' } },
  { name: 'an unknown tangent mode', result: parse(withTrack({ tangents: 'auto' })), reason: 'unknownMethod', path: 'track.tangents' },
  { name: 'an unknown Euler order', result: parse(withTrack({ eulerOrder: 'XXY' })), reason: 'unknownMethod', path: 'track.eulerOrder' },
  { name: 'a method as a number', result: parse(withTrack({ position: 3 })), reason: 'unknownMethod', path: 'track.position', params: { field: 'position', value: 'number' } },
  { name: 'a zero quaternion', result: parse(withKey(1, { rotation: [0, -0, 0, 0] })), reason: 'zeroRotation', path: 'track.keys[1].rotation', params: { key: 2 } },
  { name: 'the camera on its target', result: parse(doc({ camera: { position: [1, 2, 3], target: [1, 2, 3] } })), reason: 'cameraAtTarget', path: 'camera' },
  { name: 'a link that is not base64url', result: () => decodeHash('#d=abc$'), reason: 'badLink', path: '', params: { stage: 'base64' } },
  { name: 'a link that is not deflate', result: () => decodeHash('#d=AAAA'), reason: 'badLink', path: '', params: { stage: 'deflate' } },
  { name: 'a link of broken UTF-8', result: () => decodeHash(`#d=${encodeBase64url(zlibSync(new Uint8Array([0x7b, 0xff, 0x7d])))}`), reason: 'badLink', path: '', params: { stage: 'text' } },
  { name: 'a link that is not JSON', result: () => decodeHash(hashOf('{"v":1,')), reason: 'badLink', path: '', params: { stage: 'json' } },
  { name: 'an overlong link', result: () => decodeHash(`#d=${'A'.repeat(MAX_HASH_LENGTH)}`), reason: 'tooLong', path: '', params: { limit: 'hashLength', max: MAX_HASH_LENGTH } },
  { name: 'a link to a huge text', result: () => decodeHash(hashOf(' '.repeat(MAX_DOCUMENT_BYTES + 1))), reason: 'tooLong', path: '', params: { limit: 'documentBytes', max: MAX_DOCUMENT_BYTES } },
  { name: 'an overlong file', result: () => parseDocumentText(' '.repeat(MAX_FILE_LENGTH + 1)), reason: 'tooLong', path: '', params: { limit: 'fileLength', max: MAX_FILE_LENGTH } },
  { name: 'a file that is not JSON', result: () => parseDocumentText('{"v": 1, "track": '), reason: 'badFile', path: '' },
];

describe('parseDocument refuses with a reason code and a path', () => {
  it.each(CASES)('$name → $reason at "$path"', ({ result, reason, path, params }) => {
    const r = result();
    if (r.ok || r.empty) throw new Error(`not refused: ${JSON.stringify(r)}`);
    expect(r.error).toMatchObject({ reason, path, ...(params && { params }) });
    expect(r.error.message).toContain(path);
  });

  it('has a case for every reason code', () => {
    expect(new Set(CASES.map((c) => c.reason))).toEqual(new Set(ERROR_REASONS));
  });
});

describe('the words for a refusal', () => {
  it('exist in both languages for every reason code', () => {
    const special = new Set<string>(['badField', 'badLink', 'tooLong']);
    for (const reason of ERROR_REASONS) if (!special.has(reason)) expect(isStringId(`reason.${reason}`), reason).toBe(true);
  });

  it('name both keys and the smallest gap for keys too close', () => {
    const r = decodeHash(TOO_CLOSE_LINK);
    if (r.ok || r.empty) throw new Error('not refused');
    expect(reasonText(new Localizer('en'), r.error)).toBe('key 2’s time must be at least 0.000001 s after key 1’s');
    expect(reasonText(new Localizer('ja'), r.error)).toBe('キー2の時刻はキー1より 0.000001 秒以上後にしてください。');
    expect(r.error.message).toBe("track.keys[1].time: key 2's time must be at least 0.000001 s after key 1's");
  });
});

describe('parseDocument accepts', () => {
  it('keys at the smallest gap as written in decimal, at the largest times and coordinates', () => {
    const keys = [key(-1e6, { position: [1e6, -1e6, 1e6] }), key(0), key(1e-6), key(1), key(1.000001), key(999999.999999), key(1e6, { position: [-1e6, 1e6, -1e6] })];
    const r = parseDocument(withTrack({ keys, tangents: 'forward-axis' }));
    expect(r.ok && r.document.track.keys.map((k) => k.time)).toEqual(keys.map((k) => k.time));
  });

  it.each(LECTURE_TANGENT_MODES)('version 1 with the tangent mode %s, unchanged', (tangents) => {
    const r = parseDocument(withTrack({ tangents }));
    expect(r.ok && r.document.track.tangents).toBe(tangents);
  });

  it.each(TANGENT_MODES)('version 2 with the tangent mode %s, unchanged', (tangents) => {
    const r = parseDocument({ ...withTrack({ tangents }), v: 2 });
    expect(r.ok && r.document.track.tangents).toBe(tangents);
  });

  it('a non-unit quaternion, normalized with a note', () => {
    const r = parseDocument(withKey(1, { rotation: [0, 0, 3, 4] }));
    expect(r.ok && r.document.track.keys[1].rotation).toEqual([0, 0, 0.6, 0.8]);
    expect(r.ok && r.notes).toMatchObject([{ reason: 'rotationNormalized', path: 'track.keys[1].rotation', params: { key: 2 } }]);
  });

  it('a quaternion within rounding of unit as it is, without a note', () => {
    const rotation = [0, 0, 0.707107, 0.707107];
    const r = parseDocument(withKey(0, { rotation }));
    expect(r.ok && r.document.track.keys[0].rotation).toEqual(rotation);
    expect(r.ok && r.notes).toEqual([]);
  });

  it('missing view fields (or no view) as their defaults, without a note', () => {
    const partial = parseDocument(doc({ view: { loop: false } }));
    expect(partial).toMatchObject({ ok: true, notes: [], document: { view: { ...DEFAULT_VIEW, loop: false } } });
    expect(parseDocument(doc({ view: undefined }))).toMatchObject({ ok: true, document: { view: DEFAULT_VIEW } });
  });

  it('a fresh plain object with unknown fields dropped', () => {
    const input = doc({ extra: 1, track: track({ extra: 2 }), camera: { ...orbit, zoom: 3 }, model: { kind: 'builtin', name: 'plane', url: 'x' } });
    const r = parseDocument(input);
    if (!r.ok) throw new Error(r.error.message);
    expect(r.document).toEqual({ ...doc({ camera: orbit, model: { kind: 'builtin', name: 'plane' } }) });
    expect(r.document).not.toBe(input);
    expect(r.document.track.keys[0]).not.toBe((input.track as Json & { keys: Json[] }).keys[0]);
    expect(Object.getPrototypeOf(r.document)).toBe(Object.prototype);
  });

  it('its own output again, unchanged and without notes', () => {
    const first = parseDocument(withKey(2, { rotation: [1, 1, 1, 1] }));
    const again = first.ok && parseDocument(first.document);
    expect(again).toEqual({ ok: true, document: first.ok && first.document, notes: [] });
  });
});

describe('parseDocument never throws', () => {
  it('on __proto__ keys: they are dropped and pollute nothing', () => {
    const text = JSON.stringify(doc()).replace('{"v":1', '{"__proto__":{"polluted":1},"v":1').replace('{"time":1', '{"__proto__":{"time":9},"time":1');
    const r = parseDocument(JSON.parse(text));
    if (!r.ok) throw new Error(r.error.message);
    expect(r).toMatchObject({ ok: true, document: { track: { keys: [{ time: 1 }, { time: 2 }, { time: 3 }] } } });
    expect(Object.hasOwn(r.document, '__proto__')).toBe(false);
    expect(({} as Json).polluted).toBeUndefined();
  });

  it('on a prototype-chained object, a throwing getter, a hostile proxy', () => {
    const getter = Object.defineProperty(doc(), 'track', { get: () => { throw new Error('boom'); } });
    const proxy = new Proxy({}, { getPrototypeOf: () => { throw new Error('boom'); } });
    expect(parseDocument({ __proto__: doc() })).toMatchObject({ ok: false, error: { reason: 'notADocument' } });
    expect(parseDocument(getter)).toMatchObject({ ok: false, error: { reason: 'notADocument' } });
    expect(parseDocument(proxy)).toMatchObject({ ok: false, error: { reason: 'notADocument' } });
  });

  it('on deep nesting, in a known or an unknown field', () => {
    const deep = JSON.parse(`${'['.repeat(100_000)}${']'.repeat(100_000)}`) as unknown;
    expect(parseDocument(doc({ track: deep }))).toMatchObject({ ok: false, error: { reason: 'badField', path: 'track' } });
    expect(parseDocument(doc({ unknown: deep }))).toMatchObject({ ok: true });
  });
});
