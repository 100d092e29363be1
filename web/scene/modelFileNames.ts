/** glTF model files by name (a small module: the first load needs the name, not the reader). */
export const GLTF_FILE = /\.(glb|gltf)$/i;
