/**
 * What the beam scene draws at an instant, from the definition's values: the selected mode
 * w = φn(x)·q(t) (q from the trajectory), or the superposition Σ aₙ φₙ(x) sin ωₙ t of modes 1–4.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Frame } from '../../core/trajectory.ts';
import { formatValue } from '../../core/format.ts';
import { beamMode } from '../../models/beam/mode-shape.ts';
import { superposition } from '../../models/beam/superposition.ts';
import type { BeamDrawing } from './scene.ts';
import { beamSamples } from './geometry.ts';
import { superposedAmplitudes, SUPERPOSED_MODES, type BeamDerived, type BeamParams } from './definition.ts';
import { beamSlowdown, formatDuration, slowdownText } from './playback.ts';

const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** "f₁₂" from ("f", 12). */
export function sub(s: string, n: number): string {
  return s + String(n).split('').map((c) => SUB[Number(c)]).join('');
}

/** Hz with four digits, or kHz above 10 kHz. */
export function formatHz(f: number): string {
  return f >= 1e4 ? `${formatValue(f / 1e3, 4)} kHz` : `${formatValue(f, 4)} Hz`;
}

export function beamDrawing(p: BeamParams, f: Frame, d: Derived<BeamDerived>): BeamDrawing {
  const bc = p.bc;
  const omega = d.values.omega;
  // The page has one clock, the transport's readout; the caption says only how the animation is slowed.
  const clock = `animation ${slowdownText(beamSlowdown(p, d))} at 1×`;
  const length = `L = ${formatValue(p.L, 4)} m`;
  if (p.view === 'superposition') {
    const amps = superposedAmplitudes(p);
    // A frequency beyond the doubles (only at L near 5e-324 m) stands still: its shape is drawn at rest.
    const s = superposition(bc, amps, omega.map((w) => w ?? 0));
    const xi = beamSamples(SUPERPOSED_MODES);
    const used = amps.map((a, i) => (a !== 0 ? i + 1 : 0)).filter((n) => n > 0);
    const head = used.length
      ? `Modes ${used.join(' + ')} superposed, each at its own frequency`
      : 'Superposition: set the amplitudes a₁…a₄';
    return { bc, xi, w: xi.map((x) => s.w(x, f.t)), bound: xi.map((x) => s.bound(x)), nodes: [], caption: [head, clock], length };
  }
  const n = p.mode;
  const m = beamMode(bc, n);
  const xi = beamSamples(n);
  const phi = xi.map((x) => m.phi(x));
  const wn = omega[n - 1];
  const fn = wn === null ? null : wn / (2 * Math.PI);
  const head = fn === null
    ? `Mode ${n} · ${sub('f', n)} beyond double precision (see the note)`
    : `Mode ${n} · ${sub('f', n)} = ${formatHz(fn)} · ${sub('T', n)} = ${formatDuration(1 / fn)}`;
  return {
    bc, xi, w: phi.map((v) => v * f.q), bound: phi.map(Math.abs),
    nodes: d.values.nodes, caption: [head, clock], length,
  };
}
