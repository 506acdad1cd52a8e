/**
 * The derived values of `duffing` (spec keys):
 *   wn = √(k/m);
 *   frf = { Omega_i = 0.2 ωn + i·2.8 ωn/299 (i = 0…299), A_i = the harmonic-balance amplitudes there (duffing-balance.ts) };
 *   backbone = { A_j = j·Amax/199 (j = 0…199, Amax the largest A in frf), Omega_j = ωn √(1 + 3 k3 A_j²/(4k)) }:
 *     the free oscillation's amplitude-dependent frequency, which the resonance peak leans along; null where
 *     1 + 3 k3 A²/(4k) < 0 (a softening spring's frequency has fallen to zero), and no backbone at all when F0 = 0.
 */
import { softeningBarrier, duffingNaturalFrequency, type DuffingParams } from './duffing.ts';
import { balanceAmplitudes } from './duffing-balance.ts';

// Type aliases, not interfaces, so that they stay assignable to index-signature records such as DerivedValues.
export type DuffingFrf = {
  Omega: number[];
  A: number[][];
};

export type DuffingBackbone = {
  A: number[];
  Omega: (number | null)[];
};

export interface DuffingDerived {
  values: { wn: number; frf: DuffingFrf; backbone: DuffingBackbone | null };
  notes: string[];
}

export const FRF_POINTS = 300;
export const BACKBONE_POINTS = 200;

export function duffingDerived(p: DuffingParams): DuffingDerived {
  const notes: string[] = [];
  const wn = duffingNaturalFrequency(p);
  const frf = duffingFrf(p);
  let Amax = 0;
  for (const list of frf.A) for (const A of list) Amax = Math.max(Amax, A);
  let backbone: DuffingBackbone | null = null;
  if (p.F0 === 0) notes.push('With F0 = 0 there is no forced response: every list in frf.A is empty and there is no backbone.');
  else if (!(Amax > 0)) notes.push('No finite harmonic-balance amplitude on the frequency grid: there is no backbone.');
  else backbone = duffingBackbone(p, Amax);
  if (backbone?.Omega.includes(null)) {
    notes.push('The backbone frequency ωn√(1 + 3k3A²/(4k)) is imaginary for A > √(4k/(3|k3|)): those points of the backbone are not given.');
  }
  if (p.k3 < 0 && frf.A.some((list) => list.some((A) => A > softeningBarrier(p)))) {
    notes.push(`Some harmonic-balance amplitudes exceed the softening barrier √(k/|k3|) = ${Number(softeningBarrier(p).toPrecision(3))} m: they are listed but cannot be reached.`);
  }
  return { values: { wn, frf, backbone }, notes };
}

/** The harmonic-balance response on the spec's grid of 300 frequencies. */
export function duffingFrf(p: DuffingParams): DuffingFrf {
  const wn = duffingNaturalFrequency(p);
  const Omega: number[] = [], A: number[][] = [];
  for (let i = 0; i < FRF_POINTS; i++) {
    const W = 0.2 * wn + (i * (2.8 * wn)) / (FRF_POINTS - 1);
    Omega.push(W);
    A.push(balanceAmplitudes(p, W));
  }
  return { Omega, A };
}

/** The backbone Ω(A) on A_j = j·Amax/199; null where the radicand is negative. */
export function duffingBackbone(p: Pick<DuffingParams, 'k' | 'm' | 'k3'>, Amax: number): DuffingBackbone {
  const wn = duffingNaturalFrequency(p);
  const A: number[] = [], Omega: (number | null)[] = [];
  for (let j = 0; j < BACKBONE_POINTS; j++) {
    const Aj = (j * Amax) / (BACKBONE_POINTS - 1);
    A.push(Aj);
    Omega.push(backboneFrequency(p, Aj, wn));
  }
  return { A, Omega };
}

/** ωn √(1 + 3 k3 A²/(4k)) (rad/s), or null when the radicand is negative. */
export function backboneFrequency(p: Pick<DuffingParams, 'k' | 'm' | 'k3'>, A: number, wn = duffingNaturalFrequency(p)): number | null {
  const g = 1 + (3 * p.k3 * A * A) / (4 * p.k);
  return g >= 0 ? wn * Math.sqrt(g) : null;
}
