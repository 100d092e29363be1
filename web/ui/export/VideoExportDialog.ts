import 'virtual:strings/videoExport'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { Track } from '../../core/types';
import type { Stage } from '../../scene/Stage';
import { encodeGif, encodeVideo, pickCodec, type FrameJob } from '../../export/video/encodeFrames';
import { FrameGrabber } from '../../export/video/FrameGrabber';
import {
  frameCount, frameTime, GIF_RATES, gifSize, VIDEO_RATES, VIDEO_SIZES, videoSize,
  type CodecChoice, type VideoFormat, type VideoSizeName,
} from '../../export/video/frameSchedule';
import { Dialog } from '../document/Dialog';
import { downloadBlob } from '../document/DocumentFileIo';
import { button, element } from '../dom';
import { methodWords } from '../methodWords';
import type { Localizer } from '../strings';
import { FormatChoice } from './FormatChoice';
import './export.css';
import './video.css';
import { errorDetail } from '../../core/errorDetail';

/** What a video is made of: the view, the animated span and a way to show any time in it. */
export interface VideoSource {
  readonly stage: Stage;
  readonly start: number;
  readonly end: number;
  /** The track whose methods the badge names. */
  readonly track: Track;
  /** Poses everything at `time` (the object, compare ghosts, overlays) without drawing. */
  showFrame(time: number): void;
  /** Puts the playhead back as it was before the export. */
  restore(): void;
}

const FORMATS: readonly VideoFormat[] = ['mp4', 'webm', 'gif'];
const GIF_WIDTHS = [320, 480, 640] as const;
const DEFAULT_FPS = { video: 30, gif: 25 };
const CODEC_NAMES = { avc: 'H.264', vp9: 'VP9', vp8: 'VP8' } as const;
const FILE_STEM = 'keyframes';

