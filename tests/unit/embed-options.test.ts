// The embedded player's address options and the snippet that asks for them.
import { describe, expect, it } from 'vitest';
import { embedOptions, embedQuery, type EmbedOptions } from '../../web/ui/embed/embedOptions';
import { iframeSnippet } from '../../web/ui/document/EmbedDialog';

describe('embed options', () => {
  it('reads what the query asks for: key numbers only and the badge unless told otherwise', () => {
    expect(embedOptions('')).toBeNull();
    expect(embedOptions('?embed')).toEqual({ menu: false, times: false, badge: true, language: null });
    expect(embedOptions('?embed=menu&times&badge=0&lang=ja')).toEqual({ menu: true, times: true, badge: false, language: 'ja' });
    expect(embedOptions('?embed&badge=1&lang=fr')).toEqual({ menu: false, times: false, badge: true, language: null });
  });

  it('writes every combination so that it reads back the same', () => {
    for (let bits = 0; bits < 16; bits++) {
      const options: EmbedOptions = { menu: (bits & 1) > 0, times: (bits & 2) > 0, badge: (bits & 4) > 0, language: bits & 8 ? 'en' : null };
      expect(embedOptions(embedQuery(options))).toEqual(options);
    }
    expect(embedQuery({ menu: false, times: false, badge: true, language: null })).toBe('?embed');
  });

  it('the snippet is responsive: full column width up to the chosen size, at its aspect ratio', () => {
    expect(iframeSnippet('https://x.example/?embed#d=a"b', 640, 360, 'T')).toBe(
      '<iframe src="https://x.example/?embed#d=a&quot;b" width="640" height="360" title="T" style="border:0;width:100%;max-width:640px;height:auto;aspect-ratio:16/9" loading="lazy" allowfullscreen></iframe>');
    expect(iframeSnippet('s', 480, 270, 'T')).toContain('max-width:480px;height:auto;aspect-ratio:16/9');
    expect(iframeSnippet('s', 800, 600, 'T')).toContain('aspect-ratio:4/3');
  });
});
