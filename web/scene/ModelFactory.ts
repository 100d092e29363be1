import { BoxGeometry, ConeGeometry, CylinderGeometry, Group, Mesh, MeshStandardMaterial, SphereGeometry, type BufferGeometry } from 'three';

/** Colours that say which way the model faces: nose = front (+Z), fin = top (+Y), red/green = left/right. */
export const MODEL_COLORS = {
  body: 0xe9edf3,
  nose: 0xff7a2f,
  fin: 0xffc53d,
  canopy: 0x3b82f6,
  port: 0xe5484d, // left wing (+X when facing +Z), as aircraft navigation lights
  starboard: 0x2fb36d, // right wing (−X)
  tail: 0x9aa6b8,
} as const;

/** Builds the default model: a small stylised airplane, front +Z, top +Y, about 2 units long. */
export class ModelFactory {
  createAirplane(): Group {
    const plane = new Group();
    plane.name = 'airplane';
    const part = (geometry: BufferGeometry, color: number, x: number, y: number, z: number): Mesh => {
      const mesh = new Mesh(geometry, new MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05, flatShading: true }));
      mesh.position.set(x, y, z);
      plane.add(mesh);
      return mesh;
    };

    // Fuselage along Z, thicker at the front (the cylinder's top becomes +Z).
    part(new CylinderGeometry(0.2, 0.11, 1.6, 16).rotateX(Math.PI / 2), MODEL_COLORS.body, 0, 0, 0);
    part(new ConeGeometry(0.2, 0.5, 16).rotateX(Math.PI / 2), MODEL_COLORS.nose, 0, 0, 1.05);
    part(new SphereGeometry(0.16, 16, 8).scale(0.9, 0.75, 1.6), MODEL_COLORS.canopy, 0, 0.15, 0.35);

    part(new BoxGeometry(0.95, 0.05, 0.5), MODEL_COLORS.port, 0.55, -0.02, 0.1);
    part(new BoxGeometry(0.95, 0.05, 0.5), MODEL_COLORS.starboard, -0.55, -0.02, 0.1);

    part(new BoxGeometry(0.75, 0.04, 0.26), MODEL_COLORS.tail, 0, 0, -0.7);
    // The fin leans back, so "up" reads at a glance even from the side.
    const fin = part(new BoxGeometry(0.05, 0.46, 0.32), MODEL_COLORS.fin, 0, 0.27, -0.66);
    fin.rotation.x = -0.35;

    plane.traverse((o) => {
      if (o instanceof Mesh) o.castShadow = true;
    });
    return plane;
  }
}
