// Line icons (24×24, stroked), drawn as SVG so they never depend on a font having the glyph.

/** The timeline's icons, in every page's first load; the editor adds its toolbar's (editor/toolbarIcons.ts). */
const ICONS: Partial<Record<IconName, string>> = {
  play: 'M8 5.5v13l10.5-6.5z',
  pause: 'M8 5v14M16 5v14',
  toStart: 'M6 5v14M19 5.5v13L9 12z',
  toEnd: 'M18 5v14M5 5.5v13L15 12z',
};

/** The toolbar's icons (their drawings come with the editor's code). */
export type ToolbarIconName = 'add' | 'duplicate' | 'delete' | 'move' | 'rotate' | 'axes' | 'snap' | 'upload' | 'help' | 'undo' | 'redo' | 'save' | 'open' | 'share' | 'embed' | 'frame' | 'examples' | 'present' | 'more';

export type IconName = 'play' | 'pause' | 'toStart' | 'toEnd' | ToolbarIconName;

/** Adds the toolbar's drawings (the editor's chunk, before its toolbar is built). */
export function addIcons(icons: Readonly<Record<ToolbarIconName, string>>): void {
  Object.assign(ICONS, icons);
}

const SVG = 'http://www.w3.org/2000/svg';

/** An inline SVG icon (its drawing is a constant of this file; nothing from outside goes in). */
export function icon(name: IconName): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 24 24');
  svg.setAttribute('class', `icon icon-${name}`);
  svg.setAttribute('aria-hidden', 'true');
  const path = document.createElementNS(SVG, 'path');
  const drawing = ICONS[name];
  if (drawing === undefined) throw new Error(`icon '${name}': the toolbar's drawings have not loaded`);
  path.setAttribute('d', drawing);
  svg.append(path);
  return svg;
}
