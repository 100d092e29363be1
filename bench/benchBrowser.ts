// The browser the load benchmark and its trace run: Chromium as it sets itself up on this machine (no GPU), or,
// with BENCH_GRAPHICS=swiftshader-gpu, SwiftShader taken for a GPU as the figures before 2026-12-15 were taken.
import { CHROMIUM_ARGS, DEFAULT_GRAPHICS_ARGS } from '../tests/e2e/chromium';

const SWIFTSHADER_GPU = process.env.BENCH_GRAPHICS === 'swiftshader-gpu';

/** The command-line switches. */
export const BENCH_BROWSER_ARGS = SWIFTSHADER_GPU ? CHROMIUM_ARGS : DEFAULT_GRAPHICS_ARGS;

/** The graphics set-up in words, for the report's header. */
export const BENCH_GRAPHICS_TEXT = SWIFTSHADER_GPU
  ? 'SwiftShader taken for a GPU (--use-angle=swiftshader: the page and the window composited through it too)'
  : 'no GPU, as Chromium sets itself up (WebGL on SwiftShader, the page composited in software)';
