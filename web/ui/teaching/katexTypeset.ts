// KaTeX and its stylesheet: a chunk of their own (~70 KB gzipped), fetched with the first formula shown.
import katex from 'katex';
import 'katex/dist/katex.min.css';

/** Typesets `tex` (our constants, never user data) into `target` as a displayed formula. */
export function typesetNow(target: HTMLElement, tex: string): void {
  katex.render(tex, target, { displayMode: true, throwOnError: false, output: 'htmlAndMathml' });
}
