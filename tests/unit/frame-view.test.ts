// Frame-all: every key fits the free part of the view, by the horizontal and the vertical field of view, tightly.
import fc from 'fast-check';
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { fitView, type ViewBasis } from '../../web/scene/stageCamera';

/** A camera looking from `from` at the origin, and its right, up and back axes. */
function cameraFrom(from: readonly [number, number, number], fov: number, aspect: number): { camera: PerspectiveCamera; basis: ViewBasis } {
  const camera = new PerspectiveCamera(fov, aspect, 0.1, 1000);
  camera.position.set(...from);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const axis = (i: number) => new Vector3().setFromMatrixColumn(camera.matrixWorld, i).toArray() as [number, number, number];
  return { camera, basis: { right: axis(0), up: axis(1), back: axis(2) } };
}

/** Fits `points` and returns the largest |x| and |y| in normalised device coordinates, and the nearest depth. */
function fitAndProject(points: number[][], from: [number, number, number], fov: number, aspect: number, radius: number) {
  const { camera, basis } = cameraFrom(from, fov, aspect);
  const position = [0, 0, 0];
  const target = [0, 0, 0];
  fitView(points.flat(), basis, Math.tan((fov * Math.PI) / 360), aspect, radius, position, target);
  camera.position.fromArray(position);
  camera.updateMatrixWorld();
  camera.updateProjectionMatrix();
  const toTarget = new Vector3().fromArray(target).sub(camera.position).normalize();
  const look = new Vector3().fromArray(basis.back).negate();
  let x = 0;
  let y = 0;
  for (const p of points) {
    const v = new Vector3(p[0], p[1], p[2]).project(camera);
    x = Math.max(x, Math.abs(v.x));
    y = Math.max(y, Math.abs(v.y));
  }
  return { x, y, along: toTarget.dot(look) };
}

const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
const point = fc.tuple(coordinate, coordinate, coordinate);

describe('fitView', () => {
  it('puts every point inside the view and touches its edge on one axis', () => {
    fc.assert(fc.property(
      fc.array(point, { minLength: 2, maxLength: 12 }),
      fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.2, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
      fc.constantFrom(0.45, 0.75, 1, 1.6, 2.4),
      (points, dir, aspect) => {
        const from: [number, number, number] = [dir[0] * 20 + 0.01, dir[1] * 20, dir[2] * 20 + 0.01];
        // Points (nearly) on one line of sight are held off by the near plane, not by the view's edges.
        const { basis } = cameraFrom(from, 42, aspect);
        const across = (axis: ArrayLike<number>) => points.map((p) => p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2]);
        const extent = (axis: ArrayLike<number>) => Math.max(...across(axis)) - Math.min(...across(axis));
        fc.pre(Math.max(extent(basis.right), extent(basis.up)) > Math.max(1, extent(basis.back)));
        const { x, y, along } = fitAndProject(points, from, 42, aspect, 0);
        expect(Math.max(x, y)).toBeLessThanOrEqual(1 + 1e-6);
        expect(Math.max(x, y)).toBeGreaterThan(0.999);
        expect(along).toBeGreaterThan(0.999); // the camera still looks along the same direction, at the target
      },
    ), { numRuns: 300 });
  });

  it('uses the narrow width of a portrait view: keys in a row along the screen fit across it', () => {
    const row = [[-6, 1, 0], [-3, 1, 0], [0, 1, 0], [3, 1, 0], [6, 1, 0]];
    const portrait = fitAndProject(row, [0, 4, 20], 42, 0.46, 0);
    expect(portrait.x).toBeLessThanOrEqual(1 + 1e-6);
    expect(portrait.x).toBeGreaterThan(0.999);
    const landscape = fitAndProject([[0, -4, 0], [0, 6, 0]], [0, 1, 20], 42, 2.2, 0);
    expect(landscape.y).toBeGreaterThan(0.999);
    expect(landscape.x).toBeLessThan(0.1);
  });

  it('keeps a margin of `radius` around each point', () => {
    const margined = fitAndProject([[-2, 1, 0], [2, 1, 0]], [0, 2, 10], 42, 1, 1);
    expect(margined.x).toBeLessThan(0.85);
  });
});
