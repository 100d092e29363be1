import type { Object3D } from 'three';
import type { Track } from '../../core/types';
import { element } from '../dom';
import type { Localizer } from '../strings';
import type { Toast } from '../Toast';
import type { ExportDialog } from './ExportDialog';
import { errorDetail } from '../../core/errorDetail';

export interface GltfToolsDeps {
  readonly parent: HTMLElement;
  readonly localizer: Localizer;
  readonly toast: Toast;
  readonly track: () => Track;
  /** The model as shown (fitted). */
  readonly model: () => Object3D;
  /** Puts `track` in the document (one undoable step); false when the store refused it (and said why). */
  readonly replaceTrack: (track: Track) => boolean;
}

/** The glTF export and the motion from a glTF file, whose code (three's GLTFExporter among it) is fetched on first use. */
export class GltfTools {
  private dialog: Promise<ExportDialog> | null = null;
  private loaded: ExportDialog | null = null;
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
      toast.show(localizer.t('export.loadFailed', { detail: errorDetail(error) }), 'error');
      return;
    }
    this.loaded.open({ model: this.d.model(), track: this.d.track() });
  }

  /** Asks for a .glb / .gltf whose animation becomes the document's keys. */
  openMotion(): void {
    this.motionInput.click();
  }

  async openMotionFile(file: File): Promise<void> {
    const { localizer, toast } = this.d;
    let motion: typeof import('./motionFile');
    try {
      motion = await import('./motionFile');
    } catch (error) {
      toast.show(localizer.t('export.loadFailed', { detail: errorDetail(error) }), 'error');
      return;
    }
    try {
      const { track, report } = await motion.readMotionFile(file);
      if (this.d.replaceTrack(track)) toast.show(motion.motionOpenedText(localizer, file.name, report), 'info');
    } catch (error) {
      toast.show(motion.motionErrorText(localizer, file.name, error), 'error');
    }
  }
}
