/**
 * The absorber's phase lags and resonance peaks (equations in absorber.ts). With the force F0 sin Ωt on m1, the
 * 2×2 dynamic stiffness gives, with a = k1 + k2 − m1Ω² + ic2Ω, b = k2 − m2Ω² + ic2Ω, e = k2 + ic2Ω and
 * D = ab − e²:  X1 = F0·b/D,  X2 = F0·e/D, so the lags of x1 and x2 behind F are
 *   P1 = arg D − arg b,   P2 = arg D − arg e   (rad).
 * arg b and arg e lie in [0, π] (Im ≥ 0); arg D is unwrapped along r from 0 at r = 0, each step's change taken in
 * (−π, π] — so an undamped pole (D changes sign) adds π, as every damped curve does there. Where b = 0 exactly
 * (the undamped antiresonance on the grid) arg b is π/2, the limit of the damped curves; at an undamped pole
 * (D = 0) the lags are null.
 * peaks: the local maxima of |X1|(r) for c2 > 0, bracketed on the spec's grid and refined by golden-section search.
 */
import type { AbsorberParams } from './absorber.ts';
import { absorberRGrid } from './absorber.ts';

interface Parts { D: [number, number]; b: [number, number]; e: [number, number] }

function parts(p: AbsorberParams, r: number): Parts {
  const wp = Math.sqrt(p.k1) / Math.sqrt(p.m1), W = r * wp, m2 = p.mu * p.m1, cw = p.c2 * W;
  const a: [number, number] = [p.k1 + p.k2 - p.m1 * W * W, cw], b: [number, number] = [p.k2 - m2 * W * W, cw];
  const e: [number, number] = [p.k2, cw];
  const D: [number, number] = [a[0] * b[0] - a[1] * b[1] - (e[0] * e[0] - e[1] * e[1]), a[0] * b[1] + a[1] * b[0] - 2 * e[0] * e[1]];
  return { D, b, e };
}

const arg = (z: [number, number]): number => (z[0] === 0 && z[1] === 0 ? Math.PI / 2 : Math.atan2(z[1], z[0]));

/** P1, P2 (rad) on the grid r (ascending from 0), unwrapped; null at an undamped pole. */
export function absorberPhaseLags(p: AbsorberParams, r: readonly number[] = absorberRGrid()): { P1: (number | null)[]; P2: (number | null)[] } {
  const P1: (number | null)[] = [], P2: (number | null)[] = [];
  let argD = 0, raw0 = 0;
  r.forEach((ri, i) => {
    const { D, b, e } = parts(p, ri);
    if (D[0] === 0 && D[1] === 0 && i > 0) { P1.push(null); P2.push(null); return; }
    const raw = D[0] === 0 && D[1] === 0 ? 0 : Math.atan2(D[1], D[0]);
    if (i > 0) {
      let d = raw - raw0;
      while (d <= -Math.PI) d += 2 * Math.PI;
      while (d > Math.PI) d -= 2 * Math.PI;
      argD += d;
    } else argD = 0;
    raw0 = raw;
    P1.push(argD - arg(b));
    P2.push(argD - arg(e));
  });
  return { P1, P2 };
}

/** |X1|/(F0/k1) at r. */
function x1(p: AbsorberParams, r: number): number {
  const { D, b } = parts(p, r);
  return (p.k1 * Math.hypot(b[0], b[1])) / Math.hypot(D[0], D[1]);
}

/** The local maxima { r, X1 } of |X1|/(F0/k1) over the grid's span, in r order; null when c2 = 0. */
export function absorberPeaks(p: AbsorberParams, grid: readonly number[] = absorberRGrid()): { r: number[]; X1: number[] } | null {
  if (p.c2 === 0) return null;
  const v = grid.map((r) => x1(p, r));
  const out = { r: [] as number[], X1: [] as number[] };
  for (let i = 1; i + 1 < grid.length; i++) {
    if (!(v[i] > v[i - 1] && v[i] >= v[i + 1]) || !Number.isFinite(v[i])) continue;
    const r = goldenMax((s) => x1(p, s), grid[i - 1], grid[i + 1]);
    const h = x1(p, r);
    // Beyond the doubles (a damper of 1e-9 N·s/m on a 1e-13 kg absorber) a peak's height overflows: not listed.
    if (!Number.isFinite(h)) continue;
    out.r.push(r);
    out.X1.push(h);
  }
  return out;
}

/** The maximizer of a unimodal f on [a, b], to a relative 1e-12 of the bracket. */
function goldenMax(f: (x: number) => number, a: number, b: number): number {
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (let k = 0; k < 200 && b - a > 1e-12 * Math.max(1, Math.abs(b)); k++) {
    if (fc >= fd) { b = d; d = c; fd = fc; c = b - g * (b - a); fc = f(c); } else { a = c; c = d; fc = fd; d = a + g * (b - a); fd = f(d); }
  }
  return (a + b) / 2;
}
