import { Group, type Object3D } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import type { Track } from '../core/types';
import { readGlb, writeEmbeddedGltf, writeGlb } from './glbContainer';
import { gltfMotion, type GltfMotion, type GltfMotionOptions, type MotionReport } from './gltfMotion';
import { withMotion } from './withMotion';

/** The name of the animated node (the model hangs below it, as in the app's scene). */
export const OBJECT_NODE_NAME = 'keyframe-studio-object';
export const ANIMATION_NAME = 'keyframes';

export type GltfFormat = 'glb' | 'gltf';

export interface GltfExport {
  /** A .glb's bytes or a .gltf's text. */
  readonly data: Uint8Array | string;
  readonly report: MotionReport;
}

/**
 * `model` (fitted, as shown) under one node that `track` animates. three's GLTFExporter writes the
 * model; the animation is written here, because the exporter would turn every smooth curve into
 * LINEAR keys and drop Euler-angle motion.
 */
export async function exportGltf(model: Object3D, track: Track, format: GltfFormat, options: GltfMotionOptions = {}): Promise<GltfExport> {
  return exportMotion(model, gltfMotion(track, options), format);
}

/** exportGltf with the motion already made (the dialog makes it once, to show its report). */
export async function exportMotion(model: Object3D, motion: GltfMotion, format: GltfFormat): Promise<GltfExport> {
  const root = new Group();
  root.name = OBJECT_NODE_NAME;
  root.add(model.clone());
  const glb = (await new GLTFExporter().parseAsync(root, { binary: true, trs: true })) as ArrayBuffer;
  const asset = readGlb(new Uint8Array(glb));
  const node = asset.json.nodes?.findIndex((n) => n.name === OBJECT_NODE_NAME) ?? -1;
  if (node < 0) throw new Error('the exporter wrote no object node');
  const animated = withMotion(asset, node, motion, ANIMATION_NAME);
  animated.json.asset.generator = `Keyframe Studio (${asset.json.asset.generator ?? 'three.js'})`;
  return { data: format === 'glb' ? writeGlb(animated) : writeEmbeddedGltf(animated), report: motion.report };
}
