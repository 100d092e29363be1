/**
 * The attributes three's WebGLRenderer asks for with `{ antialias: true }`: a context made with these is the one it
 * would make, so it can take that canvas as is (a canvas has one context; later getContext calls return it).
 */
const STAGE_CONTEXT: WebGLContextAttributes = {
  alpha: true, depth: true, stencil: false, antialias: true, premultipliedAlpha: true,
  preserveDrawingBuffer: false, powerPreference: 'default', failIfMajorPerformanceCaveat: false,
};

/** The canvas the start-up check made its context on, until the first stage takes it. */
let checked: HTMLCanvasElement | null = null;

/** The stage's device pixels per CSS pixel (at most 2: a phone's 3× would triple the pixels drawn for little gain). */
export function stagePixelRatio(): number {
  return Math.min(window.devicePixelRatio, 2);
}

/**
 * Whether WebGL 2 works here, found by making the stage's own context: the first stage draws on that canvas, so a
 * start makes one context, not a throwaway one and then another (each costs a round trip to the GPU process).
 * The canvas has the size the stage in `container` will give it, so its drawing buffer is made once.
 */
export function probeStageCanvas(container: HTMLElement): boolean {
  const canvas = document.createElement('canvas');
  canvas.width = Math.floor((container.clientWidth || 1) * stagePixelRatio());
  canvas.height = Math.floor((container.clientHeight || 1) * stagePixelRatio());
  if (canvas.getContext('webgl2', STAGE_CONTEXT) === null) return false;
  checked = canvas;
  return true;
}

/** The canvas for a new stage: the checked one the first time, a new one after. */
export function takeStageCanvas(): HTMLCanvasElement {
  const canvas = checked ?? document.createElement('canvas');
  checked = null;
  return canvas;
}
