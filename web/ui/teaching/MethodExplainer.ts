import { LazyChunk } from '../../core/LazyChunk';
import type { ReferenceTrack } from '../../core/ReferenceTrack';
import type { EulerOrder, OrientationMethod, PositionMethod, TangentMode } from '../../core/types';
import { weightText } from '../../scene/weightText';
import { element } from '../dom';
import type { Localizer, StringId } from '../strings';
import { keyTangents, type KeyTangents } from './keyTangents';

/**
 * Each method's formula in TeX: our constants, never user data (the Euler order is one of the six names).
 * The signs are derived from the definitions: (1−u)³, not the slides' (t−1)³.
 */
const POSITION_TEX: Readonly<Record<PositionMethod, string>> = {
  linear: String.raw`\mathbf p(s) = (1-s)\,\mathbf p_i + s\,\mathbf p_{i+1},\quad s = \frac{t-t_i}{t_{i+1}-t_i}`,
  hermite: String.raw`\begin{aligned}\mathbf p(s) &= H_0\,\mathbf p_i + H_1\,\mathbf p_{i+1} + h_0\,d\,\mathbf v_i + h_1\,d\,\mathbf v_{i+1}\\ H_0 &= 2s^3-3s^2+1,\quad H_1 = -2s^3+3s^2\\ h_0 &= s^3-2s^2+s,\quad h_1 = s^3-s^2\\ d &= t_{i+1}-t_i\end{aligned}`,
  bezier: String.raw`\begin{aligned}\mathbf p(u) &= (1-u)^3\,\mathbf p_0 + 3u(1-u)^2\,\mathbf p_1\\ &\quad + 3u^2(1-u)\,\mathbf p_2 + u^3\,\mathbf p_3\\ \mathbf p^{(r)}_k &= (1-u)\,\mathbf p^{(r-1)}_k + u\,\mathbf p^{(r-1)}_{k+1}\end{aligned}`,
  bspline: String.raw`\begin{aligned}\mathbf p(s) = \tfrac16\big[&(1-s)^3\,\mathbf P_{i-1} + (3s^3-6s^2+4)\,\mathbf P_i\\ &+ (-3s^3+3s^2+3s+1)\,\mathbf P_{i+1} + s^3\,\mathbf P_{i+2}\big]\end{aligned}`,
  'bspline-interpolating': String.raw`\begin{aligned}\mathbf p(s) = \tfrac16\big[&(1-s)^3\,\mathbf C_{i-1} + (3s^3-6s^2+4)\,\mathbf C_i\\ &+ (-3s^3+3s^2+3s+1)\,\mathbf C_{i+1} + s^3\,\mathbf C_{i+2}\big]\\ \mathbf C_{i-1} + 4\,&\mathbf C_i + \mathbf C_{i+1} = 6\,\mathbf P_i\end{aligned}`,
};

