import type { Localizer } from '../strings';
import type { EmbedDialog, ShareDialog } from './shareEmbedDialogs';
import type { ShareInfo } from './ShareDialog';

interface Built {
  readonly share: ShareDialog;
  readonly embed: EmbedDialog;
}

/** The share and embed dialogs, whose code and words are fetched the first time one opens. */
export class DocumentDialogs {
  private loading: Promise<Built> | null = null;
  private built: Built | null = null;

  constructor(
    private readonly parent: HTMLElement,
    private readonly localizer: Localizer,
    /** The chunk could not be fetched (offline before it was cached); the next open tries again. */
    private readonly onLoadFailed: (error: unknown) => void,
  ) {}

  /** True while either dialog is open (the app's keys wait). */
  get isOpen(): boolean {
    return (this.built?.share.isOpen ?? false) || (this.built?.embed.isOpen ?? false);
  }

  /** Opens the share dialog on `info` (it copies the link at once). */
  async share(info: () => ShareInfo): Promise<void> {
    const built = await this.load();
    if (built) await built.share.open(info());
  }

  /** Opens the embed dialog with the player address that `source` makes for a player query. */
  async embed(source: (query: string) => string): Promise<void> {
    (await this.load())?.embed.open(source);
  }

  private async load(): Promise<Built | null> {
    this.loading ??= import('./shareEmbedDialogs').then(({ ShareDialog, EmbedDialog }) => ({
      share: new ShareDialog(this.parent, this.localizer),
      embed: new EmbedDialog(this.parent, this.localizer),
    }));
    try {
      this.built = await this.loading;
      return this.built;
    } catch (error) {
      this.loading = null;
      this.onLoadFailed(error);
      return null;
    }
  }
}
