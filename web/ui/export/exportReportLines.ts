import type { MotionReport } from '../../interchange/gltfMotion';
import type { Localizer } from '../strings';

/** The export's figures in words: per channel what is exact and what was resampled. */
export function exportReportLines(l: Localizer, report: MotionReport): string[] {
  const { methods, position, orientation } = report;
  const positionMethod = l.t(`position.${methods.position}`) + (methods.position === 'hermite' ? ` · ${l.t(`tangents.${methods.tangents}`)}` : '');
  const orientationMethod = l.t(`orientation.${methods.orientation}`) + (methods.orientation === 'euler' ? ` · ${methods.eulerOrder}` : '');
  const lines = [l.t('export.exact', { what: l.t('export.position'), method: positionMethod, interpolation: position.interpolation, keys: position.keys })];
  if (orientation.exact) {
    const inserted = orientation.insertedKeys > 0 ? l.t('export.halfTurns', { n: orientation.insertedKeys }) : '';
    lines.push(l.t('export.exact', { what: l.t('export.orientation'), method: orientationMethod, interpolation: orientation.interpolation, keys: orientation.keys }) + inserted);
  } else {
    lines.push(l.t('export.resampled', {
      what: l.t('export.orientation'), method: orientationMethod, why: l.t(methods.orientation === 'squad' ? 'export.why.squad' : 'export.why.euler'), interpolation: orientation.interpolation,
      keys: orientation.keys, inserted: orientation.insertedKeys, error: orientation.maxErrorDegrees.toFixed(3),
    }));
  }
  if (report.timeShift > 0) lines.push(l.t('export.shifted', { shift: report.timeShift }));
  lines.push(l.t('export.floats'));
  return lines;
}
