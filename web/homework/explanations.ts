// Which combinations of a matrix layout, a position candidate and an orientation candidate fit, best first.
import type { CandidateFit, Quantity } from './CandidateFit';
import type { Explanation } from './homeworkTypes';
import { LAYOUT_CODES, MATRIX_LAYOUTS } from './matrixLayouts';

interface Ranked extends Explanation {
  readonly score: number;
  readonly order: number;
}

/** The fitting explanations (codes: layout, position, orientation mistakes, the right ones left out), best first. */
export function rankExplanations(position: Quantity, positionFit: CandidateFit, orientation: Quantity, orientationFit: CandidateFit): Explanation[] {
  const found: Ranked[] = [];
  MATRIX_LAYOUTS.forEach((layout, l) => {
    position.candidates.forEach((p, pc) => {
      if (!positionFit.fits(l, pc) || !positionFit.distinguishable(pc)) return;
      orientation.candidates.forEach((o, oc) => {
        if (!orientationFit.fits(l, oc) || !orientationFit.distinguishable(oc)) return;
        const maxPositionError = positionFit.maxError[l][pc];
        const maxAngleErrorDeg = orientationFit.maxError[l][oc];
        const codes = [LAYOUT_CODES[layout], p.code, o.code].filter((code) => code !== null);
        found.push({
          codes: codes.length === 0 ? ['match'] : codes,
          maxPositionError,
          maxAngleErrorDeg,
          score: Math.max(maxPositionError / position.tolerance, maxAngleErrorDeg / orientation.tolerance),
          order: found.length,
        });
      });
    });
  });
  const match = found.find((e) => e.codes[0] === 'match');
  const best = match ? [match] : found.sort((a, b) => a.score - b.score || a.codes.length - b.codes.length || a.order - b.order);
  return best.map(({ codes, maxPositionError, maxAngleErrorDeg }) => ({ codes, maxPositionError, maxAngleErrorDeg }));
}