const TANGENT_TEX: Readonly<Record<TangentMode, string>> = {
  'catmull-rom': String.raw`\mathbf v_i = \frac{\mathbf p_{i+1}-\mathbf p_{i-1}}{t_{i+1}-t_{i-1}}`,
  'forward-axis': String.raw`\mathbf v_i = R_i\begin{pmatrix}0\\0\\1\end{pmatrix}\frac{\lvert\mathbf p_{i+1}-\mathbf p_i\rvert}{t_{i+1}-t_i}`,
  'next-difference': String.raw`\mathbf v_i = \frac{\mathbf p_{i+1}-\mathbf p_i}{t_{i+1}-t_i}\quad(\mathbf v_{n-1} = \mathbf v_{n-2})`,
  // Per coordinate a ∈ {x, y, z}; the end keys keep their segment's slope.
  clamped: String.raw`\begin{aligned}v_{i,a} &= \begin{cases}0 & \delta_{i-1,a}\delta_{i,a} \le 0\\ \operatorname{sign}(c_{i,a})\min(\lvert c_{i,a}\rvert, m_{i,a}) & \delta_{i-1,a}\delta_{i,a} > 0\end{cases}\\ m_{i,a} &= 3\min\big(\lvert\delta_{i-1,a}\rvert, \lvert\delta_{i,a}\rvert\big),\quad a \in \{x, y, z\}\\ \mathbf c_i &= \frac{\mathbf p_{i+1}-\mathbf p_{i-1}}{t_{i+1}-t_{i-1}},\quad \boldsymbol\delta_i = \frac{\mathbf p_{i+1}-\mathbf p_i}{t_{i+1}-t_i}\\ \mathbf v_0 &= \boldsymbol\delta_0,\quad \mathbf v_{n-1} = \boldsymbol\delta_{n-2}\end{aligned}`,
  // T, C, B: the key's tension, continuity and bias (t is time here). k: the paper's (1−T)/2 per unit s, its factor
  // for uneven times, then per unit time (arriving, Δtᵢ₋₁ takes Δtᵢ's place: the same k), as the core computes it.
  tcb: String.raw`\begin{aligned}\mathbf v_i^{\text{out}} &= k_i\big[(1+C)(1+B)\,\mathbf d_i^-\\ &\qquad + (1-C)(1-B)\,\mathbf d_i^+\big]\\ \mathbf v_i^{\text{in}} &= k_i\big[(1-C)(1+B)\,\mathbf d_i^-\\ &\qquad + (1+C)(1-B)\,\mathbf d_i^+\big]\\ \mathbf d_i^- &= \mathbf p_i-\mathbf p_{i-1},\quad \mathbf d_i^+ = \mathbf p_{i+1}-\mathbf p_i\\ k_i &= \frac{1-T}{2}\cdot\frac{2\,\Delta t_i}{\Delta t_{i-1}+\Delta t_i}\cdot\frac{1}{\Delta t_i} = \frac{1-T}{t_{i+1}-t_{i-1}}\\ \Delta t_i &= t_{i+1}-t_i,\quad \mathbf v_0 = (1-T_0)\,\frac{\mathbf p_1-\mathbf p_0}{\Delta t_0}\\ \mathbf v_{n-1} &= (1-T_{n-1})\,\frac{\mathbf p_{n-1}-\mathbf p_{n-2}}{\Delta t_{n-2}}\end{aligned}`,
  'sample-code-axis': String.raw`\begin{aligned}\mathbf v_i &= -R_i\begin{pmatrix}0\\0\\1\end{pmatrix}\\ \mathbf p(s) &= H_0\,\mathbf p_i + H_1\,\mathbf p_{i+1} + h_0\,\mathbf v_i + h_1\,\mathbf v_{i+1}\end{aligned}`,
};

/** The tangent modes beyond the lecture's, each explained in words under its formula. */
const TANGENT_WORDS: Partial<Readonly<Record<TangentMode, StringId>>> = { clamped: 'explain.clamped', tcb: 'explain.tcb' };

function orientationTex(method: OrientationMethod, order: EulerOrder): string {
  switch (method) {
    case 'none': return String.raw`q(t) = q_i\qquad (t_i \le t < t_{i+1})`;
    case 'euler': {
      const [a, b, c] = order.split('');
      return String.raw`\begin{aligned}\mathbf e(s) &= (1-s)\,\mathbf e_i + s\,\mathbf e_{i+1}\\ R &= R_${a}(e_${a.toLowerCase()})\,R_${b}(e_${b.toLowerCase()})\,R_${c}(e_${c.toLowerCase()})\end{aligned}`;
    }
    case 'slerp': return String.raw`\begin{aligned}q(s) &= \frac{\sin((1-s)\theta)}{\sin\theta}\,q_i + \frac{\sin(s\theta)}{\sin\theta}\,q_{i+1}\\ \cos\theta &= \lvert q_i\cdot q_{i+1}\rvert\end{aligned}`;
    case 'squad': return String.raw`\begin{aligned}q(h) &= \operatorname{slerp}\big(\operatorname{slerp}(q_i, q_{i+1}, h),\\ &\qquad\operatorname{slerp}(s_i, s_{i+1}, h),\ 2h(1-h)\big)\quad (h = s)\\ s_i &= q_i\exp\!\Big(-\frac{d_i L_- + d_{i-1} L_+}{2\,(d_{i-1}+d_i)}\Big)\\ L_\mp &= \log(q_i^{-1}q_{i\mp1}),\quad d_i = t_{i+1}-t_i\end{aligned}`;
  }
}

/** The methods an explanation is about. */
export interface ExplainedMethods {
  readonly position: PositionMethod;
  readonly orientation: OrientationMethod;
  readonly tangents: TangentMode;
  readonly eulerOrder: EulerOrder;
}

