import type { Object3D } from 'three';
import type { Track } from '../../core/types';
import type { PoseSource } from '../../interchange/timedSamplers';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import type { ExportDialog } from './ExportDialog';
import { errorDetail } from '../../core/errorDetail';
import { LazyChunk } from '../../core/LazyChunk';

export interface GltfToolsDeps {
  readonly parent: HTMLElement;
  readonly localizer: Localizer;
  readonly toast: Toast;
  readonly track: () => Track;
  /** The document's poses from the core, as shown (a timing is resampled from them). */
  readonly pose: PoseSource;
  /** The model as shown (fitted). */
  readonly model: () => Object3D;
  /** Puts `track` in the document (one undoable step); false when the store refused it (and said why). */
  readonly replaceTrack: (track: Track) => boolean;
}

/** The glTF export and the motion from a glTF file, whose code (three's GLTFExporter among it) is fetched on first use. */
export class GltfTools {
  private readonly dialog = new LazyChunk(() => this.makeDialog(), (error) => this.loadFailed(error));
  private readonly motion = new LazyChunk(() => import('./motionFile'), (error) => this.loadFailed(error));
  private readonly motionInput = element('input', 'gltf-motion-input');

  constructor(private readonly d: GltfToolsDeps) {
    this.motionInput.type = 'file';
    this.motionInput.accept = '.glb,.gltf';
    this.motionInput.hidden = true;
    this.motionInput.addEventListener('change', () => {
      const file = this.motionInput.files?.[0];
      this.motionInput.value = ''; // the same file again still fires 'change'
      if (file) void this.openMotionFile(file);
    });
    d.parent.append(this.motionInput);
  }

  /** True while the export dialog is open (the app's keys wait). */
  get dialogOpen(): boolean {
    return this.dialog.loaded?.isOpen ?? false;
  }

  async openExport(): Promise<void> {
    (await this.dialog.load())?.open({ model: this.d.model(), track: this.d.track(), pose: this.d.pose });
  }

  /** Asks for a .glb / .gltf whose animation becomes the document's keys. */
  openMotion(): void {
    this.motionInput.click();
  }

  async openMotionFile(file: File): Promise<void> {
    const { localizer, toast } = this.d;
    const motion = await this.motion.load();
    if (!motion) return;
    try {
      const { track, report } = await motion.readMotionFile(file);
      if (this.d.replaceTrack(track)) toast.show(motion.motionOpenedText(localizer, file.name, report), 'info');
    } catch (error) {
      toast.show(motion.motionErrorText(localizer, file.name, error), 'error');
    }
  }

  private async makeDialog(): Promise<ExportDialog> {
    const { ExportDialog } = await import('./ExportDialog');
    const { parent, localizer, toast } = this.d;
    return new ExportDialog(parent, localizer, (name) => toast.show(localizer.t('file.saved', { name }), 'info'));
  }

  private loadFailed(error: unknown): void {
    this.d.toast.show(this.d.localizer.t('export.loadFailed', { detail: errorDetail(error) }), 'error');
  }
}
