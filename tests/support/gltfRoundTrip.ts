// Plays a glTF file's first animation as three.js would on a page: GLTFLoader, then AnimationMixer.
import { AnimationMixer, LoopOnce, type Object3D } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import validator from 'gltf-validator';
import { installGltfShims } from './gltfNode';

installGltfShims();

/** The file parsed by three's GLTFLoader (a .glb's bytes or a .gltf's text). */
export function loadGltf(data: Uint8Array | string): Promise<GLTF> {
  const input = typeof data === 'string' ? data : data.slice().buffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(input, '', resolve, reject));
}

/** The Khronos validator's verdict. */
export async function validate(data: Uint8Array | string): Promise<{ errors: number; warnings: number; messages: string[] }> {
  const bytes = typeof data === 'string' ? new TextEncoder().encode(data) : data;
  const result = await validator.validateBytes(bytes);
  const messages = result.issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);
  return { errors: result.issues.numErrors, warnings: result.issues.numWarnings, messages };
}

/** A player of the file's first animation: the node named `nodeName` at any time. */
export function player(gltf: GLTF, nodeName: string): (time: number) => Object3D {
  const node = gltf.scene.getObjectByName(nodeName);
  if (!node) throw new Error(`no node ${nodeName}`);
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  return (time) => {
    action.reset(); // a finished LoopOnce action stays paused at its end
    mixer.setTime(time);
    return node;
  };
}
