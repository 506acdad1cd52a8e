/**
 * The exact motion of the simple pendulum θ̈ = −w0² sin θ in Jacobi elliptic functions (for tests and the
 * period readout; the page plots the integrator). With k² = sin²(θ0/2) + ω0²/(4w0²), k'² = 1 − k²:
 *   libration (k < 1):  sin(θ/2) = k sn(w0 t + u0 | k²),  cos(θ/2) = dn(…),  θ̇ = 2 k w0 cn(…),
 *                       where sn u0 = sin(θ0/2)/k and cn u0 = ω0/(2 k w0), i.e. u0 = F(φ0 | k²);
 *   rotation (k > 1):   θ/2 = am(u0 + s k w0 t | 1/k²),  θ̇ = 2 s k w0 dn(…),  s = sign ω0,  u0 = F(θ0/2 | 1/k²);
 *   separatrix (k = 1): θ/2 = gd(s w0 t + u0) (Gudermannian),  θ̇ = 2 s w0 sech(…),  u0 = gd⁻¹(θ0/2).
 * θ is unwrapped: a rotating pendulum's angle keeps growing.
 */
import { ellipticF, jacobi } from '../solvers/elliptic.ts';
import { pendulumRegime, type PendulumParams } from './pendulum.ts';

export function pendulumExact(p: PendulumParams): (t: number) => [number, number] {
  const r = pendulumRegime(p);
  const { w0, k2, kc2 } = r;
  const k = Math.sqrt(k2);
  if (r.motion === 'libration') {
    const phi0 = Math.atan2(Math.sin(0.5 * p.theta0), p.omega0 / (2 * w0));
    const u0 = ellipticF(phi0, k2, kc2);
    return (t) => {
      const j = jacobi(w0 * t + u0, k2, kc2);
      // atan2(k sn, dn) keeps its digits near the turning points, where asin(k sn) would not.
      return [2 * Math.atan2(k * j.sn, j.dn), 2 * k * w0 * j.cn];
    };
  }
  const s = p.omega0 > 0 ? 1 : p.omega0 < 0 ? -1 : 0;
  if (r.motion === 'rotation') {
    const m = 1 / k2, mc = -kc2 / k2;
    const u0 = ellipticF(0.5 * p.theta0, m, mc);
    return (t) => {
      const j = jacobi(u0 + s * k * w0 * t, m, mc);
      return [2 * j.am, 2 * s * k * w0 * j.dn];
    };
  }
  // Separatrix. With ω0 = 0 it is the inverted equilibrium θ0 = ±π, which stays put.
  if (s === 0) return () => [p.theta0, 0];
  const u0 = Math.asinh(Math.tan(0.5 * p.theta0));
  return (t) => {
    const v = s * w0 * t + u0;
    return [2 * Math.atan(Math.sinh(v)), (2 * s * w0) / Math.cosh(v)];
  };
}