/** The video and GIF export: format, rate, size, badge; a progress bar and Cancel while it renders frame by frame. */
export class VideoExportDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly formats = new FormatChoice(FORMATS, 'video-format', 'mp4', () => this.fillOptions());
  private readonly fps = element('select');
  private readonly size = element('select');
  private readonly fpsLabel = element('label', 'video-option');
  private readonly sizeLabel = element('label', 'video-option');
  private readonly badge = element('input');
  private readonly badgeLabel = element('label', 'video-option');
  private readonly summary = element('p', 'kf-dialog-text video-summary');
  private readonly start = button('kf-copy-button export-download', () => void this.run());
  private readonly cancel = button('kf-copy-button video-cancel', () => this.abort?.abort());
  private readonly bar = element('progress', 'video-progress');
  private readonly status = element('p', 'kf-dialog-text video-status');
  private readonly problem = element('p', 'export-problem');
  private source: VideoSource | null = null;
  private abort: AbortController | null = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.dialog = new Dialog(parent, localizer, 'video.title', 'video-dialog');
    this.fpsLabel.append(document.createTextNode(''), this.fps);
    this.sizeLabel.append(document.createTextNode(''), this.size);
    this.badge.type = 'checkbox';
    this.badge.checked = true;
    this.badgeLabel.append(this.badge, document.createTextNode(''));
    this.fps.addEventListener('change', () => this.showSummary());
    const options = element('div', 'video-options');
    options.append(this.fpsLabel, this.sizeLabel, this.badgeLabel);
    const actions = element('div', 'video-actions');
    actions.append(this.start, this.cancel);
    this.bar.max = 1;
    this.problem.hidden = true;
    this.dialog.body.append(this.intro, this.formats.root, options, this.summary, actions, this.bar, this.status, this.problem);
    // Closing the dialog (Esc, ×, the backdrop) stops an export under way.
    this.dialog.root.addEventListener('close', () => this.abort?.abort());
    this.setBusy(false);
    localizer.bind(() => this.render());
  }

  get isOpen(): boolean {
    return this.dialog.isOpen;
  }

  open(source: VideoSource): void {
    this.source = source;
    this.problem.hidden = true;
    this.status.textContent = '';
    this.render();
    this.dialog.open();
    this.start.focus();
  }

  private render(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.intro.textContent = t('video.intro');
    this.formats.relabel(t('video.format'), (format) => t(`video.${format}`));
    this.fpsLabel.firstChild!.textContent = t('video.fps');
    this.sizeLabel.firstChild!.textContent = t('video.size');
    this.badgeLabel.lastChild!.textContent = t('video.badge');
    this.start.textContent = t('video.start');
    this.cancel.textContent = t('video.cancel');
    this.bar.setAttribute('aria-label', t('video.progressName'));
    this.fillOptions();
  }

  /** The rates and sizes the format offers, keeping the chosen ones where they still apply. */
  private fillOptions(): void {
    const t = this.localizer.t.bind(this.localizer);
    const gif = this.formats.value === 'gif';
    const rates: readonly number[] = gif ? GIF_RATES : VIDEO_RATES;
    const fps = rates.includes(Number(this.fps.value)) ? Number(this.fps.value) : DEFAULT_FPS[gif ? 'gif' : 'video'];
    this.fps.replaceChildren(...rates.map((r) => new Option(t('video.fpsValue', { fps: r }), String(r), false, r === fps)));
    const sizes = gif ? GIF_WIDTHS.map((w) => ({ value: String(w), ...gifSize(w) })) : VIDEO_SIZES.map((name) => ({ value: name, ...videoSize(name) }));
    const chosen = sizes.some((s) => s.value === this.size.value) ? this.size.value : sizes[gif ? 1 : 0].value;
    this.size.replaceChildren(...sizes.map((s) => new Option(t('video.sizeValue', s), s.value, false, s.value === chosen)));
    this.showSummary();
  }

  private showSummary(): void {
    const s = this.source;
    if (!s) return;
    const fps = Number(this.fps.value);
    this.summary.textContent = this.localizer.t('video.summary', { frames: frameCount(s.start, s.end, fps), seconds: (s.end - s.start).toFixed(2) });
  }

  private setBusy(busy: boolean): void {
    this.start.disabled = busy;
    this.cancel.hidden = !busy;
    this.bar.hidden = !busy;
    for (const input of [...this.formats.inputs, this.fps, this.size, this.badge]) input.disabled = busy;
  }

  private async run(): Promise<void> {
    const s = this.source;
    if (!s || this.abort) return;
    const t = this.localizer.t.bind(this.localizer);
    const format = this.formats.value;
    const fps = Number(this.fps.value);
    const size = format === 'gif' ? gifSize(Number(this.size.value)) : videoSize(this.size.value as VideoSizeName);
    this.problem.hidden = true;
    this.status.textContent = '';
    let choice: CodecChoice | null = null;
    if (format !== 'gif') {
      choice = await pickCodec(format, size.width, size.height);
      if (!choice) return this.showProblem(t('video.noCodec'));
    }
    const frames = frameCount(s.start, s.end, fps);
    const grabber = new FrameGrabber(s.stage, size.width, size.height, this.badge.checked ? this.badgeText(s.track) : null);
    const abort = (this.abort = new AbortController());
    this.setBusy(true);
    this.bar.value = 0;
    const began = performance.now();
    const job: FrameJob = {
      canvas: grabber.canvas, frames, fps, signal: abort.signal,
      draw: (i) => {
        s.showFrame(frameTime(s.start, s.end, fps, i));
        grabber.grab();
      },
      progress: (done) => {
        this.bar.value = done / frames;
        this.status.textContent = t('video.progress', { done, frames });
      },
    };
    try {
      const blob = choice ? await encodeVideo(job, choice) : await encodeGif(job);
      const name = `${FILE_STEM}.${choice?.container ?? 'gif'}`;
      downloadBlob(blob, name);
      const codec = choice ? CODEC_NAMES[choice.codec] : 'GIF';
      const done = t('video.done', { name, codec, frames, ...size, kb: Math.round(blob.size / 1024), ms: Math.round((performance.now() - began) / frames) });
      this.status.textContent = choice?.fallback ? `${t('video.fallback', { codec })} ${done}` : done;
      this.status.dataset.codec = choice?.codec ?? 'gif';
    } catch (error) {
      if (abort.signal.aborted) this.status.textContent = t('video.cancelled');
      else this.showProblem(t('video.failed', { detail: errorDetail(error) }));
    } finally {
      this.abort = null;
      grabber.dispose();
      s.restore();
      this.setBusy(false);
    }
  }

  /** The method badge's words on one line. */
  private badgeText(track: Track): string {
    const t = this.localizer.t.bind(this.localizer);
    const { position, orientation } = methodWords(this.localizer, track);
    return `${t('badge.position')} ${position}   ${t('badge.orientation')} ${orientation}`;
  }

  private showProblem(text: string): void {
    this.problem.hidden = false;
    this.problem.textContent = text;
  }
}
