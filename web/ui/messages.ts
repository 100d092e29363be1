import { TrackError } from '../core/TrackError';
import { LARGEST_COORDINATE, LARGEST_KEY_TIME, SMALLEST_KEY_GAP } from '../core/trackLimits';
import { EditRefused } from '../state/document/EditRefused';
import { ModelLoadError } from '../scene/ModelLoadError';
import { isStringId, type Localizer } from './strings';
import { errorDetail } from '../core/errorDetail';

/** The words for a refused edit: our own reasons, the core's TrackError codes, or anything else. */
export function refusalMessage(localizer: Localizer, error: unknown): string {
  if (error instanceof EditRefused) return localizer.t(`refusal.${error.reason}`, error.params);
  if (error instanceof TrackError) {
    const id = `trackError.${error.code}`;
    const limits = { gap: SMALLEST_KEY_GAP, maxTime: LARGEST_KEY_TIME, maxCoordinate: LARGEST_COORDINATE };
    const message = isStringId(id) ? localizer.t(id, { key: error.key + 1, prev: error.key, ...limits }) : error.message;
    return localizer.t('refusal.core', { message });
  }
  return localizer.t('refusal.unknown', { message: errorDetail(error) });
}

/** The words for a model file that could not be used. */
export function modelErrorMessage(localizer: Localizer, error: unknown): string {
  if (error instanceof ModelLoadError) return localizer.t(`model.${error.reason}`, error.params);
  return localizer.t('model.broken', { name: '?', detail: errorDetail(error) });
}
