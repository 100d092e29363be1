// The video and GIF export's arithmetic: which frames, at which times, with which GIF delays, at which size, in which codec.
import { describe, expect, it } from 'vitest';
import { chooseCodec, frameCount, frameTime, gifDelaysMs, gifSize, videoSize } from '../../web/export/video/frameSchedule';

describe('video frame schedule', () => {
  it('renders every frame from the first key time to the last, both ends included when the span is whole frames', () => {
    expect(frameCount(0, 1, 24)).toBe(25);
    expect(frameCount(1, 5, 30)).toBe(121);
    expect(frameCount(0.1, 4.1, 24)).toBe(97); // 4.1 − 0.1 is 3.9999999999999996 in floating point
    expect(frameCount(0, 1.01, 24)).toBe(25);
    expect(frameCount(2, 2, 60)).toBe(1);
    expect([0, 12, 24].map((i) => frameTime(0.5, 1.5, 24, i))).toEqual([0.5, 1, 1.5]);
    expect(frameTime(0, 1.01, 24, 24)).toBe(1);
  });

  it('GIF delays are whole centiseconds of at least 2, adding up to the clip\'s time', () => {
    expect(gifDelaysMs(4, 25)).toEqual([40, 40, 40, 40]);
    const at24 = gifDelaysMs(24, 24);
    expect(at24.every((d) => d === 40 || d === 50)).toBe(true);
    expect(at24.reduce((a, b) => a + b, 0)).toBe(1000);
    expect(gifDelaysMs(10, 50)).toEqual(Array(10).fill(20));
    expect(() => gifDelaysMs(3, 60)).toThrow(RangeError);
  });

  it('sizes: 720p and 1080p; a GIF 480 px wide at 16:9 by default, even sides', () => {
    expect(videoSize('720p')).toEqual({ width: 1280, height: 720 });
    expect(videoSize('1080p')).toEqual({ width: 1920, height: 1080 });
    expect(gifSize()).toEqual({ width: 480, height: 270 });
    expect(gifSize(321)).toEqual({ width: 322, height: 182 });
  });

  it('MP4 takes H.264; without it, WebM with VP9 (or VP8); nothing when no codec encodes', async () => {
    const only = (codecs: string[]) => async (c: string) => codecs.includes(c);
    expect(await chooseCodec('mp4', only(['avc', 'vp9']))).toEqual({ container: 'mp4', codec: 'avc', fallback: false });
    expect(await chooseCodec('mp4', only(['vp9', 'vp8']))).toEqual({ container: 'webm', codec: 'vp9', fallback: true });
    expect(await chooseCodec('webm', only(['avc', 'vp8']))).toEqual({ container: 'webm', codec: 'vp8', fallback: false });
    expect(await chooseCodec('mp4', only([]))).toBeNull();
  });
});
