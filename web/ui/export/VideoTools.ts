import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import type { VideoSource } from './VideoExportDialog';
import { errorDetail } from '../../core/errorDetail';
import { LazyChunk } from '../../core/LazyChunk';

export interface VideoToolsDeps {
  readonly parent: HTMLElement;
  readonly localizer: Localizer;
  readonly toast: Toast;
  /** What to film, read when the dialog opens. */
  readonly source: () => VideoSource;
}

/** The video and GIF export, whose dialog and encoders (mediabunny, gifenc) are fetched on first use. */
export class VideoTools {
  private readonly dialog = new LazyChunk(
    () => import('./VideoExportDialog').then(({ VideoExportDialog }) => new VideoExportDialog(this.d.parent, this.d.localizer)),
    (error) => this.d.toast.show(this.d.localizer.t('video.loadFailed', { detail: errorDetail(error) }), 'error'),
  );

  constructor(private readonly d: VideoToolsDeps) {}

  /** True while the dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.dialog.loaded?.isOpen ?? false;
  }

  async openExport(): Promise<void> {
    (await this.dialog.load())?.open(this.d.source());
  }
}