/** A short explanation (Japanese or English) of the current position and orientation method, with formulas typeset by KaTeX (fetched with the first). */
export class MethodExplainer {
  readonly root = element('section', 'method-explainer');
  private readonly positionName = element('h3', 'explainer-name');
  private readonly positionText = element('p', 'explainer-text');
  private readonly positionFormula = element('div', 'explainer-formula');
  private readonly tangentFormula = element('div', 'explainer-formula small');
  private readonly tangentText = element('p', 'explainer-text tangent');
  /** The formula's numbers at the two keys of the segment under the playhead (TCB and clamped). */
  private readonly tangentNumbers = element('p', 'explainer-numbers');
  private shownKeys: { reference: ReferenceTrack | null; segment: number; language: string } = { reference: null, segment: -1, language: '' };
  private readonly orientationName = element('h3', 'explainer-name orientation');
  private readonly orientationText = element('p', 'explainer-text');
  private readonly orientationFormula = element('div', 'explainer-formula');
  private shown = '';

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    // No font is asked for here: KaTeX's fonts come when a formula is first shown, not with the views.
    // A wide formula scrolls sideways: it takes the focus, so the keyboard can scroll it too.
    for (const f of [this.positionFormula, this.tangentFormula, this.orientationFormula]) f.tabIndex = 0;
    this.root.append(this.positionName, this.positionText, this.positionFormula, this.tangentFormula, this.tangentNumbers, this.tangentText, this.orientationName, this.orientationText, this.orientationFormula);
    parent.append(this.root);
  }

  /** Shows `methods` (re-typesets only when they or the language change). */
  update(methods: ExplainedMethods): void {
    const key = `${methods.position}|${methods.orientation}|${methods.tangents}|${methods.eulerOrder}|${this.localizer.language}`;
    if (key === this.shown) return;
    this.shown = key;
    const t = this.localizer.t.bind(this.localizer);
    this.positionName.textContent = t(`position.${methods.position}`);
    this.positionText.textContent = t(`explain.${methods.position}`);
    render(this.positionFormula, POSITION_TEX[methods.position]);
    this.tangentFormula.hidden = methods.position !== 'hermite';
    if (!this.tangentFormula.hidden) render(this.tangentFormula, TANGENT_TEX[methods.tangents]);
    const words = TANGENT_WORDS[methods.tangents];
    this.tangentText.hidden = this.tangentFormula.hidden || words === undefined;
    this.tangentText.textContent = words && !this.tangentText.hidden ? t(words) : '';
    this.tangentNumbers.hidden = this.tangentText.hidden;
    this.shownKeys = { reference: null, segment: -1, language: '' };
    this.orientationName.textContent = t(`orientation.${methods.orientation}`);
    this.orientationText.textContent = t(`explain.${methods.orientation}`);
    render(this.orientationFormula, orientationTex(methods.orientation, methods.eulerOrder));
  }

  /** Writes the tangent formula's numbers at the keys of `segment` (only when it, the keys or the language change). */
  showKeys(reference: ReferenceTrack, segment: number): void {
    const language = this.localizer.language;
    const shown = this.shownKeys;
    if (this.tangentNumbers.hidden || reference.keyCount < 2 || (shown.reference === reference && shown.segment === segment && shown.language === language)) return;
    this.shownKeys = { reference, segment, language };
    const lines = [segment, segment + 1].map((i) => this.keyLine(keyTangents(reference, i), reference.tangentMode));
    this.tangentNumbers.textContent = lines.join('\n');
  }

  private keyLine(numbers: KeyTangents, mode: TangentMode): string {
    const t = this.localizer.t.bind(this.localizer);
    const vector = (v: readonly number[]) => v.map(weightText).join(', ');
    const n = numbers.key + 1;
    if (mode === 'clamped') return t('explain.clampedKey', { n, catmullRom: vector(numbers.catmullRom), leaving: vector(numbers.leaving) });
    const [tension, continuity, bias] = numbers.tcb.map(weightText);
    return t('explain.tcbKey', {
      n, t: tension, c: continuity, b: bias, k: numbers.k === null ? '—' : weightText(numbers.k), leaving: vector(numbers.leaving), arriving: vector(numbers.arriving),
    });
  }
}

/** KaTeX, fetched with the first formula shown (compare mode and the plots show none). */
const katex = new LazyChunk(() => import('./katexTypeset'), (error) => console.warn('Keyframe Studio: KaTeX could not be fetched; the formulas show as TeX', error));
/** The formula each target is to show: one asked for while KaTeX comes replaces the one asked for before. */
const wanted = new WeakMap<HTMLElement, string>();

function render(target: HTMLElement, tex: string): void {
  wanted.set(target, tex);
  const loaded = katex.loaded;
  if (loaded) return loaded.typesetNow(target, tex);
  void katex.load().then((chunk) => {
    if (wanted.get(target) !== tex) return;
    if (chunk) chunk.typesetNow(target, tex);
    else target.textContent = tex; // offline before it was cached; the next formula asks again
  });
}
