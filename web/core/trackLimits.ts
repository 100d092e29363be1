/**
 * The range of keys every method samples to finite poses and derivatives, in the reference, the core and the
 * batch's float records; the C++ core's wasm/src/common/limits.h has the same values (why these: wasm/README.md, "Limits").
 */

/** Neighbouring keys at least this far apart in time (seconds). */
export const SMALLEST_KEY_GAP = 1e-6;
/**
 * What t_i - t_{i-1} is compared with: the gap less the worst rounding of two decimal times within
 * ±LARGEST_KEY_TIME (2^-34 each, as 1e6 < 2^20), so keys written 1e-6 s apart (1 and 1.000001) pass.
 */
export const SMALLEST_STORED_GAP = SMALLEST_KEY_GAP - 2 ** -33;
/** |time| of any key at most this (seconds). */
export const LARGEST_KEY_TIME = 1e6;
/** |coordinate| of any key position at most this. */
export const LARGEST_COORDINATE = 1e6;
