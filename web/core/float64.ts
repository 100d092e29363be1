import type { quat, vec3 } from 'gl-matrix';

/** A double-precision 3-vector (gl-matrix's own create() gives float32). */
export const v3 = (): vec3 => new Float64Array(3);
/** A double-precision 4-vector or quaternion. */
export const v4 = (): quat => new Float64Array(4);
