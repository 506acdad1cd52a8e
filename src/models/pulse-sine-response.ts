/**
 * The exact response from rest of the normalized oscillator to a sine load (the half-sine pulse while it acts):
 *   ü + 2ζωn u̇ + ωn² u = ωn² sin Ωt,  u(0) = u̇(0) = 0,  r = Ω/ωn.
 * Away from resonance: the steady part Im(H e^{iΩt}), H = 1/(1 − r² + 2iζr), plus the free response that
 * cancels its initial values. Near resonance (Ω close to ωd, ζ small) H is huge and the two parts cancel, so
 * there we use the Duhamel integral in divided-difference form, which has no cancellation:
 *   U(t) = ωn² e[λ1, λ2, iΩ](t),  u = Im U,  u̇ = Im ωn² (iΩ e[λ1, λ2, iΩ] + e[λ1, λ2]),
 * where e[p, q](t) = (e^{pt} − e^{qt})/(p − q), e[p, q, s] its next divided difference, λ1,2 = −ζωn ± iωd
 * (since the impulse response is e[λ1, λ2] and ∫₀ᵗ e^{λ(t−s)} e^{μs} ds = e[λ, μ]).
 */
import { freeState } from './pulse-free-response.ts';

type C = [number, number];

const cmul = (x: C, y: C): C => [x[0] * y[0] - x[1] * y[1], x[0] * y[1] + x[1] * y[0]];
const cdiv = (x: C, y: C): C => {
  const d = y[0] * y[0] + y[1] * y[1];
  return [(x[0] * y[0] + x[1] * y[1]) / d, (x[1] * y[0] - x[0] * y[1]) / d];
};
const cexp = (x: C): C => {
  const e = Math.exp(x[0]);
  return [e * Math.cos(x[1]), e * Math.sin(x[1])];
};

/** e[p, q](t) = (e^{pt} − e^{qt})/(p − q) = t e^{(p+q)t/2} sinh(z)/z, z = (p − q)t/2, without cancellation. */
function dd2(p: C, q: C, t: number): C {
  const d: C = [p[0] - q[0], p[1] - q[1]];
  const z: C = [0.5 * d[0] * t, 0.5 * d[1] * t];
  if (Math.hypot(z[0], z[1]) >= 0.5) {
    const ep = cexp([p[0] * t, p[1] * t]), eq = cexp([q[0] * t, q[1] * t]);
    return cdiv([ep[0] - eq[0], ep[1] - eq[1]], d);
  }
  // sinh z / z = Σ z^{2k}/(2k+1)!; nine terms leave < 1e-19 for |z| < 0.5.
  const z2 = cmul(z, z);
  let term: C = [1, 0], sum: C = [1, 0];
  for (let k = 1; k <= 9; k++) {
    term = cmul(term, z2);
    const f = 1 / ((2 * k) * (2 * k + 1));
    term = [term[0] * f, term[1] * f];
    sum = [sum[0] + term[0], sum[1] + term[1]];
  }
  const m = cexp([0.5 * (p[0] + q[0]) * t, 0.5 * (p[1] + q[1]) * t]);
  const r = cmul(m, sum);
  return [r[0] * t, r[1] * t];
}

/** True when the steady-state form would lose more than about one digit to cancellation. */
function nearResonance(wn: number, zeta: number, W: number): boolean {
  if (zeta >= 1) return false;
  const s = zeta * wn, wd = wn * Math.sqrt((1 - zeta) * (1 + zeta));
  return Math.hypot(s, W - wd) < 0.1 * W;
}

/** [u, u̇] at t ≥ 0, by whichever exact form keeps its digits. */
export function sineFromRest(wn: number, zeta: number, W: number, t: number): [number, number] {
  return nearResonance(wn, zeta, W) ? sineDuhamelForm(wn, zeta, W, t) : sineSteadyForm(wn, zeta, W, t);
}

/** The divided-difference (Duhamel) form; ζ < 1. */
export function sineDuhamelForm(wn: number, zeta: number, W: number, t: number): [number, number] {
  const s = zeta * wn, wd = wn * Math.sqrt((1 - zeta) * (1 + zeta));
  const l1: C = [-s, wd], l2: C = [-s, -wd], c: C = [0, W];
  const e12 = dd2(l1, l2, t);
  const e1c = dd2(l1, c, t);
  const e3 = cdiv([e12[0] - e1c[0], e12[1] - e1c[1]], [l2[0] - c[0], l2[1] - c[1]]);
  const ce3 = cmul(c, e3);
  const w2 = wn * wn;
  return [w2 * e3[1], w2 * (ce3[1] + e12[1])];
}

/** Steady part plus the free response that cancels its initial values (not at ζ = 0, Ω = ωn). */
export function sineSteadyForm(wn: number, zeta: number, W: number, t: number): [number, number] {
  const r = W / wn, a = 1 - r * r, b = 2 * zeta * r;
  const D = a * a + b * b;
  const Hr = a / D, Hi = -b / D;
  const cs = Math.cos(W * t), sn = Math.sin(W * t);
  const [uh, vh] = freeState(wn, zeta, -Hi, -W * Hr, t);
  return [Hr * sn + Hi * cs + uh, W * (Hr * cs - Hi * sn) + vh];
}
