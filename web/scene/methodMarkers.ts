import { BoxGeometry, Color, ConeGeometry, type BufferGeometry, Mesh, MeshStandardMaterial, OctahedronGeometry, SphereGeometry, TorusGeometry } from 'three';
import { MODEL_SIZE } from './fitModel';
import { MARKER_SOLIDS, type MarkerSolid, type MethodStyle } from './methodStyles';

/** A marker's radius: small enough that five at one spot stay apart, large enough to see at the back of a hall. */
const R = MODEL_SIZE * 0.13;

function geometryOf(solid: MarkerSolid): BufferGeometry {
  switch (solid) {
    case 'sphere': return new SphereGeometry(R, 24, 16);
    case 'cube': return new BoxGeometry(1.55 * R, 1.55 * R, 1.55 * R);
    case 'cone': return new ConeGeometry(R * 1.05, R * 2.1, 24);
    case 'octahedron': return new OctahedronGeometry(R * 1.3);
    case 'torus': return new TorusGeometry(R * 0.85, R * 0.36, 12, 28);
  }
}

/** The solid a position method's ghost is drawn as (its legend shape in 3D). */
export function markerSolid(style: MethodStyle): MarkerSolid {
  return MARKER_SOLIDS[style.shape as keyof typeof MARKER_SOLIDS] ?? 'sphere';
}

/** A small solid in the method's colour, lit a little from within so it reads on the dark stage. */
export function methodMarker(style: MethodStyle): Mesh {
  const material = new MeshStandardMaterial({ color: style.color, emissive: new Color(style.color).multiplyScalar(0.35), roughness: 0.5 });
  const mesh = new Mesh(geometryOf(markerSolid(style)), material);
  mesh.name = `marker-${markerSolid(style)}`;
  return mesh;
}
