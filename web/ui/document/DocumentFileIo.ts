import { MAX_FILE_LENGTH, parseDocumentText, serializeDocument } from '../../state/persistence/DocumentCodec';
import { refusal, type ParseResult } from '../../state/persistence/documentSchema';
import { type SavedDocument } from '../../state/persistence/savedDocument';
import { element } from '../dom';

/** The name a saved document gets. */
export const DOCUMENT_FILE_NAME = 'keyframes.json';
/** Model files by name (everything the OBJ and glTF loaders read). */
const MODEL_FILE = /\.(obj|mtl|png|jpe?g|bmp|gif|webp|glb|gltf)$/i;
const DOCUMENT_FILE = /\.json$/i;
/** How long a download's blob URL lives (the browser has taken the file long before). */
const REVOKE_AFTER_MS = 60_000;

/** Offers `doc` as a .json download (a blob URL: nothing leaves the machine). */
export function downloadDocument(doc: SavedDocument, name = DOCUMENT_FILE_NAME): void {
  downloadBlob(new Blob([serializeDocument(doc)], { type: 'application/json' }), name);
}

/** Offers `blob` as a download named `name`, through a blob URL. */
export function downloadBlob(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const link = element('a');
  link.href = url;
  link.download = name;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), REVOKE_AFTER_MS);
}

/** The document in `file`, through the one validator; never throws. */
export async function readDocumentFile(file: Blob): Promise<ParseResult> {
  // UTF-8 takes at most 4 bytes per character: a larger file cannot be within the limit, so it is not read.
  if (file.size > 4 * MAX_FILE_LENGTH) return refusal('tooLong', '', { limit: 'fileLength', max: MAX_FILE_LENGTH });
  try {
    return parseDocumentText(await file.text());
  } catch {
    return refusal('badFile');
  }
}

/** Whether `file` is a document rather than a model: by its name, else by its first character ('{'). */
export async function isDocumentFile(file: File): Promise<boolean> {
  if (DOCUMENT_FILE.test(file.name) || file.type === 'application/json') return true;
  if (MODEL_FILE.test(file.name)) return false;
  try {
    return /^\uFEFF?\s*\{/.test(await file.slice(0, 256).text());
  } catch {
    return false;
  }
}

/** Splits dropped or picked files into documents and model files. */
export async function sortFiles(files: readonly File[]): Promise<{ documents: File[]; models: File[] }> {
  const isDocument = await Promise.all(files.map(isDocumentFile));
  return { documents: files.filter((_, i) => isDocument[i]), models: files.filter((_, i) => !isDocument[i]) };
}

/** A file picker for one file: .json documents unless `accept` says otherwise. */
export class DocumentFilePicker {
  private readonly input = element('input', 'document-file-input');

  constructor(parent: HTMLElement, onFile: (file: File) => void, accept = '.json,application/json') {
    this.input.type = 'file';
    this.input.accept = accept;
    this.input.hidden = true;
    this.input.addEventListener('change', () => {
      const file = this.input.files?.[0];
      this.input.value = ''; // the same file again still fires 'change'
      if (file) onFile(file);
    });
    parent.append(this.input);
  }

  open(): void {
    this.input.click();
  }
}
