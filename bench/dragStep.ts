// One step of a gizmo drag on a large document, as the editor's store runs it: the edit, the canonical form of
// the moved key, the drag step's check and the WASM compile. Beside it, what the whole format check and the
// compile alone cost on the same document, so the row shows where the time goes.
import { createDocumentModel } from '../web/app/DocumentModel';
import type { Core } from '../web/core/Core';
import type { Vec3 } from '../web/core/types';
import { defaultDocument, type StudioDocument } from '../web/state/document/StudioDocument';
import { canonicalStudioDocument } from '../web/state/persistence/canonicalStudioDocument';
import { checkDragStep, checkSavable } from '../web/state/persistence/savableDocument';
import { benchTracks } from './benchTracks';
import { measureFrames, type MeasureOptions } from './measure';

/** CPU ms per drag step, and per whole check, drag check and compile alone, on the same document. */
export interface DragStepTimes {
  step: number;
  fullCheck: number;
  dragCheck: number;
  compile: number;
}

/** A `keys`-key hermite × slerp document (the benchmark's keys, one track made long). */
function longDocument(keys: number): StudioDocument {
  const track = benchTracks(Math.ceil(keys / 8), { position: 'hermite', orientation: 'slerp' })
    .flatMap((t, n) => t.keys.map((k) => ({ ...k, time: k.time + 8 * n })))
    .slice(0, keys);
  return canonicalStudioDocument({ ...defaultDocument(), track: { keys: track, position: 'hermite', orientation: 'slerp' } });
}

export function measureDragStep(core: Core, keys: number, options: MeasureOptions): DragStepTimes {
  const doc = longDocument(keys);
  const store = createDocumentModel(core, doc);
  const index = keys >> 1;
  const [x, y, z] = doc.track.keys[index].position;
  const position: Vec3 = [x, y, z];
  const step = measureFrames((t) => {
    position[0] = x + Math.sin(t); // a new position every step, as a drag makes
    if (!store.preview({ type: 'moveKey', index, position: [position[0], y, z] })) throw new Error('drag step refused');
  }, options).cpuMs;
  store.commit();
  const fullCheck = measureFrames(() => checkSavable(store.document), options).cpuMs;
  const dragCheck = measureFrames(() => checkDragStep(store.document), options).cpuMs;
  const compile = measureFrames(() => core.compile(store.document.track).dispose(), options).cpuMs;
  return { step, fullCheck, dragCheck, compile };
}
