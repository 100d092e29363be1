import { LazyChunk } from '../../core/LazyChunk';
import type { Localizer } from '../strings';
import type { EmbedDialog, ShareDialog } from './shareEmbedDialogs';
import type { ShareInfo } from './ShareDialog';

interface Built {
  readonly share: ShareDialog;
  readonly embed: EmbedDialog;
}

/** The share and embed dialogs, whose code and words are fetched the first time one opens. */
export class DocumentDialogs {
  private readonly dialogs: LazyChunk<Built>;

  constructor(
    parent: HTMLElement,
    localizer: Localizer,
    /** The chunk could not be fetched (offline before it was cached); the next open tries again. */
    onLoadFailed: (error: unknown) => void,
  ) {
    this.dialogs = new LazyChunk(() => import('./shareEmbedDialogs').then(({ ShareDialog, EmbedDialog }) => ({
      share: new ShareDialog(parent, localizer),
      embed: new EmbedDialog(parent, localizer),
    })), onLoadFailed);
  }

  /** True while either dialog is open (the app's keys wait). */
  get isOpen(): boolean {
    const built = this.dialogs.loaded;
    return (built?.share.isOpen ?? false) || (built?.embed.isOpen ?? false);
  }

  /** Opens the share dialog on `info` (it copies the link at once). */
  async share(info: () => ShareInfo): Promise<void> {
    const built = await this.dialogs.load();
    if (built) await built.share.open(info());
  }

  /** Opens the embed dialog with the player address that `source` makes for a player query. */
  async embed(source: (query: string) => string): Promise<void> {
    (await this.dialogs.load())?.embed.open(source);
  }
}
