/**
 * The six load shapes of the `pulse` demo, normalized: F(t) = F0 · f(t), f dimensionless, t in s, td the
 * pulse duration (s). Every shape is right-continuous (at a corner the later formula already holds):
 *   step           f = 1
 *   rectangular    f = 1 for t < td, then 0 (at t = td the load is already 0)
 *   ramp           f = t/td for t < td, then 1 (ramp and hold)
 *   triangular     f = 2t/td for t < td/2, 2(1 − t/td) for td/2 ≤ t < td, then 0 (symmetric)
 *   decaying-ramp  f = 1 − t/td for t < td, then 0
 *   half-sine      f = sin(πt/td) for t < td, then 0
 * Between breakpoints f is linear, f = a + b(t − start), or (half-sine) sin(Ωt), Ω = π/td. Segment i lies
 * between breakpoints i−1 and i, the same numbering as the integrator's `segment` argument.
 */

export const PULSE_SHAPES = ['step', 'rectangular', 'ramp', 'triangular', 'decaying-ramp', 'half-sine'] as const;
export type PulseShape = (typeof PULSE_SHAPES)[number];

export const PULSE_SHAPE_LABELS: Readonly<Record<PulseShape, string>> = {
  step: 'Step',
  rectangular: 'Rectangular pulse',
  ramp: 'Ramp and hold',
  triangular: 'Triangular pulse',
  'decaying-ramp': 'Decaying ramp',
  'half-sine': 'Half sine',
};

export type LoadSegment =
  | { kind: 'linear'; start: number; end: number; a: number; b: number }
  | { kind: 'sine'; start: number; end: number; omega: number };

/** Does the shape end (f = 0 after td)? step and ramp hold their load for ever. */
export function isPulse(shape: PulseShape): boolean {
  return shape !== 'step' && shape !== 'ramp';
}

/** The corners of f in (0, ∞), sorted. */
export function loadBreakpoints(shape: PulseShape, td: number): number[] {
  if (shape === 'step') return [];
  if (shape === 'triangular') return [td / 2, td];
  return [td];
}

/** The pieces of f on [0, ∞); the last one has end = Infinity and a constant value. */
export function loadSegments(shape: PulseShape, td: number): LoadSegment[] {
  const lin = (start: number, end: number, a: number, b: number): LoadSegment => ({ kind: 'linear', start, end, a, b });
  switch (shape) {
    case 'step': return [lin(0, Infinity, 1, 0)];
    case 'rectangular': return [lin(0, td, 1, 0), lin(td, Infinity, 0, 0)];
    case 'ramp': return [lin(0, td, 0, 1 / td), lin(td, Infinity, 1, 0)];
    case 'triangular': return [lin(0, td / 2, 0, 2 / td), lin(td / 2, td, 1, -2 / td), lin(td, Infinity, 0, 0)];
    case 'decaying-ramp': return [lin(0, td, 1, -1 / td), lin(td, Infinity, 0, 0)];
    case 'half-sine': return [{ kind: 'sine', start: 0, end: td, omega: Math.PI / td }, lin(td, Infinity, 0, 0)];
  }
}

/**
 * f on a given piece (the piece's own formula, so a step ending on a corner still sees its own load). At td below
 * about 1e-308 the slope b = ±1/td or ±2/td and Ω = π/td overflow: then f is formed from the fraction of the piece
 * elapsed, (t − start)/(end − start), since every sloped piece changes f by exactly ±1.
 */
export function segmentLoad(s: LoadSegment, t: number): number {
  if (s.kind === 'sine') return Number.isFinite(s.omega) ? Math.sin(s.omega * t) : Math.sin(Math.PI * (t / s.end));
  if (Number.isFinite(s.b)) return s.a + s.b * (t - s.start);
  const dt = t - s.start;
  return dt === 0 ? s.a : s.a + Math.sign(s.b) * Math.min(1, dt / (s.end - s.start));
}

/** The index of the piece that holds t (right-continuous: a corner belongs to the later piece). */
export function segmentIndex(segs: readonly LoadSegment[], t: number): number {
  let i = 0;
  while (i < segs.length - 1 && t >= segs[i].end) i++;
  return i;
}

/** f(t), right-continuous. */
export function loadAt(shape: PulseShape, td: number, t: number): number {
  if (t < 0) return 0;
  const segs = loadSegments(shape, td);
  return segmentLoad(segs[segmentIndex(segs, t)], t);
}
