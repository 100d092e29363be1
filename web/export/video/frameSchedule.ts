/** The frame rates a video is offered at (frames per second). */
export const VIDEO_RATES = [24, 30, 60] as const;
/** GIF frame rates: a GIF's delays are whole centiseconds and browsers slow anything under 2 cs down. */
export const GIF_RATES = [10, 15, 25, 50] as const;
export const VIDEO_SIZES = ['720p', '1080p'] as const;
export type VideoSizeName = (typeof VIDEO_SIZES)[number];
export type VideoFormat = 'mp4' | 'webm' | 'gif';
export type VideoContainer = 'mp4' | 'webm';
/** mediabunny's names: H.264, VP9, VP8. */
export type VideoCodecName = 'avc' | 'vp9' | 'vp8';

/** A floating-point span just under a whole number of frames still counts as that many. */
const FRAME_SLACK = 1e-6;
/** The shortest GIF delay browsers keep (centiseconds). */
const MIN_GIF_DELAY_CS = 2;
export const DEFAULT_GIF_WIDTH = 480;

/** How many frames show the span from `start` to `end` at `fps`: both ends when the span is whole frames. */
export function frameCount(start: number, end: number, fps: number): number {
  return Math.floor(Math.max(0, end - start) * fps + FRAME_SLACK) + 1;
}

/** The playhead time of frame `index` (never past the last key). */
export function frameTime(start: number, end: number, fps: number, index: number): number {
  return Math.min(end, start + index / fps);
}

/**
 * Each GIF frame's delay in milliseconds, whole centiseconds whose running sum stays within half a centisecond of
 * the true time (24 fps: 40 and 50 ms in turn). Rates above 50 fps cannot be kept and are refused.
 */
export function gifDelaysMs(frames: number, fps: number): number[] {
  if (100 / fps < MIN_GIF_DELAY_CS) throw new RangeError(`a GIF cannot show ${fps} frames per second`);
  const delays: number[] = [];
  for (let i = 0; i < frames; i++) delays.push((Math.round(((i + 1) * 100) / fps) - Math.round((i * 100) / fps)) * 10);
  return delays;
}

const even = (n: number) => 2 * Math.round(n / 2);

export function videoSize(name: VideoSizeName): { width: number; height: number } {
  return name === '1080p' ? { width: 1920, height: 1080 } : { width: 1280, height: 720 };
}

/** A GIF `width` wide at 16:9, both sides even (what encoders and players like). */
export function gifSize(width = DEFAULT_GIF_WIDTH): { width: number; height: number } {
  const w = even(width);
  return { width: w, height: even((w * 9) / 16) };
}

export interface CodecChoice {
  readonly container: VideoContainer;
  readonly codec: VideoCodecName;
  /** MP4 was asked for, but this browser encodes no H.264: WebM instead. */
  readonly fallback: boolean;
}

const CODECS: Record<VideoContainer, readonly VideoCodecName[]> = { mp4: ['avc'], webm: ['vp9', 'vp8'] };

/** The container and codec for `format`: MP4 with H.264 where the browser encodes it, else WebM (VP9, VP8); null if none. */
export async function chooseCodec(format: VideoContainer, canEncode: (codec: VideoCodecName) => Promise<boolean>): Promise<CodecChoice | null> {
  const order: VideoContainer[] = format === 'mp4' ? ['mp4', 'webm'] : ['webm'];
  for (const container of order) {
    for (const codec of CODECS[container]) if (await canEncode(codec)) return { container, codec, fallback: container !== format };
  }
  return null;
}
