import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import type { VideoExportDialog, VideoSource } from './VideoExportDialog';
import { errorDetail } from '../../core/errorDetail';

export interface VideoToolsDeps {
  readonly parent: HTMLElement;
  readonly localizer: Localizer;
  readonly toast: Toast;
  /** What to film, read when the dialog opens. */
  readonly source: () => VideoSource;
}

/** The video and GIF export, whose dialog and encoders (mediabunny, gifenc) are fetched on first use. */
export class VideoTools {
  private dialog: Promise<VideoExportDialog> | null = null;
  private loaded: VideoExportDialog | null = null;

  constructor(private readonly d: VideoToolsDeps) {}

  /** True while the dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.loaded?.isOpen ?? false;
  }

  async openExport(): Promise<void> {
    const { localizer, toast } = this.d;
    this.dialog ??= import('./VideoExportDialog').then(({ VideoExportDialog }) => new VideoExportDialog(this.d.parent, localizer));
    try {
      this.loaded = await this.dialog;
    } catch (error) {
      this.dialog = null; // try again next time
      toast.show(localizer.t('video.loadFailed', { detail: errorDetail(error) }), 'error');
      return;
    }
    this.loaded.open(this.d.source());
  }
}
