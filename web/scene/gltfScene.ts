import {
  BufferAttribute, BufferGeometry, DoubleSide, Group, Matrix4, Mesh, MeshStandardMaterial, Object3D, SRGBColorSpace, Texture,
} from 'three';
import { AccessorReader } from '../interchange/AccessorReader';
import type { GltfAsset, GltfJson } from '../interchange/glbContainer';

/**
 * The default scene of a glTF asset as three.js meshes: node hierarchy, triangle primitives, base
 * colours and colour textures. Written here rather than with three's GLTFLoader, which would pull
 * ~4 KB (gzipped) of three.js's animation and material classes into every page's first load; what a
 * model shown here does not need (skins, morph targets, cameras, lights, the finer materials) is left out.
 */
export async function gltfScene(asset: GltfAsset): Promise<Group> {
  const reader = new AccessorReader(asset);
  const { json } = asset;
  const materials = await Promise.all(((json.materials ?? []) as GltfMaterial[]).map((m) => material(asset, m)));
  const fallback = new MeshStandardMaterial({ color: 0xcccccc });
  const nodes = (json.nodes ?? []).map((def) => {
    const node = new Object3D();
    if (def.name) node.name = def.name;
    if (def.matrix) new Matrix4().fromArray(def.matrix).decompose(node.position, node.quaternion, node.scale);
    if (def.translation) node.position.fromArray(def.translation);
    if (def.rotation) node.quaternion.fromArray(def.rotation);
    if (def.scale) node.scale.fromArray(def.scale);
    const mesh = def.mesh === undefined ? undefined : (json.meshes as GltfMesh[] | undefined)?.[def.mesh];
    for (const primitive of mesh?.primitives ?? []) {
      const geometry = triangles(reader, primitive);
      if (geometry) node.add(new Mesh(geometry, primitive.material === undefined ? fallback : materials[primitive.material] ?? fallback));
    }
    return node;
  });
  (json.nodes ?? []).forEach((def, i) => def.children?.forEach((c) => nodes[c] && nodes[i].add(nodes[c])));
  const root = new Group();
  const scene = json.scenes?.[json.scene ?? 0];
  for (const i of scene?.nodes ?? []) if (nodes[i]) root.add(nodes[i]);
  return root;
}

interface GltfPrimitive {
  attributes: Record<string, number>;
  indices?: number;
  material?: number;
  mode?: number;
}
interface GltfMesh {
  primitives: GltfPrimitive[];
}
interface GltfMaterial {
  pbrMetallicRoughness?: { baseColorFactor?: number[]; metallicFactor?: number; roughnessFactor?: number; baseColorTexture?: { index: number } };
  emissiveFactor?: number[];
  alphaMode?: string;
  doubleSided?: boolean;
}

const TRIANGLES = 4;
const TRIANGLE_STRIP = 5;
const TRIANGLE_FAN = 6;

/** A primitive's triangles as geometry (strips and fans unrolled); null for points and lines. */
function triangles(reader: AccessorReader, p: GltfPrimitive): BufferGeometry | null {
  const mode = p.mode ?? TRIANGLES;
  if (p.attributes.POSITION === undefined || ![TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN].includes(mode)) return null;
  const geometry = new BufferGeometry();
  const position = reader.floats(p.attributes.POSITION);
  geometry.setAttribute('position', new BufferAttribute(position.array, position.size));
  for (const [name, attribute] of [['NORMAL', 'normal'], ['TEXCOORD_0', 'uv'], ['COLOR_0', 'color']] as const) {
    if (p.attributes[name] === undefined) continue;
    const read = reader.floats(p.attributes[name]);
    geometry.setAttribute(attribute, new BufferAttribute(read.array, read.size));
  }
  const count = position.array.length / position.size;
  const indices = p.indices === undefined ? Uint32Array.from({ length: count }, (_, i) => i) : Uint32Array.from(reader.floats(p.indices).array);
  geometry.setIndex(new BufferAttribute(mode === TRIANGLES ? indices : unrolled(indices, mode), 1));
  if (!geometry.getAttribute('normal')) {
    // glTF asks for flat normals where a file gives none.
    const flat = geometry.toNonIndexed();
    flat.computeVertexNormals();
    return flat;
  }
  return geometry;
}

function unrolled(strip: Uint32Array, mode: number): Uint32Array {
  const out: number[] = [];
  for (let i = 2; i < strip.length; i++) {
    if (mode === TRIANGLE_FAN) out.push(strip[0], strip[i - 1], strip[i]);
    else if (i % 2 === 0) out.push(strip[i - 2], strip[i - 1], strip[i]);
    else out.push(strip[i - 1], strip[i - 2], strip[i]);
  }
  return Uint32Array.from(out);
}

async function material(asset: GltfAsset, m: GltfMaterial): Promise<MeshStandardMaterial> {
  const pbr = m.pbrMetallicRoughness ?? {};
  const [r, g, b, a] = pbr.baseColorFactor ?? [1, 1, 1, 1];
  const out = new MeshStandardMaterial({
    metalness: pbr.metallicFactor ?? 1, roughness: pbr.roughnessFactor ?? 1,
    opacity: a, transparent: m.alphaMode === 'BLEND', side: m.doubleSided ? DoubleSide : undefined,
  });
  out.color.setRGB(r, g, b);
  if (m.emissiveFactor) out.emissive.setRGB(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
  if (pbr.baseColorTexture) out.map = await colourTexture(asset, pbr.baseColorTexture.index);
  return out;
}

/** A colour texture from an image in the binary buffer; null when it cannot be decoded (the base colour stays). */
async function colourTexture(asset: GltfAsset, index: number): Promise<Texture | null> {
  const json = asset.json as GltfJson & { textures?: { source?: number }[] };
  const image = json.images?.[json.textures?.[index]?.source ?? -1];
  const view = image?.bufferView === undefined ? undefined : json.bufferViews?.[image.bufferView];
  if (!view || typeof createImageBitmap !== 'function') return null;
  const bytes = asset.bin.slice(view.byteOffset ?? 0, (view.byteOffset ?? 0) + view.byteLength);
  try {
    const bitmap = await createImageBitmap(new Blob([bytes], { type: String(image!.mimeType ?? 'image/png') }));
    const texture = new Texture(bitmap);
    texture.colorSpace = SRGBColorSpace;
    texture.flipY = false;
    texture.needsUpdate = true;
    return texture;
  } catch {
    return null;
  }
}
