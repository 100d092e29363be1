// The Content-Security-Policy in a real browser: the built page carries a strict policy (no inline or
// eval'd script), it is enforced, and the app loads and works under it without a single violation or
// console error: menu (lil-gui's injected stylesheet, allowed by its hash), dialogs, a textured OBJ
// (blob: images), the teaching views, the embedded player.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, inject, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { cspViolations, linkTo, RECORD_CSP_VIOLATIONS, sharedDocument } from './share-helpers';

const browser = useBrowser();

/** The policy of the served page, directive by directive. */
async function servedPolicy(url: string): Promise<Map<string, string[]>> {
  const html = await (await fetch(url)).text();
  const content = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)?.[1];
  expect(content, 'a CSP <meta> in index.html').toBeDefined();
  return new Map(content!.split(';').map((d) => d.trim().split(/\s+/)).map(([name, ...sources]) => [name, sources]));
}

/** The 'sha256-…' source of the stylesheet lil-gui injects (the one of the installed version). */
function lilGuiStyleHash(): string {
  const file = createRequire(import.meta.url).resolve('lil-gui').replace(/lil-gui\.umd\.js$|lil-gui\.esm\.js$/, 'lil-gui.esm.js');
  const source = readFileSync(file, 'utf8');
  const start = source.indexOf('var stylesheet = `') + 'var stylesheet = `'.length;
  const css = source.slice(start, source.indexOf('`;', start));
  expect(css).not.toMatch(/\$\{|\\/); // a plain template: its text is the string
  return `'sha256-${createHash('sha256').update(css, 'utf8').digest('base64')}'`;
}

const PIXEL_PNG = Buffer.from('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==', 'base64');
const TEXTURED_OBJ = 'mtllib box.mtl\nusemtl skin\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n';
const TEXTURED_MTL = 'newmtl skin\nKd 1 1 1\nmap_Kd skin.png\n';

describe('Content-Security-Policy', () => {
  it('the built page allows scripts only from the site, WebAssembly, and lil-gui\'s stylesheet by its current hash', async () => {
    const policy = await servedPolicy(inject('appUrl'));
    expect(policy.get('default-src')).toEqual(["'self'"]);
    expect(policy.get('script-src')).toEqual(["'self'", "'wasm-unsafe-eval'"]);
    expect(policy.get('style-src')).toEqual(["'self'", lilGuiStyleHash()]);
    expect(policy.get('object-src')).toEqual(["'none'"]);
    expect(policy.get('connect-src')).toEqual(["'self'", 'blob:']);
    expect(policy.get('img-src')).toEqual(["'self'", 'data:', 'blob:']);
    for (const sources of policy.values()) expect(sources).not.toContain("'unsafe-eval'");
  });

  it('is enforced: an inline script and an inline event handler are refused, and reported', async () => {
    const app = await App.open(browser(), { initScript: RECORD_CSP_VIOLATIONS });
    const ran = await app.page.evaluate(() => {
      const w = window as unknown as { __inline?: boolean; __handler?: boolean };
      const script = document.createElement('script');
      script.textContent = 'window.__inline = true';
      document.body.append(script);
      const div = document.createElement('div');
      div.setAttribute('onclick', 'window.__handler = true');
      document.body.append(div);
      div.click();
      div.remove();
      return { inline: w.__inline === true, handler: w.__handler === true };
    });
    expect(ran).toEqual({ inline: false, handler: false });
    await expect.poll(() => cspViolations(app).then((v) => v.map((s) => s.split(' ')[0]).sort())).toEqual(['script-src-attr', 'script-src-elem']);
    app.errors.length = 0; // the refusals were logged, as they should be
    await app.page.context().close();
  });

  it('the app loads and works under it: no violation, no console error', async () => {
    const app = await App.open(browser(), { initScript: RECORD_CSP_VIOLATIONS, suffix: new URL(linkTo(inject('appUrl'), sharedDocument())).hash });
    expect(await app.page.evaluate(() => getComputedStyle(document.querySelector('.lil-gui')!).getPropertyValue('--widget-height').trim()), 'lil-gui\'s stylesheet applies')
      .not.toBe('');
    await app.chooseInMenu('Position', 'Hermite');
    await app.press('i');
    // Each opens (the dialogs' code comes on first use) before Esc closes it.
    for (const [tool, shown] of [['share', 'dialog.share-dialog'], ['embed', 'dialog.embed-dialog'], ['help', '[role="dialog"]']] as const) {
      await app.escape(await app.openDialog(tool, shown));
    }
    for (const key of ['c', 'p', 'b', 'c', 'p', 'b']) await app.press(key); // the teaching views, on and off
    await app.page.locator('input.model-file-input').setInputFiles([
      { name: 'box.obj', mimeType: 'text/plain', buffer: Buffer.from(TEXTURED_OBJ) },
      { name: 'box.mtl', mimeType: 'text/plain', buffer: Buffer.from(TEXTURED_MTL) },
      { name: 'skin.png', mimeType: 'image/png', buffer: PIXEL_PNG },
    ]);
    await app.page.locator('.toast.info', { hasText: 'box.obj' }).waitFor();
    await app.page.waitForTimeout(500); // the texture loads from its blob: URL
    await app.press(' ');
    await app.page.waitForTimeout(500);
    await app.screenshot();
    expect(await cspViolations(app)).toEqual([]);
    await app.finish();
  });

  it('the embedded player runs under it too', async () => {
    const app = await App.open(browser(), { initScript: RECORD_CSP_VIOLATIONS, suffix: `?embed=menu${new URL(linkTo(inject('appUrl'), sharedDocument())).hash}` });
    await app.press(' ');
    await app.page.waitForTimeout(300);
    expect(await cspViolations(app)).toEqual([]);
    await app.finish();
  });
});
