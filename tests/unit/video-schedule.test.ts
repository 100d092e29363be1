// The video and GIF export's arithmetic: which frames, at which times, with which GIF delays, at which size, in which
// codec; and the poses its frames show with a timing.
import { describe, expect, it } from 'vitest';
import { chooseCodec, frameCount, frameTime, gifDelaysMs, gifSize, videoSize } from '../../web/export/video/frameSchedule';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import type { CompiledTrack } from '../../web/core/Core';
import { defaultDocument, type StudioDocument } from '../../web/state/document/StudioDocument';
import { Playback } from '../../web/state/Playback';
import { TOLERANCE } from '../support/core';
import { newStore } from '../support/newStore';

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

describe('video frames of a timed document', () => {
  // A frame is posed as the dialog does it (web/ui/export/VideoExportDialog.ts → EditorApp's VideoSource.showFrame →
  // PlayerRuntime.showFrame): the playhead seeks frameTime(i) over the compiled track's span, and the scene samples
  // the store's compiled track there (StudioScene.showTime). The poses must be the timed motion's.
  const framePoses = (compiled: CompiledTrack, fps: number): { time: number; pose: Float64Array }[] => {
    const playback = new Playback(compiled.startTime);
    const frames = frameCount(compiled.startTime, compiled.endTime, fps);
    return Array.from({ length: frames }, (_, i) => {
      playback.pause();
      playback.seek(frameTime(compiled.startTime, compiled.endTime, fps, i));
      return { time: playback.time, pose: compiled.sample(playback.time, new Float64Array(16)) };
    });
  };
  const worstGap = (frames: { time: number; pose: Float64Array }[], ref: ReferenceTrack): number => {
    const want = new Float64Array(16);
    return Math.max(...frames.map(({ time, pose }) => Math.max(...Array.from(ref.sample(time, want), (v, k) => Math.abs(v - pose[k])))));
  };

  it('shows the warped motion the app shows, from the first key to the last', () => {
    const base = defaultDocument();
    for (const timing of [{ mode: 'constant-speed', ease: 'none', easeScope: 'whole' }, { mode: 'keys', ease: 'sine', easeScope: 'segment' }] as const) {
      const doc: StudioDocument = { ...base, track: { ...base.track, timing } };
      const store = newStore(doc);
      const frames = framePoses(store.compiled, 24);
      const keys = doc.track.keys;
      expect([frames[0].time, frames[frames.length - 1].time]).toEqual([keys[0].time, keys[keys.length - 1].time]);
      expect(frames.length).toBe(97);
      // The core agrees with the TS reference within its tolerance relative to the scene (the keys reach 5.2).
      expect(worstGap(frames, new ReferenceTrack(doc.track)), timing.mode).toBeLessThan(TOLERANCE * 6.2);
      // The same frames without the timing are far off: the check sees a timing dropped on the way.
      expect(worstGap(frames, new ReferenceTrack(base.track)), timing.mode).toBeGreaterThan(0.1);
    }
  });
});
