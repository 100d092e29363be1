const SVG = 'http://www.w3.org/2000/svg';

/** A short line in a series' colour and dash (CSS pixels), as on its path or plot: for legends. */
export function lineSwatch(css: string, dash: readonly number[], className = 'swatch-line'): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('class', className);
  svg.setAttribute('viewBox', '0 0 36 12');
  svg.setAttribute('aria-hidden', 'true');
  const line = document.createElementNS(SVG, 'line');
  line.setAttribute('x1', '1');
  line.setAttribute('y1', '6');
  line.setAttribute('x2', '35');
  line.setAttribute('y2', '6');
  line.setAttribute('stroke', css);
  line.setAttribute('stroke-width', '3.5');
  if (dash.length > 0) line.setAttribute('stroke-dasharray', dash.join(' '));
  svg.append(line);
  return svg;
}
