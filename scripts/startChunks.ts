// How the pages' start code is cut into files (vite.config.ts). Left to itself the bundler makes a chunk for each
// set of entries sharing a module: with the editor's panels and its 3D side apart, a dozen files of a few hundred
// bytes, each a request (six at a time over HTTP/1.1, behind three.js) and some gzip lost. Here: three.js with the
// stage, which every page draws with; the code the editor's panels share with the player or the editor's 3D side
// (the document, its store, the timeline: no three.js, so the panels can be built while three.js loads); the 3D
// code the player and the editor share; the rest as the bundler cuts it.
import { resolve } from 'node:path';

interface ModuleGraph {
  getModuleInfo(id: string): { readonly importedIds: readonly string[] } | null;
}

/** three's core and renderer, and the controls and label layer of the stage (none imports our code). */
const THREE = /node_modules[\\/]three[\\/](build[\\/]|examples[\\/]jsm[\\/](controls[\\/]OrbitControls|renderers[\\/]CSS2DRenderer)\.js)/;

/** The modules `root` imports, directly or not, without `import()`. */
function staticGraph(graph: ModuleGraph, root: string): Set<string> {
  const seen = new Set<string>();
  const stack = [root];
  while (stack.length > 0) {
    const id = stack.pop()!;
    if (seen.has(id)) continue;
    seen.add(id);
    stack.push(...(graph.getModuleInfo(id)?.importedIds ?? []));
  }
  return seen;
}

/** The chunk name of module `id` (null: the bundler's own choice), for the site whose sources are under `root`. */
export function startChunks(root: string): (id: string, graph: ModuleGraph) => string | null {
  const page = (path: string) => resolve(root, path);
  const stage = page('web/scene/Stage.ts');
  const pages = { entry: page('web/main.ts'), player: page('web/ui/embed/EmbedPlayer.ts'), panels: page('web/ui/editor/EditorApp.ts'), scene: page('web/ui/editor/EditorScene.ts') };
  let graphs: { graph: ModuleGraph; of: Record<keyof typeof pages, Set<string>> } | null = null;
  const graphsOf = (graph: ModuleGraph) => {
    if (graphs?.graph !== graph) {
      const of = Object.fromEntries(Object.entries(pages).map(([name, id]) => [name, staticGraph(graph, id)])) as Record<keyof typeof pages, Set<string>>;
      graphs = { graph, of };
    }
    return graphs.of;
  };
  return (id, graph) => {
    if (THREE.test(id) || id === stage) return 'three';
    const of = graphsOf(graph);
    if (of.entry.has(id) || Object.values(pages).includes(id)) return null;
    // The panels' code holds no three.js: what they share with the player or the 3D side comes without it.
    if (of.panels.has(id)) return of.player.has(id) || of.scene.has(id) ? 'runtime' : null;
    return of.scene.has(id) && of.player.has(id) ? 'scene' : null;
  };
}
