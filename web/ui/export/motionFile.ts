import 'virtual:strings/motionFile'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import { readGltfFile } from '../../scene/GltfModelLoader';
import { GltfMotionError, importMotion, type ImportedMotion, type ImportReport } from '../../interchange/gltfMotionImport';
import { modelErrorMessage } from '../messages';
import { ModelLoadError } from '../../scene/ModelLoadError';
import type { Localizer } from '../strings';
import { errorDetail } from '../../core/errorDetail';

/** The motion of a .glb / .gltf file as a track (loaded on first use). */
export async function readMotionFile(file: File): Promise<ImportedMotion> {
  return importMotion(await readGltfFile(file));
}

/** What the opened motion is, in words: the keys, and per channel the method and whether it is exact. */
export function motionOpenedText(l: Localizer, name: string, report: ImportReport): string {
  const { position, orientation } = report;
  const positionMethod = l.t(`position.${position.method}`) + (position.tangents ? ` · ${l.t(`tangents.${position.tangents}`)}` : '');
  const positionText = position.exact ? l.t('motion.exact', { method: positionMethod }) : l.t('motion.off', { method: positionMethod, error: position.maxError.toPrecision(3) });
  const orientationMethod = l.t(`orientation.${orientation.method}`);
  const orientationText = orientation.exact ? l.t('motion.exact', { method: orientationMethod }) : l.t('motion.off', { method: orientationMethod, error: `${orientation.maxErrorDegrees.toFixed(2)}°` });
  return l.t('motion.opened', { name, keys: report.keys, position: positionText, orientation: orientationText });
}

/** Why a file's motion could not be opened. */
export function motionErrorText(l: Localizer, name: string, error: unknown): string {
  if (error instanceof GltfMotionError) return l.t(`motion.${error.reason}`, { name });
  if (error instanceof ModelLoadError) return modelErrorMessage(l, error);
  return l.t('model.gltfBroken', { name, detail: errorDetail(error) });
}
