import type { ChannelReport, MotionReport } from '../../interchange/gltfMotion';
import { timingWords } from '../editor/TimingBadge';
import type { Localizer } from '../strings';

/** The export's figures in words: per channel what is exact and what was resampled, and why. */
export function exportReportLines(l: Localizer, report: MotionReport): string[] {
  const { methods, position, orientation } = report;
  const positionMethod = l.t(`position.${methods.position}`) + (methods.position === 'hermite' ? ` · ${l.t(`tangents.${methods.tangents}`)}` : '');
  const orientationMethod = l.t(`orientation.${methods.orientation}`) + (methods.orientation === 'euler' ? ` · ${methods.eulerOrder}` : '');
  const timing = report.timing && timingWords(l, { timing: report.timing });
  const why = timing ? l.t('export.why.timing', { timing }) : l.t(methods.orientation === 'squad' ? 'export.why.squad' : 'export.why.euler');
  const lines = [
    channelLine(l, l.t('export.position'), positionMethod, position, why, 'position'),
    channelLine(l, l.t('export.orientation'), orientationMethod, orientation, why, 'orientation'),
  ];
  if (report.timeShift > 0) lines.push(l.t('export.shifted', { shift: report.timeShift }));
  if (position.kind === 'exact' || orientation.kind === 'exact') lines.push(l.t('export.floats'));
  return lines;
}

function channelLine(l: Localizer, what: string, method: string, c: ChannelReport, why: string, channel: 'position' | 'orientation'): string {
  const figures = { what, method, interpolation: c.interpolation, keys: c.keys };
  if (c.kind === 'exact') return l.t('export.exact', figures) + (c.insertedKeys > 0 ? l.t('export.halfTurns', { n: c.insertedKeys }) : '');
  const resampled = { ...figures, why, inserted: c.insertedKeys };
  if (channel === 'orientation') return l.t('export.resampled', { ...resampled, error: c.maxError.toFixed(3) });
  return l.t('export.resampledPosition', { ...resampled, error: c.maxError.toPrecision(2), tolerance: c.tolerance.toPrecision(2) });
}
