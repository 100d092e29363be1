// The browser the tests and the load benchmark use (no vitest here, so the benchmark can import it).

/** Debian's Chromium. */
export const CHROMIUM_PATH = '/usr/bin/chromium';

/** Headless, no calls to the outside, WebGL2 allowed on SwiftShader (there is no GPU here). */
const HEADLESS_ARGS = [
  '--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic', '--enable-unsafe-swiftshader',
];

/**
 * Chromium as it sets itself up on a machine without a GPU: WebGL on SwiftShader (ANGLE over its Vulkan), the page
 * composited and rasterized in software (chrome://gpu: "Compositing: Software only"). The load benchmark's browser.
 */
export const DEFAULT_GRAPHICS_ARGS = HEADLESS_ARGS;

/**
 * SwiftShader taken for a GPU (`--use-angle=swiftshader`): Chromium then composites and rasterizes every frame of
 * the page and of its own window through it too, on the thread that runs WebGL. No user's browser here does that by
 * itself; the load benchmark's figures until 2026-12-15 were taken so (BENCH_GRAPHICS=swiftshader-gpu still does).
 */
export const CHROMIUM_ARGS = [...HEADLESS_ARGS, '--use-angle=swiftshader'];

/**
 * The tests' browser: SwiftShader taken for a GPU for WebGL, but the page composited in software and the GPU thread
 * in the browser's process; on two cores the browser tests take about a third less time than with CHROMIUM_ARGS.
 */
export const TEST_CHROMIUM_ARGS = [...CHROMIUM_ARGS, '--disable-gpu-compositing', '--in-process-gpu'];
