// Shoemake's spherical quadrangle interpolation (squad), stated plainly in double as wasm/src/common/squad.h.
import { quat, vec3, vec4 } from 'gl-matrix';
import { v3, v4 } from './float64';
import { sinc } from './slerpMath';

/** log of a unit quaternion with w ≥ 0 into `out`: half its rotation vector (|log q| ≤ π/2). */
export function quatLog(out: vec3, q: ArrayLike<number>): vec3 {
  const sine = Math.hypot(q[0], q[1], q[2]);
  const k = sine > 0 ? Math.atan2(sine, q[3]) / sine : 1 / q[3];
  return vec3.set(out, k * q[0], k * q[1], k * q[2]);
}

/** exp of the pure quaternion v into `out`: (sin|v| v/|v|, cos|v|). */
export function quatExp(out: quat, v: vec3): quat {
  const angle = vec3.length(v);
  const k = sinc(angle);
  return quat.set(out, k * v[0], k * v[1], k * v[2], Math.cos(angle));
}

/** q or −q, whichever lies on `reference`'s hemisphere. */
function onHemisphereOf(reference: quat, q: quat): quat {
  return quat.dot(reference, q) < 0 ? vec4.negate(v4(), q) : vec4.copy(v4(), q);
}

/** The keys in one hemisphere chain (each negated when its dot with the previous one is negative). */
export function hemisphereChain(rotations: readonly quat[]): quat[] {
  const chain: quat[] = [];
  rotations.forEach((q, i) => chain.push(i === 0 ? vec4.copy(v4(), q) : onHemisphereOf(chain[i - 1], q)));
  return chain;
}

/**
 * Each chained key's inner quadrangle point: the end keys' are the keys; an inner key's, with Lp = log(q⁻¹qᵢ₋₁),
 * Ln = log(q⁻¹qᵢ₊₁) and the durations dp before and dn after it, sᵢ = qᵢ exp(−(dn·Lp + dp·Ln) / (2(dp + dn))).
 */
export function squadInnerPoints(chain: readonly quat[], times: readonly number[]): quat[] {
  return chain.map((q, i) => {
    if (i === 0 || i === chain.length - 1) return vec4.copy(v4(), q);
    const inverse = quat.conjugate(v4(), q);
    const lp = quatLog(v3(), quat.multiply(v4(), inverse, chain[i - 1]));
    const ln = quatLog(v3(), quat.multiply(v4(), inverse, chain[i + 1]));
    const dp = times[i] - times[i - 1];
    const dn = times[i + 1] - times[i];
    const k = -1 / (2 * (dp + dn));
    const x = vec3.scaleAndAdd(v3(), vec3.scale(v3(), lp, k * dn), ln, k * dp);
    return quat.multiply(v4(), q, quatExp(v4(), x));
  });
}

/** A great arc from a as cos(hθ)·a + sin(hθ)·c (c the unit tangent at a towards the other end): defined for θ ∈ [0, π]. */
export interface Arc {
  readonly a: quat;
  readonly c: quat;
  readonly theta: number;
}

/** A unit quaternion perpendicular to a: hint's part perpendicular to a, or (−y, x, −w, z) where hint is along a. */
function perpendicularTo(a: quat, hint: quat): quat {
  const d = vec4.scaleAndAdd(v4(), hint, a, -quat.dot(a, hint));
  const size = vec4.length(d);
  return size > 1e-6 ? vec4.scale(d, d, 1 / size) : quat.set(v4(), -a[1], a[0], -a[3], a[2]);
}

/** The arc from a to b as given (the long way when a·b < 0); within rounding of b = ±a its tangent comes from hint. */
export function makeArc(a: quat, b: quat, hint: quat): Arc {
  const theta = 2 * Math.atan2(vec4.distance(b, a), vec4.length(vec4.add(v4(), b, a)));
  const d = vec4.scaleAndAdd(v4(), b, a, -quat.dot(a, b));
  const size = vec4.length(d);
  return { a, c: size > 1e-12 ? vec4.scale(d, d, 1 / size) : perpendicularTo(a, hint), theta };
}

export function arcAt(out: quat, arc: Arc, h: number): quat {
  vec4.scale(out, arc.a, Math.cos(h * arc.theta));
  vec4.scaleAndAdd(out, out, arc.c, Math.sin(h * arc.theta));
  return quat.normalize(out, out);
}

/** A segment's squad: the keys' arc and the inner points' arc, each as given (see wasm/src/common/squad.h). */
export interface SquadSpan {
  readonly keys: Arc;
  readonly inner: Arc;
}

const IDENTITY = quat.fromValues(0, 0, 0, 1);

export function makeSquadSpan(q0: quat, q1: quat, s0: quat, s1: quat): SquadSpan {
  const keys = makeArc(q0, q1, IDENTITY);
  return { keys, inner: makeArc(s0, s1, keys.c) };
}

/** squad(q₀, q₁, s₀, s₁; h) = slerp(slerp(q₀, q₁, h), slerp(s₀, s₁, h), 2h(1−h)); the outer slerp takes its ends as they are. */
export function squad(out: quat, span: SquadSpan, h: number): quat {
  const p = arcAt(v4(), span.keys, h);
  const r = arcAt(v4(), span.inner, h);
  return arcAt(out, makeArc(p, r, span.keys.c), 2 * h * (1 - h));
}
