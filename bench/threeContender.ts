// three.js AnimationMixer: per object a clip of a VectorKeyframeTrack (position, InterpolateSmooth for
// Hermite/Catmull-Rom, InterpolateLinear for linear) and a QuaternionKeyframeTrack (slerp, or
// InterpolateDiscrete for 'none'), one mixer for all, then updateMatrix() per object. Its smooth
// interpolant's tangents differ from Catmull-Rom's on uneven keys, but the work per sample is the same.
import {
  AnimationClip, AnimationMixer, InterpolateDiscrete, InterpolateLinear, InterpolateSmooth, Object3D,
  QuaternionKeyframeTrack, VectorKeyframeTrack, type InterpolationModes,
} from 'three';
import type { Track } from '../web/core/types';
import type { Contender } from './contenders';
import { FRAME_SECONDS } from './measure';

const POSITION_MODES: Partial<Record<Track['position'], InterpolationModes>> = { linear: InterpolateLinear, hermite: InterpolateSmooth };
const ROTATION_MODES: Partial<Record<Track['orientation'], InterpolationModes>> = { none: InterpolateDiscrete, slerp: InterpolateLinear };

/** The unit quaternions of a track's keys, flattened (three.js's tracks expect them normalized). */
function quaternions(track: Track): number[] {
  return track.keys.flatMap((k) => {
    const n = Math.hypot(...k.rotation);
    return k.rotation.map((c) => c / n);
  });
}

export const threeContender: Contender = {
  name: 'three.js AnimationMixer',
  supports: (track) => POSITION_MODES[track.position] !== undefined && ROTATION_MODES[track.orientation] !== undefined,
  prepare(tracks, offsets) {
    const root = new Object3D();
    const mixer = new AnimationMixer(root);
    const objects = tracks.map((track, i) => {
      const object = new Object3D();
      object.matrixAutoUpdate = false;
      const times = track.keys.map((k) => k.time);
      const clip = new AnimationClip(`track${i}`, -1, [
        new VectorKeyframeTrack('.position', times, track.keys.flatMap((k) => k.position), POSITION_MODES[track.position]),
        new QuaternionKeyframeTrack('.quaternion', times, quaternions(track), ROTATION_MODES[track.orientation]),
      ]);
      const action = mixer.clipAction(clip, object);
      action.time = offsets[i];
      action.play();
      return object;
    });
    let started = false;
    return {
      frame() {
        mixer.update(started ? FRAME_SECONDS : 0); // the first frame samples at the offsets, as the others at time 0
        started = true;
        for (let i = 0; i < objects.length; i++) objects[i].updateMatrix();
      },
      pose: (i, out) => out.set(objects[i].matrix.elements),
      dispose: () => mixer.stopAllAction(),
    };
  },
};
