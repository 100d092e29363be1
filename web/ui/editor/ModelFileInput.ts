import { element } from '../dom';
import type { Localizer } from '../strings';

/** Files of the model's picker, or dropped anywhere on the page (a drop may be a document or a program's output too). */
export class ModelFileInput {
  private readonly input = element('input', 'model-file-input');
  private readonly dropHint = element('div', 'drop-hint');
  private dragDepth = 0;

  constructor(parent: HTMLElement, localizer: Localizer, onFiles: (files: File[], via: 'picker' | 'drop') => void) {
    this.input.type = 'file';
    this.input.multiple = true;
    this.input.accept = '.obj,.mtl,.png,.jpg,.jpeg,.bmp,.gif,.webp,.glb,.gltf';
    this.input.hidden = true;
    this.input.addEventListener('change', () => {
      const files = [...(this.input.files ?? [])];
      this.input.value = ''; // the same file again still fires 'change'
      if (files.length) onFiles(files, 'picker');
    });
    this.dropHint.hidden = true;
    parent.append(this.input, this.dropHint);
    localizer.bind(() => (this.dropHint.textContent = localizer.t('model.dropHint')));

    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      this.dragDepth++;
      this.dropHint.hidden = false;
    });
    window.addEventListener('dragover', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
    });
    window.addEventListener('dragleave', () => {
      this.dragDepth = Math.max(0, this.dragDepth - 1);
      if (this.dragDepth === 0) this.dropHint.hidden = true;
    });
    window.addEventListener('drop', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      this.dragDepth = 0;
      this.dropHint.hidden = true;
      const files = [...(e.dataTransfer?.files ?? [])];
      if (files.length) onFiles(files, 'drop');
    });
  }

  /** Opens the file picker. */
  open(): void {
    this.input.click();
  }
}

function hasFiles(e: DragEvent): boolean {
  return e.dataTransfer?.types.includes('Files') ?? false;
}
