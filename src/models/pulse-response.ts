/**
 * The exact (Duhamel) response from rest to a load pulse, normalized: u = x/(F0/k) solves
 *   ü + 2ζωn u̇ + ωn² u = ωn² f(t),  u(0) = u̇(0) = 0,  f = F/F0 (src/models/pulse-load.ts).
 * Piece by piece: on a linear piece f = a + bτ (τ = t − start) the response is the particular solution
 *   u_p = a + bτ − 2ζb/ωn  (u̇_p = b)
 * plus the free response that matches the state carried over from the previous piece; on the half-sine piece
 * it is the exact sine response from rest (src/models/pulse-sine-response.ts). Every ζ ≥ 0 is covered
 * (src/models/pulse-free-response.ts). This is for tests and the exact peak; the page plots the integrator.
 */
import { freeState } from './pulse-free-response.ts';
import { loadSegments, segmentIndex, type LoadSegment, type PulseShape } from './pulse-load.ts';
import { sineFromRest } from './pulse-sine-response.ts';

export interface ResponsePiece {
  load: LoadSegment;
  /** The state [u, u̇] at load.start. */
  u0: number;
  v0: number;
}

export interface PulseResponse {
  readonly wn: number;
  readonly zeta: number;
  readonly pieces: readonly ResponsePiece[];
  /** [u, u̇] at t ≥ 0. */
  at(t: number): [number, number];
  /** [u, u̇] at t from the formula of piece i (t inside that piece). */
  onPiece(i: number, t: number): [number, number];
}

function pieceState(wn: number, zeta: number, p: ResponsePiece, t: number): [number, number] {
  const s = p.load;
  if (s.kind === 'sine') return sineFromRest(wn, zeta, s.omega, t - s.start);
  const tau = t - s.start;
  const shift = s.a - (2 * zeta * s.b) / wn; // u_p(0)
  const [uh, vh] = freeState(wn, zeta, p.u0 - shift, p.v0 - s.b, tau);
  return [shift + s.b * tau + uh, s.b + vh];
}

export function pulseResponse(shape: PulseShape, wn: number, zeta: number, td: number): PulseResponse {
  const loads = loadSegments(shape, td);
  const pieces: ResponsePiece[] = [];
  let u0 = 0, v0 = 0;
  for (const load of loads) {
    const piece = { load, u0, v0 };
    pieces.push(piece);
    if (Number.isFinite(load.end)) [u0, v0] = pieceState(wn, zeta, piece, load.end);
  }
  return {
    wn,
    zeta,
    pieces,
    at(t) {
      if (t <= 0) return [0, 0];
      const i = segmentIndex(loads, t);
      return pieceState(wn, zeta, pieces[i], t);
    },
    onPiece(i, t) {
      return pieceState(wn, zeta, pieces[i], t);
    },
  };
}
