/**
 * `beam`: the pure definition of the Euler–Bernoulli beam-modes demo (kind 'shape').
 * ωn = (βnL)² √(EI/(ρA L⁴)); φn(x) normalized so that ∫₀ᴸ φn² dx = L, φn > 0 just right of x = 0.
 *
 * Time axis: solve() returns the modal coordinate q(t) = sin(ωn t) of the selected mode in TRUE time t (s),
 * over three periods of that mode, tEnd = 3·Tn = 6π/ωn, so three full cycles are on the axis at any frequency
 * (a 1 kHz mode spans 3 ms, a 0.5 Hz mode 6 s). The deflection drawn is w(x, t) = φn(x)·q(t) with an arbitrary
 * amplitude. Playing that in real time is pointless above a few Hz, so the page should run its clock slowed
 * down by the factor Tn/(1 s) (one period per second of wall time) and label the axis in true seconds.
 */
import { defineDemo, type DerivedOfDemo, type ParamsOfDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { fromFunction } from '../../core/trajectory.ts';
import { BEAM_BCS, BEAM_BC_LABELS, betaL, type BeamBc } from '../../models/beam/end-conditions.ts';
import { beamMode } from '../../models/beam/mode-shape.ts';
import { interiorNodes } from '../../models/beam/nodes.ts';
import { beamOmega, type BeamSection } from '../../models/beam/frequencies.ts';
import { beamText } from './text.ts';

/** Periods of the selected mode on the time axis. */
export const BEAM_PERIODS_SHOWN = 3;

/** Modes the page's superposition view adds up (amplitudes a1…a4). */
export const SUPERPOSED_MODES = 4;
/** The keys of the superposition view's modal amplitudes a1…a4 (page-only parameters). */
export const AMP_KEYS = ['a1', 'a2', 'a3', 'a4'] as const;
export type AmplitudeKey = (typeof AMP_KEYS)[number];

/**
 * The page's superposition view: the modal amplitudes a1…a4. Page-only keys: they change neither the CLI's
 * derived values nor its mode-shape series.
 */
export function superposedAmplitudes(p: Readonly<Record<AmplitudeKey, number>>): number[] {
  return AMP_KEYS.map((k) => p[k]);
}

/** What the mode formulas read: the end conditions, the selected mode and the section. */
interface ModeInput extends BeamSection {
  bc: BeamBc;
  mode: number;
}

/** ω of the slowest mode the superposition view adds up (mode 1 when every amplitude is 0). */
function slowestSuperposedOmega(p: ModeInput & Readonly<Record<AmplitudeKey, number>>): number {
  const k = Math.max(0, superposedAmplitudes(p).findIndex((a) => a !== 0));
  return beamOmega(betaL(p.bc, k + 1), p);
}

/** ωn (rad/s) of the selected mode. */
export function beamModeOmega(p: ModeInput): number {
  return beamOmega(betaL(p.bc, p.mode), p);
}

// Sections of the material presets (rectangular, width × depth, bending about the width):
// A = b·h, I = b·h³/12, rounded to 5 digits like the spec's default.
const FLAT_BAR = { A: 5e-4, I: 4.1667e-9 }; // 50 mm × 10 mm steel or aluminium flat bar, 1 m long
const JOIST = { A: 5e-3, I: 4.1667e-6 }; // 50 mm × 100 mm timber joist on edge, 4 m span

export const beam = defineDemo({
  id: 'beam',
  title: 'Beam vibration modes',
  kind: 'shape',
  params: [
    words('bc', 'End conditions', BEAM_BCS, 'clamped-free', { ...BEAM_BC_LABELS }, {
      help: 'The first-named end is at x = 0. Free–free shows the flexible modes; its two rigid-body modes sit at ω = 0.',
    }),
    num('mode', 'Mode number', 'n', '', [1, 8], 1, '[1, 20]', { step: 1, integer: true }),
    num('E', "Young's modulus", 'E', 'Pa', [1e9, 400e9], 200e9, '[1e3, 1e13]', { scale: 'log' }),
    num('rho', 'Density', 'ρ', 'kg/m³', [500, 20000], 7850, '[1, 1e5]', { scale: 'log' }),
    num('A', 'Cross-section area', 'A', 'm²', [1e-5, 1e-2], 5e-4, '(0, 1e3]', { scale: 'log' }),
    num('I', 'Second moment of area', 'I', 'm⁴', [1e-10, 1e-5], 4.1667e-9, '(0, 1e4]', { scale: 'log' }),
    num('L', 'Length', 'L', 'm', [0.1, 20], 1, '(0, 1e4]', { step: 0.01 }),
    // Page-only keys (not in the spec's table; they keep the page's view in its link): the superposition view,
    // its modal amplitudes, and the free-free rigid-body modes in the overlay plot.
    words('view', 'Animation', ['mode', 'superposition'], 'mode', { mode: 'The selected mode', superposition: 'Modes 1–4 superposed' }),
    ...AMP_KEYS.map((k, i) => num(k, `Amplitude of mode ${i + 1} (superposition)`, `a_${i + 1}`, '', [-1, 1], 0, '[-10, 10]', { step: 0.05 })),
    words('rigid', 'Free–free rigid-body modes', ['hide', 'show'], 'hide', { hide: 'Hidden', show: 'Shown in the overlay plot' }),
  ],
  channels: [{ key: 'q', label: 'Modal coordinate (w = φn(x)·q)', symbol: 'q', unit: '' }],
  derived: [
    { key: 'betaLn', label: 'Eigenvalue of the selected mode', symbol: 'β_{n}L', unit: '' },
    { key: 'wn', label: 'Natural frequency of the selected mode', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'fn', label: 'Natural frequency of the selected mode', symbol: 'f_n', unit: 'Hz' },
    { key: 'Tn', label: 'Period of the selected mode', symbol: 'T_n', unit: 's' },
    { key: 'nodes', label: 'Interior nodes of the selected mode', symbol: 'x/L', unit: '', show: 'readout' },
    { key: 'betaL', label: 'Eigenvalues, modes 1…', symbol: 'βL', unit: '', show: 'data' },
    { key: 'omega', label: 'Natural frequencies, modes 1…', symbol: 'ω', unit: 'rad/s', show: 'data' },
    { key: 'f', label: 'Natural frequencies, modes 1…', symbol: 'f', unit: 'Hz', show: 'data' },
    { key: 'sigma', label: 'Mode-shape coefficients, modes 1…', symbol: 'σ', unit: '', show: 'data' },
  ],
  presets: [
    { id: 'steel', label: 'Steel bar', description: 'Steel (E = 200 GPa, ρ = 7850 kg/m³), 50 mm × 10 mm flat bar, 1 m long.', params: { E: 200e9, rho: 7850, ...FLAT_BAR, L: 1 } },
    { id: 'aluminium', label: 'Aluminium bar', description: 'Aluminium alloy (E = 69 GPa, ρ = 2700 kg/m³), the same 50 mm × 10 mm bar, 1 m long: E/ρ is almost that of steel, so are the frequencies.', params: { E: 69e9, rho: 2700, ...FLAT_BAR, L: 1 } },
    { id: 'timber', label: 'Timber joist', description: 'Softwood along the grain (E = 11 GPa, ρ = 500 kg/m³), 50 mm × 100 mm joist on edge, 4 m span.', params: { E: 11e9, rho: 500, ...JOIST, L: 4 } },
    { id: 'original', label: 'Original data', description: "The 2012 original's data set as given: E = 3e7, I = 170, A = 8.84, ρ = 7.86e3, L = 15 (mixed units, taken as consistent).", params: { E: 3e7, I: 170, A: 8.84, rho: 7.86e3, L: 15 } },
  ],
  text: beamText,
  derive(p) {
    const count = Math.max(8, p.mode);
    const notes: string[] = [];
    const bl: number[] = [];
    const omega: number[] = [];
    const f: number[] = [];
    const sigma: number[] = [];
    for (let k = 1; k <= count; k++) {
      const m = beamMode(p.bc, k);
      const w = beamOmega(m.betaL, p);
      bl.push(m.betaL);
      omega.push(w);
      f.push(w / (2 * Math.PI));
      if (m.sigma !== null) sigma.push(m.sigma);
    }
    // The page shows βnL and the shape; the note says what is special about them (and why the CLI has no σ).
    if (p.bc === 'pinned-pinned') notes.push('Pinned–pinned: βnL = nπ exactly and the shape is the pure sine φn = √2 sin(nπx/L), with no hyperbolic part (so it has no mode-shape coefficient σ).');
    if (p.bc === 'free-free') {
      notes.push('Free–free: two rigid-body modes (translation and rotation) exist at ω = 0; the modes numbered here are the flexible ones (mode 1: βL ≈ 4.730).');
    }
    const wn = omega[p.mode - 1];
    // (βL/L)² overflows for a beam of L = 5e-324 m: such a frequency has no double, so it is plainly absent.
    const finite = (w: number): number | null => (Number.isFinite(w) ? w : null);
    if (!Number.isFinite(wn)) notes.push(`ωn = (βnL/L)²·√(EI/(ρA)) is larger than any double at these values: the frequencies and the period are not shown, and the shape is drawn at rest.`);
    return {
      values: {
        betaLn: bl[p.mode - 1],
        wn: finite(wn),
        fn: finite(wn / (2 * Math.PI)),
        Tn: Number.isFinite(wn) ? (2 * Math.PI) / wn : null,
        nodes: interiorNodes(beamMode(p.bc, p.mode)),
        betaL: bl,
        omega: omega.map(finite),
        f: f.map(finite),
        sigma: p.bc === 'pinned-pinned' ? null : sigma,
      },
      notes,
    };
  },
  solve(p) {
    const wn = beamModeOmega(p);
    // The superposition view spans three periods of its slowest mode, so every mode in the sum completes
    // at least three cycles.
    const wAxis = p.view === 'superposition' ? slowestSuperposedOmega(p) : wn;
    // A frequency beyond the doubles (see derive) has no time axis: the shape stands at its largest deflection.
    if (!Number.isFinite(wn) || !Number.isFinite(wAxis)) return fromFunction(1, ['q'], (_t, out) => { out[0] = 1; });
    const tEnd = (BEAM_PERIODS_SHOWN * 2 * Math.PI) / wAxis;
    return fromFunction(tEnd, ['q'], (t, out) => { out[0] = Math.sin(wn * t); });
  },
  shape(p, points) {
    const m = beamMode(p.bc, p.mode);
    const x: number[] = [];
    const phi: number[] = [];
    const last = points - 1;
    for (let i = 0; i < points; i++) {
      // ξ = i/(N−1) exactly (not x/L after rounding), and the last point is exactly L.
      const xi = i / last;
      x.push(i === last ? p.L : xi * p.L);
      phi.push(m.phi(xi));
    }
    return { x, series: { phi } };
  },
});

/** The typed parameters of `beam` (its view, scene and panels use them). */
export type BeamParams = ParamsOfDemo<typeof beam>;
/** The typed derived values of `beam`. */
export type BeamDerived = DerivedOfDemo<typeof beam>;
