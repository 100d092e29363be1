import type { Object3D } from 'three';
import type { Track } from '../../core/types';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import type { ExportDialog } from './ExportDialog';

export interface GltfToolsDeps {
  readonly parent: HTMLElement;
  readonly localizer: Localizer;
  readonly toast: Toast;
  readonly track: () => Track;
  /** The model as shown (fitted). */
  readonly model: () => Object3D;
}

/** The glTF export, whose dialog and writers (three's GLTFExporter among them) are fetched on first use. */
export class GltfTools {
  private dialog: Promise<ExportDialog> | null = null;
  private loaded: ExportDialog | null = null;

  constructor(private readonly d: GltfToolsDeps) {}

  /** True while the export dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.loaded?.isOpen ?? false;
  }

  async openExport(): Promise<void> {
    const { localizer, toast } = this.d;
    this.dialog ??= import('./ExportDialog').then(({ ExportDialog }) =>
      new ExportDialog(this.d.parent, localizer, (name) => toast.show(localizer.t('file.saved', { name }), 'info')));
    try {
      this.loaded = await this.dialog;
    } catch (error) {
      this.dialog = null; // try again next time
      toast.show(localizer.t('export.loadFailed', { detail: error instanceof Error ? error.message : String(error) }), 'error');
      return;
    }
    this.loaded.open({ model: this.d.model(), track: this.d.track() });
  }
}
