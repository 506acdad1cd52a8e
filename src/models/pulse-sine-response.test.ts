import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { sineDuhamelForm, sineFromRest, sineSteadyForm } from './pulse-sine-response.ts';

/** u(t) = ωn² ∫₀ᵗ g(t − s) sin Ωs ds, g(τ) = e^{−ζωnτ} sin(ωdτ)/ωd, by 5-point Gauss–Legendre on 400 panels. */
function duhamelQuadrature(wn: number, zeta: number, W: number, t: number): number {
  const wd = wn * Math.sqrt(1 - zeta * zeta);
  const g = (tau: number) => (Math.exp(-zeta * wn * tau) * Math.sin(wd * tau)) / wd;
  const x = [0, 0.5384693101056831, 0.906179845938664];
  const w = [0.5688888888888889, 0.47862867049936647, 0.23692688505618908];
  const panels = 400, h = t / panels;
  const f = (s: number) => g(t - s) * Math.sin(W * s);
  let sum = 0;
  for (let p = 0; p < panels; p++) {
    const c = (p + 0.5) * h;
    sum += w[0] * f(c) + w[1] * (f(c - 0.5 * h * x[1]) + f(c + 0.5 * h * x[1])) + w[2] * (f(c - 0.5 * h * x[2]) + f(c + 0.5 * h * x[2]));
  }
  return wn * wn * 0.5 * h * sum;
}

describe('sine load from rest', () => {
  it('undamped resonance: u = ½(sin ωt − ωt cos ωt)', () => {
    for (const t of [0, 0.1, 0.5, 1.3, 2]) {
      const w = 4.2;
      const [u, v] = sineFromRest(w, 0, w, t);
      expect(Math.abs(u - 0.5 * (Math.sin(w * t) - w * t * Math.cos(w * t)))).toBeLessThan(1e-14);
      expect(Math.abs(v - 0.5 * w * w * t * Math.sin(w * t))).toBeLessThan(1e-13);
    }
  });

  it('undamped, off resonance: u = (sin Ωt − r sin ωn t)/(1 − r²), including r within 1e-9 of 1', () => {
    for (const r of [0.3, 0.9, 1 - 1e-6, 1 + 1e-9, 1.7]) {
      const wn = 2.5, W = r * wn;
      for (const t of [0.2, 0.9, 1.4]) {
        const [u] = sineFromRest(wn, 0, W, t);
        // Written as a product, so the formula itself does not cancel near r = 1:
        // sin Ωt − r sin ωn t = 2 cos((Ω+ωn)t/2) sin((Ω−ωn)t/2) − (r − 1) sin ωn t, with r − 1 = (Ω − ωn)/ωn
        // taken from Ω itself (exact), since Ω = r ωn is rounded.
        const d = (W - wn) / wn;
        const num = 2 * Math.cos(((W + wn) * t) / 2) * Math.sin(((W - wn) * t) / 2) - d * Math.sin(wn * t);
        const ref = num / (-d * (2 + d));
        expect(Math.abs(u - ref)).toBeLessThan(1e-12 * Math.max(1, Math.abs(ref)));
      }
    }
  });

  it('damped: agrees with a quadrature of the Duhamel integral', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 20, noNaN: true }), fc.double({ min: 0, max: 0.95, noNaN: true }),
        fc.double({ min: 0.2, max: 3, noNaN: true }), fc.double({ min: 0.05, max: 1, noNaN: true }),
        (wn, zeta, r, tFrac) => {
          const W = r * wn, t = (tFrac * Math.PI) / W; // within the half-sine pulse, t ≤ td = π/Ω
          const [u] = sineFromRest(wn, zeta, W, t);
          expect(Math.abs(u - duhamelQuadrature(wn, zeta, W, t))).toBeLessThan(1e-10 * Math.max(1, Math.abs(u)));
        },
      ),
      { numRuns: 100 },
    );
  });

  it('the two exact forms agree where both keep their digits, and the selected one satisfies the equation', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 20, noNaN: true }), fc.double({ min: 0, max: 0.3, noNaN: true }),
        fc.double({ min: 0.6, max: 1.4, noNaN: true }), fc.double({ min: 0.05, max: 1, noNaN: true }),
        (wn, zeta, r, tFrac) => {
          const W = r * wn, t = (tFrac * Math.PI) / W;
          const wd = wn * Math.sqrt(1 - zeta * zeta);
          const detune = Math.hypot(zeta * wn, W - wd) / W;
          if (detune > 0.03) {
            const a = sineDuhamelForm(wn, zeta, W, t), b = sineSteadyForm(wn, zeta, W, t);
            const scale = Math.max(1, Math.abs(a[0]));
            expect(Math.abs(a[0] - b[0])).toBeLessThan(1e-11 * scale / detune);
            expect(Math.abs(a[1] - b[1])).toBeLessThan(1e-11 * scale * wn / detune);
          }
          const h = 1e-4 / wn;
          const m = sineFromRest(wn, zeta, W, t - h), c = sineFromRest(wn, zeta, W, t), p = sineFromRest(wn, zeta, W, t + h);
          const acc = (p[0] - 2 * c[0] + m[0]) / (h * h);
          const res = acc + 2 * zeta * wn * c[1] + wn * wn * c[0] - wn * wn * Math.sin(W * t);
          expect(Math.abs(res)).toBeLessThan(1e-5 * wn * wn * Math.max(1, Math.abs(c[0])));
        },
      ),
      { numRuns: 300 },
    );
    const [u0, v0] = sineFromRest(3, 0.01, 3, 0);
    expect(u0).toBe(0);
    expect(v0).toBe(0);
  });
});
