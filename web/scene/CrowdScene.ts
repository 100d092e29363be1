import { Color, DynamicDrawUsage, InstancedMesh, type BufferGeometry, type Material, type Scene } from 'three';
import type { BatchSampler } from '../core/BatchSampler';
import { createBatch } from '../core/batches';
import type { Core } from '../core/Core';
import { mulberry32 } from '../core/mulberry32';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, type Key, type Quat, type Track } from '../core/types';

/** How many instances, and how their varied tracks are made. */
export interface CrowdOptions {
  /** Instances (default 10,000). */
  count?: number;
  /** Seed of the random tracks (default 1): the same seed, the same crowd. */
  seed?: number;
  /** Distance between neighbours' home points on the grid (default 2.5 scene units). */
  spacing?: number;
  /** Tint each instance by its position method (needs a material that honours instance colours; default true). */
  colorByMethod?: boolean;
}

const KEYS = 8;
const KEY_SECONDS = 1;
/** Smoothing of the averaged readout: about the last 30 frames. */
const AVERAGE_WEIGHT = 1 / 30;
const METHOD_COLORS = ['#e4572e', '#f3a712', '#29335c', '#669bbc', '#a8c686'];

/** A unit quaternion turning `yaw` about +Y and then `tilt` about the turned X axis. */
function heading(yaw: number, tilt: number): Quat {
  const [cy, sy, ct, st] = [Math.cos(yaw / 2), Math.sin(yaw / 2), Math.cos(tilt / 2), Math.sin(tilt / 2)];
  return [cy * st, sy * ct, -sy * st, cy * ct];
}

/** A looping track wandering around (x, z): 8 keys a second apart, the last one the first again. */
function crowdTrack(random: () => number, x: number, z: number): Track {
  const keys: Key[] = [];
  for (let i = 0; i < KEYS - 1; i++) {
    const position: Key['position'] = [x + 2 * random() - 1, 0.5 + random(), z + 2 * random() - 1];
    keys.push({ time: i * KEY_SECONDS, position, rotation: heading(2 * Math.PI * random(), 0.6 * (random() - 0.5)) });
  }
  keys.push({ ...keys[0], time: (KEYS - 1) * KEY_SECONDS });
  const pick = <T>(items: readonly T[]): T => items[Math.floor(random() * items.length)];
  return { keys, position: pick(POSITION_METHODS), orientation: pick(ORIENTATION_METHODS), tangents: pick(TANGENT_MODES), eulerOrder: pick(EULER_ORDERS) };
}

/**
 * A crowd: `count` instances of one geometry and material, each on its own random track (every method
 * mix) at its own time offset, all sampled by one WASM batch call per frame into one InstancedMesh.
 * Call update(time) right before rendering: the mesh's matrices are a view of WASM memory, which
 * anything that compiles a track in between could move.
 */
export class CrowdScene {
  /** The instanced mesh in the scene; its instanceMatrix.array is the batch's matrices. */
  readonly mesh: InstancedMesh;
  private readonly batch: BatchSampler;
  private lastMs = 0;
  private averageMs = 0;

  constructor(core: Core, private readonly scene: Scene, geometry: BufferGeometry, material: Material | Material[], options: CrowdOptions = {}) {
    const count = options.count ?? 10_000;
    const spacing = options.spacing ?? 2.5;
    const random = mulberry32(options.seed ?? 1);
    const side = Math.ceil(Math.sqrt(count));
    this.batch = createBatch(core, { loop: true, capacity: count });
    this.mesh = new InstancedMesh(geometry, material, count);
    this.mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    this.mesh.frustumCulled = false; // the instances move: a bounding sphere computed once would go stale
    const color = new Color();
    for (let i = 0; i < count; i++) {
      const track = crowdTrack(random, spacing * ((i % side) - side / 2), spacing * (Math.floor(i / side) - side / 2));
      this.batch.add(track, KEY_SECONDS * (KEYS - 1) * random());
      if (options.colorByMethod ?? true) this.mesh.setColorAt(i, color.set(METHOD_COLORS[POSITION_METHODS.indexOf(track.position)]));
    }
    scene.add(this.mesh);
    this.update(0);
  }

  /** Instances in the crowd. */
  get count(): number {
    return this.batch.size;
  }

  /** Which path samples: 'SIMD' or 'scalar'. */
  get path(): 'SIMD' | 'scalar' {
    return this.batch.simd ? 'SIMD' : 'scalar';
  }

  /** Samples every instance at `time` (seconds) and hands the matrices to the mesh (a view: no copy). */
  update(time: number): void {
    const start = performance.now();
    const matrices = this.batch.sample(time);
    this.lastMs = performance.now() - start;
    this.averageMs = this.averageMs === 0 ? this.lastMs : this.averageMs + AVERAGE_WEIGHT * (this.lastMs - this.averageMs);
    this.mesh.instanceMatrix.array = matrices; // the same view each frame unless the WASM memory grew
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  /** Milliseconds the last update spent sampling. */
  get samplingMs(): number {
    return this.lastMs;
  }

  /** Milliseconds per update spent sampling, averaged over about the last 30 frames. */
  get averageSamplingMs(): number {
    return this.averageMs;
  }

  /** A one-line frame-time readout, e.g. "10,000 instances · sampling 0.27 ms/frame (SIMD)". */
  readout(): string {
    return `${this.count.toLocaleString('en')} instances · sampling ${this.averageMs.toFixed(2)} ms/frame (${this.path})`;
  }

  /** Removes the mesh from the scene and frees the batch (the geometry and material stay the caller's). */
  dispose(): void {
    this.scene.remove(this.mesh);
    this.mesh.instanceMatrix.array = new Float32Array(this.mesh.instanceMatrix.array.length); // not a view of freed memory
    this.mesh.dispose();
    this.batch.dispose();
  }
}
