import { describe, it, expect } from 'vitest';
import { bandVariance, CLASS_LEVELS, N0, N_MAX, N_MIN, ROAD_CLASSES } from './iso8608.ts';
import { bumpRoad, makeRoad, profileHeight, profileRms, randomProfile, randomRoad, sineRoad, stepRoad } from './road-profile.ts';

/** In-place radix-2 FFT (re, im of length 2^k). */
function fft(re: Float64Array, im: Float64Array): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) { [re[i], re[j]] = [re[j], re[i]]; [im[i], im[j]] = [im[j], im[i]]; }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const ang = (-2 * Math.PI) / len;
    for (let i = 0; i < n; i += len) {
      for (let k = 0; k < len / 2; k++) {
        const wr = Math.cos(ang * k), wi = Math.sin(ang * k);
        const a = i + k, b = a + len / 2;
        const tr = re[b] * wr - im[b] * wi, ti = re[b] * wi + im[b] * wr;
        re[b] = re[a] - tr; im[b] = im[a] - ti;
        re[a] += tr; im[a] += ti;
      }
    }
  }
}

/** One-sided Welch PSD (Hann window, 50 % overlap) of samples spaced ds: { n (cycles/m), G (m³) }. */
function welch(x: Float64Array, ds: number, seg: number): { n: number[]; G: number[] } {
  const w = new Float64Array(seg);
  let w2 = 0;
  for (let j = 0; j < seg; j++) { w[j] = 0.5 - 0.5 * Math.cos((2 * Math.PI * j) / seg); w2 += w[j] * w[j]; }
  const G = new Array<number>(seg / 2).fill(0);
  let count = 0;
  for (let start = 0; start + seg <= x.length; start += seg / 2) {
    let mean = 0;
    for (let j = 0; j < seg; j++) mean += x[start + j] / seg;
    const re = new Float64Array(seg), im = new Float64Array(seg);
    for (let j = 0; j < seg; j++) re[j] = (x[start + j] - mean) * w[j];
    fft(re, im);
    for (let k = 1; k < seg / 2; k++) G[k] += (2 * ds * (re[k] * re[k] + im[k] * im[k])) / w2;
    count++;
  }
  return { n: G.map((_, k) => k / (seg * ds)), G: G.map((g) => g / count) };
}

describe('deterministic roads', () => {
  it('sine: u = Z sin(Ωt)', () => {
    const r = sineRoad(0.05, 3);
    expect(r.height(0.7)).toBeCloseTo(0.05 * Math.sin(2.1), 15);
    expect(r.breakpoints).toEqual([]);
  });

  it('bump: (1 − cos) of height Z and length L met at 0.5 s, flat outside, zero slope at its ends', () => {
    const Z = 0.08, L = 0.5, v = 10, d = L / v;
    const r = bumpRoad(Z, L, v);
    expect(r.breakpoints).toEqual([0.5, 0.5 + d]);
    expect(r.height(0.5 + d / 2)).toBeCloseTo(Z, 15);
    expect(r.height(0.5 + d / 4)).toBeCloseTo(Z / 2, 15);
    expect(r.height(0.49)).toBe(0);
    expect(r.height(0.5 + d + 1e-3)).toBe(0);
    const e = 1e-6 * d; // slope at the ends ~ Z (π/d)² e → 0 with e
    expect(Math.abs(r.height(0.5 + e) / e)).toBeLessThan(1e-4);
    expect(Math.abs(r.height(0.5 + d - e) / e)).toBeLessThan(1e-4);
  });

  it('step: rises by Z over 1 cm of road at 0.5 s, monotone, with zero slope and curvature at both ends', () => {
    const Z = 0.1, v = 20, d = 0.01 / v;
    const r = stepRoad(Z, v);
    expect(r.breakpoints[0]).toBe(0.5);
    expect(r.breakpoints[1]).toBeCloseTo(0.5 + d, 15);
    expect(r.height(0.5)).toBe(0);
    expect(r.height(0.5 + d)).toBe(Z);
    expect(r.height(0.5 + d / 2)).toBeCloseTo(Z / 2, 12);
    expect(r.height(3)).toBe(Z);
    let prev = 0;
    for (let i = 1; i <= 100; i++) {
      const u = r.height(0.5 + (d * i) / 100);
      expect(u).toBeGreaterThanOrEqual(prev);
      prev = u;
    }
    const e = 1e-4 * d; // u ≈ 10 Z (e/d)³: slope and curvature vanish at the ends
    expect(r.height(0.5 + e) / (Z * (e / d) ** 2)).toBeLessThan(1e-3);
    expect((Z - r.height(0.5 + d - e)) / (Z * (e / d) ** 2)).toBeLessThan(1e-3);
  });
});

