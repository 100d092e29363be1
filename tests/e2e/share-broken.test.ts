// Bad links never break the page: a truncated, tampered, garbage, oversized or newer-version link shows
// a translated message naming what is wrong, and the app opens with the user's autosaved work. Notes
// (a rotation normalized) are shown too. Nothing from a link is ever parsed as HTML.
import { zlibSync } from 'fflate';
import { describe, expect, inject, it } from 'vitest';
import { encodeBase64url } from '../../web/state/persistence/base64url';
import { encodeToHash } from '../../web/state/persistence/DocumentCodec';
import { CURRENT_VERSION } from '../../web/state/persistence/savedDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { closeToasts, linkTo, reopen, sharedDocument, storedDocument, toastText } from './share-helpers';

const browser = useBrowser();

/** A link whose payload is zlib of `json` exactly (no canonical form, any version). */
const rawHash = (json: string, tamper = false): string => {
  const bytes = zlibSync(new TextEncoder().encode(json), { level: 9 });
  if (tamper) bytes[bytes.length - 1] ^= 0x01; // the Adler-32 checksum no longer matches
  return `#d=${encodeBase64url(bytes)}`;
};

const valid = encodeToHash(sharedDocument());
/** `hash` cut to about half, at a whole base64 group (+ `extra` characters: 1 leaves a partial byte, which base64 refuses). */
const truncated = (hash: string, extra: number): string => hash.slice(0, 3 + 4 * Math.floor((hash.length - 3) / 8) + extra);
const SAVED = 'Your saved work is shown instead.';

/** Each bad link and the exact message it must bring (English). */
const BAD_LINKS: readonly { name: string; hash: string; message: string }[] = [
  { name: 'truncated', hash: truncated(valid, 0), message: `The shared link could not be opened: the link is cut off or damaged (was it copied completely?). ${SAVED}` },
  { name: 'truncated mid-character', hash: truncated(valid, 1), message: `The shared link could not be opened: the link is cut off or holds characters a link cannot have (was it copied completely?). ${SAVED}` },
  { name: 'tampered', hash: rawHash(JSON.stringify(sharedDocument()), true), message: `The shared link could not be opened: the link’s checksum does not match (the link was altered). ${SAVED}` },
  { name: 'garbage', hash: '#d=%%%not*a*link%%%', message: `The shared link could not be opened: the link is cut off or holds characters a link cannot have (was it copied completely?). ${SAVED}` },
  { name: 'not JSON', hash: rawHash('{"v":1,"track":'), message: `The shared link could not be opened: the link does not hold JSON. ${SAVED}` },
  { name: 'oversized', hash: `#d=${'A'.repeat(200_001)}`, message: `The shared link could not be opened: the link is too long (at most 200000 characters). ${SAVED}` },
  {
    name: 'newer version', hash: rawHash(JSON.stringify({ ...sharedDocument(), v: CURRENT_VERSION + 1 })),
    message: `The shared link could not be opened: it was made by a newer version of Keyframe Studio (format ${CURRENT_VERSION + 1}; this version reads up to ${CURRENT_VERSION}). Please open it with the current version. ${SAVED}`,
  },
  {
    name: 'decreasing times', hash: rawHash(JSON.stringify({ ...sharedDocument(), track: { ...sharedDocument().track, keys: [...sharedDocument().track.keys].reverse() } })),
    message: `The shared link could not be opened: track.keys[1].time: key 2’s time must be after key 1’s. ${SAVED}`,
  },
  { name: 'not a document', hash: rawHash('[1,2,3]'), message: `The shared link could not be opened: it is not a Keyframe Studio document. ${SAVED}` },
];

describe('bad links', () => {
  it('each shows what is wrong and opens the user\'s own autosaved work instead', async () => {
    const app = await App.open(browser());
    await app.press('1'); // the user's own work: linear
    await app.press('7'); // no orientation interpolation
    const mine = await app.document();
    await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.orientation)).toBe('none');

    for (const { name, hash, message } of BAD_LINKS) {
      await reopen(app, `${inject('appUrl')}${hash}`);
      expect(await toastText(app, 'error', 'could not be opened'), name).toBe(message);
      expect(await app.document(), `${name}: the own work is shown`).toEqual(mine);
      expect(await app.page.locator('.slot-banner').isVisible(), name).toBe(false);
      expect((await storedDocument(app, 'mine'))?.track.orientation, `${name}: the own work is still stored`).toBe('none');
      expect(await app.page.evaluate(() => location.hash.length), `${name}: the address now holds the own work`).toBeLessThan(3000);
    }
    await app.screenshot('share-3-broken-link-message');
    await app.finish();
  });

  it('says so in Japanese for a Japanese browser; with no saved work the default scene opens', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP', suffix: truncated(valid, 0) });
    expect(await toastText(app, 'error', '共有リンクを開けませんでした'))
      .toBe('共有リンクを開けませんでした: リンクが途中で切れているか壊れています (最後までコピーしましたか)。 既定のシーンを表示しています。');
    await app.screenshot('share-4-broken-link-japanese');
    expect((await app.document()).track.position).toBe('hermite');
    await app.finish();
  });

  it('shows what was changed on the way in (rotations normalized), and opens the document', async () => {
    const doc = sharedDocument();
    const keys = doc.track.keys.map((k, i) => (i === 0 || i === 3 ? { ...k, rotation: k.rotation.map((c) => c * 3) } : k));
    const app = await App.open(browser(), { suffix: rawHash(JSON.stringify({ ...doc, track: { ...doc.track, keys } })) });
    expect(await toastText(app, 'info', 'normalized')).toBe('The rotation of key 1, 4 was not of unit length and was normalized.');
    const rotation = (await app.keys())[3].rotation;
    expect(Math.hypot(...rotation)).toBeCloseTo(1, 5);
    await app.finish();
  });

  it('puts nothing from a link into the page as HTML', async () => {
    const hostile = '<img src=x onerror="window.__pwned=1">';
    const doc = sharedDocument();
    const app = await App.open(browser(), { suffix: rawHash(JSON.stringify({ ...doc, track: { ...doc.track, position: hostile } })) });
    const text = await toastText(app, 'error', 'could not be opened');
    expect(text).toBe(`The shared link could not be opened: track.position: unknown position method “${hostile}”. The default scene is shown instead.`);
    expect(await app.page.locator('.toasts img').count()).toBe(0);
    expect(await app.page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    await closeToasts(app);
    // A built-in model this version does not know is named, and the airplane stays.
    await reopen(app, linkTo(inject('appUrl'), { ...doc, model: { kind: 'builtin', name: 'rocket' } }));
    expect(await toastText(app, 'info', 'rocket')).toBe('The document names a built-in model “rocket” that this version does not have; the current model is kept.');
    await app.finish();
  });
});
