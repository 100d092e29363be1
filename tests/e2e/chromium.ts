// The browser the tests and the load benchmark use (no vitest here, so the benchmark can import it).

/** Debian's Chromium. */
export const CHROMIUM_PATH = '/usr/bin/chromium';

/** Headless, with WebGL2 through SwiftShader and no calls to the outside. */
export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

/**
 * The tests' browser: the same, but the page compositor draws in software and the GPU thread runs in the browser's
 * process. WebGL is still SwiftShader's; on two cores the browser tests take about a third less time. The load
 * benchmark keeps CHROMIUM_ARGS, as a user's browser composites.
 */
export const TEST_CHROMIUM_ARGS = [...CHROMIUM_ARGS, '--disable-gpu-compositing', '--in-process-gpu'];