describe('random ISO 8608 road', () => {
  it('its bands tile 0.011–2.83 cycles/m with one frequency in each, carrying exactly the class variance', () => {
    for (const c of ROAD_CLASSES) {
      const p = randomProfile(c, 7);
      expect(p.edges[0]).toBe(N_MIN);
      expect(p.edges[p.edges.length - 1]).toBe(N_MAX);
      for (let i = 0; i < p.n.length; i++) {
        expect(p.n[i]).toBeGreaterThanOrEqual(p.edges[i]);
        expect(p.n[i]).toBeLessThanOrEqual(p.edges[i + 1]);
      }
      expect(profileRms(p)).toBeCloseTo(Math.sqrt(bandVariance(c, N_MIN, N_MAX)), 14);
    }
  });

  it('same seed → the same road; another seed → another road; u(0) = 0', () => {
    const a = makeRoad({ road: 'random', Z: 0, Omega: 0, speed: 15, bumpLength: 1, roadClass: 'C', seed: 42 });
    const b = makeRoad({ road: 'random', Z: 0, Omega: 0, speed: 15, bumpLength: 1, roadClass: 'C', seed: 42 });
    const c = makeRoad({ road: 'random', Z: 0, Omega: 0, speed: 15, bumpLength: 1, roadClass: 'C', seed: 43 });
    expect(a.height(0)).toBe(0);
    let diff = 0;
    for (let i = 0; i < 2000; i++) {
      const t = i * 0.01;
      expect(b.height(t)).toBe(a.height(t));
      diff = Math.max(diff, Math.abs(c.height(t) - a.height(t)));
    }
    expect(diff).toBeGreaterThan(a.amplitude);
    expect(randomProfile('C', 0).phase[0]).not.toBe(randomProfile('C', 2 ** 31).phase[0]);
  });

  it('the tabulated road the integrator reads equals the cosine sum far below the integrator\'s rtol', () => {
    // The cosine sum itself is only known to about |phase| · eps: 2π n v t reaches 3.6e4 rad at 100 m/s and 20 s.
    for (const speed of [1, 15, 100]) {
      const p = randomProfile('D', 3);
      const fast = randomRoad(p, speed, 20), exact = randomRoad(p, speed);
      let worst = 0;
      for (let i = 0; i <= 50_000; i++) {
        const t = (20 * i) / 50_000;
        worst = Math.max(worst, Math.abs(fast.height(t) - exact.height(t)));
      }
      expect(worst / exact.amplitude).toBeLessThan(2e-16 * 2 * Math.PI * N_MAX * speed * 20 * 20);
    }
  });

  it('has the class\'s spatial PSD: log-log slope −2 and level Gd(n0) within the class (Welch estimate)', () => {
    const ds = 0.05, seg = 4096, N = 16 * seg;
    for (const [cls, seed] of [['A', 1], ['C', 2], ['E', 3]] as const) {
      const p = randomProfile(cls, seed);
      const x = new Float64Array(N);
      for (let i = 0; i < N; i++) x[i] = profileHeight(p, i * ds);
      const { n, G } = welch(x, ds, seg);
      // Average the estimate in third-octave bands 0.05–2.5 cycles/m; for Gd ∝ n⁻² the band mean equals Gd at
      // the band's geometric centre, so (log centre, log mean) lie on the line of slope −2 through Gd(n0).
      const X: number[] = [], Y: number[] = [];
      for (let m = -9; m <= 13; m++) {
        const lo = N0 * 2 ** ((m - 0.5) / 3), hi = N0 * 2 ** ((m + 0.5) / 3);
        let s = 0, k = 0;
        n.forEach((nk, i) => { if (nk >= lo && nk < hi) { s += G[i]; k++; } });
        if (k === 0) continue;
        X.push(Math.log10(Math.sqrt(lo * hi) / N0));
        Y.push(Math.log10(s / k));
      }
      expect(X.length).toBeGreaterThan(15);
      const mx = X.reduce((a, b) => a + b) / X.length, my = Y.reduce((a, b) => a + b) / Y.length;
      let sxy = 0, sxx = 0;
      X.forEach((xi, i) => { sxy += (xi - mx) * (Y[i] - my); sxx += (xi - mx) ** 2; });
      const slope = sxy / sxx;
      const levelAtN0 = 10 ** (my - slope * mx);
      const L = CLASS_LEVELS[cls];
      expect(Math.abs(slope + 2)).toBeLessThan(0.25);
      expect(levelAtN0).toBeGreaterThan(L.mean / 2);
      expect(levelAtN0).toBeLessThan(L.mean * 2);
      // Tighter than the class band: each third-octave mean within 35 % of the target Gd.
      X.forEach((xi, i) => expect(Math.abs(Y[i] - Math.log10(L.mean) + 2 * xi)).toBeLessThan(Math.log10(1.35)));
    }
  });
});
