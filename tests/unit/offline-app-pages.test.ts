// Which navigations the offline worker answers with the app: its folder's page, nothing beside or below it.
import { describe, expect, it } from 'vitest';
import { appPagePattern } from '../../web/sw/appPages';

const pattern = appPagePattern('https://course.example/cg2/key.frames/');
const answers = (pathAndSearch: string) => pattern.test(pathAndSearch);

describe('appPagePattern', () => {
  it('answers the folder and its index.html, with any query', () => {
    for (const path of ['/cg2/key.frames/', '/cg2/key.frames/index.html', '/cg2/key.frames/?embed', '/cg2/key.frames/?embed=menu', '/cg2/key.frames/index.html?crowd=1000']) {
      expect(answers(path), path).toBe(true);
    }
  });

  it('leaves the site\'s other pages alone: beside, above and inside the folder', () => {
    for (const path of ['/cg2/other/', '/cg2/', '/', '/cg2/key.frames/slides/', '/cg2/key.frames/notes.html', '/cg2/key.frames/index.html/x', '/cg2/keyXframes/', '/cg2/key.frames']) {
      expect(answers(path), path).toBe(false);
    }
  });
});
