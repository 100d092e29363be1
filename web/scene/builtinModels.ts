import type { Object3D } from 'three';
import { fitModel } from './fitModel';
import { ModelFactory } from './ModelFactory';

/** The models a document can name (`model: { kind: 'builtin', name }`): they travel in a link by name. */
const BUILTIN_MODELS: Readonly<Record<string, () => Object3D>> = {
  airplane: () => fitModel(new ModelFactory().createAirplane())!,
};

/** A new copy of the built-in model `name`, fitted to the standard size; null when there is none. */
export function createBuiltinModel(name: string): Object3D | null {
  return Object.hasOwn(BUILTIN_MODELS, name) ? BUILTIN_MODELS[name]() : null;
}
