import 'virtual:strings/exportDialog'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { Object3D } from 'three';
import type { Track } from '../../core/types';
import { exportMotion, type GltfFormat } from '../../interchange/gltfExport';
import { GltfExportError } from '../../interchange/GltfExportError';
import { gltfMotion, type GltfMotion } from '../../interchange/gltfMotion';
import type { PoseSource } from '../../interchange/timedSamplers';
import { Dialog } from '../document/Dialog';
import { downloadBlob } from '../document/DocumentFileIo';
import { button, element } from '../dom';
import type { Localizer } from '../strings';
import { exportReportLines } from './exportReportLines';
import { FormatChoice } from './FormatChoice';
import './export.css';
import { errorDetail } from '../../core/errorDetail';

/** What is exported: the shown model and the document's track. */
export interface ExportSource {
  readonly model: Object3D;
  readonly track: Track;
  /** The track's poses from the core (a timing is resampled from them). */
  readonly pose?: PoseSource;
}

const FORMATS: readonly GltfFormat[] = ['glb', 'gltf'];
const MIME: Record<GltfFormat, string> = { glb: 'model/gltf-binary', gltf: 'model/gltf+json' };
export const EXPORT_FILE_STEM = 'keyframes';

/** The glTF export: what the file keeps exactly and what it resamples, the format, and the download. */
export class ExportDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly lines = element('ul', 'kf-dialog-notes export-report');
  private readonly formats = new FormatChoice(FORMATS, 'export-format', 'glb');
  private readonly download = button('kf-copy-button export-download', () => void this.save());
  private readonly problem = element('p', 'export-problem');
  private source: ExportSource | null = null;
  /** The source's motion, made once when the dialog opens; else why it cannot be written. */
  private motion: GltfMotion | null = null;
  private refusal: unknown = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly saved: (name: string) => void) {
    this.dialog = new Dialog(parent, localizer, 'export.title', 'export-dialog');
    this.problem.hidden = true;
    this.dialog.body.append(this.intro, this.lines, this.formats.root, this.download, this.problem);
    localizer.bind(() => this.render());
  }

  get isOpen(): boolean {
    return this.dialog.isOpen;
  }

  open(source: ExportSource): void {
    this.source = source;
    this.motion = null;
    this.refusal = null;
    try {
      this.motion = gltfMotion(source.track, { pose: source.pose });
    } catch (error) {
      this.refusal = error;
    }
    this.problem.hidden = true;
    this.render();
    this.dialog.open();
    this.download.focus();
  }

  private render(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.intro.textContent = t('export.intro');
    this.formats.relabel(t('export.format'), (format) => t(`export.${format}`));
    this.download.textContent = t('export.download');
    if (!this.source) return;
    if (this.motion) {
      this.lines.replaceChildren(...exportReportLines(this.localizer, this.motion.report).map((line) => element('li', '', line)));
      this.download.disabled = false;
    } else {
      this.lines.replaceChildren();
      this.download.disabled = true;
      this.showProblem(this.refusal);
    }
  }

  private async save(): Promise<void> {
    const motion = this.motion;
    if (!this.source || !motion) return;
    const format = this.formats.value;
    this.download.disabled = true;
    try {
      const { data } = await exportMotion(this.source.model, motion, format);
      const name = `${EXPORT_FILE_STEM}.${format}`;
      downloadBlob(new Blob([data as BlobPart], { type: MIME[format] }), name);
      this.saved(name);
    } catch (error) {
      this.showProblem(error);
    } finally {
      this.download.disabled = false;
    }
  }

  private showProblem(error: unknown): void {
    const t = this.localizer.t.bind(this.localizer);
    this.problem.hidden = false;
    this.problem.textContent = error instanceof GltfExportError
      ? t(`export.${error.reason}`, error.params)
      : t('export.failed', { detail: errorDetail(error) });
  }
}
