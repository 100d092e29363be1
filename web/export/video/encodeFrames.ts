import { BufferTarget, CanvasSource, getFirstEncodableVideoCodec, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat } from 'mediabunny';
import { applyPalette, GIFEncoder, quantize } from 'gifenc';
import { chooseCodec, gifDelaysMs, type CodecChoice, type VideoCodecName, type VideoContainer } from './frameSchedule';

/** What an encoder needs: how many frames, each drawn into `canvas` by `draw(i)` when asked, and how to report. */
export interface FrameJob {
  readonly canvas: HTMLCanvasElement;
  readonly frames: number;
  readonly fps: number;
  readonly draw: (index: number) => void;
  readonly signal: AbortSignal;
  readonly progress: (done: number) => void;
}

/** Lets the page paint and handle input (the Cancel button) between frames. */
const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** The codec this browser will encode `format` with at `width`×`height`, or null. */
export function pickCodec(format: VideoContainer, width: number, height: number): Promise<CodecChoice | null> {
  return chooseCodec(format, async (codec: VideoCodecName) => (await getFirstEncodableVideoCodec([codec], { width, height, bitrate: QUALITY_HIGH })) !== null);
}

/** Encodes the frames as MP4 or WebM through WebCodecs, frame by frame with the encoder's backpressure; a Blob. */
export async function encodeVideo(job: FrameJob, choice: CodecChoice): Promise<Blob> {
  const format = choice.container === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat();
  const output = new Output({ format, target: new BufferTarget() });
  const source = new CanvasSource(job.canvas, { codec: choice.codec, bitrate: QUALITY_HIGH, keyFrameInterval: 1 });
  output.addVideoTrack(source, { frameRate: job.fps });
  await output.start();
  try {
    for (let i = 0; i < job.frames; i++) {
      job.signal.throwIfAborted();
      job.draw(i);
      await source.add(i / job.fps, 1 / job.fps);
      job.progress(i + 1);
      await nextTask();
    }
    job.signal.throwIfAborted();
    await output.finalize();
  } catch (error) {
    await output.cancel();
    throw error;
  }
  return new Blob([output.target.buffer!], { type: format.mimeType });
}

/** Encodes the frames as a looping GIF, each frame with its own 256-colour palette. */
export async function encodeGif(job: FrameJob): Promise<Blob> {
  const { canvas, frames } = job;
  const context = canvas.getContext('2d', { willReadFrequently: true })!;
  const delays = gifDelaysMs(frames, job.fps);
  const gif = GIFEncoder();
  for (let i = 0; i < frames; i++) {
    job.signal.throwIfAborted();
    job.draw(i);
    const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
    const palette = quantize(data, 256);
    gif.writeFrame(applyPalette(data, palette), canvas.width, canvas.height, { palette, delay: delays[i], repeat: 0 });
    job.progress(i + 1);
    await nextTask();
  }
  gif.finish();
  return new Blob([gif.bytes() as BlobPart], { type: 'image/gif' });
}
