/**
 * The absorber's FRF plots agree with the spec's `frf` and with the page's note: signed for the undamped absorber
 * (the phase flips at ωa and through each pole, and the axis runs below zero), magnitudes with a damper.
 */
import { describe, it, expect } from 'vitest';
import { defaults } from '../../core/param.ts';
import { absorber } from './definition.ts';
import { absorberCurves, amplitudeLabel, mainMassCurves, omegaMarker, signedCurve, yDomain } from './response-curves.ts';
import type { AbsorberDemoParams } from './view-params.ts';

const p0 = defaults(absorber.params);
const withP = (q: Partial<AbsorberDemoParams>): AbsorberDemoParams => ({ ...p0, ...q });
const at = (c: { x: ArrayLike<number>; y: ArrayLike<number> }, r: number): number => c.y[Array.from(c.x).findIndex((x) => Math.abs(x - r) < 1e-9)];

describe('absorber FRF plots', () => {
  it('c2 = 0 (tuned, ωa = ωp): X1 changes sign at ωa, X2 is in antiphase there, the axis is signed', () => {
    const q = withP({ c2: 0 });
    const d = absorber.derive(q);
    expect(d.notes.join(' ')).toContain('signed');
    const [x1, alone] = mainMassCurves(q, d);
    const [x2] = absorberCurves(q, d);
    // Between ω1 and ωa the main mass moves against the force, past ωa (up to ω2) with it.
    expect(at(x1, 0.95)).toBeLessThan(0);
    expect(at(x1, 1.05)).toBeGreaterThan(0);
    expect(at(x1, 0.5)).toBeGreaterThan(0);
    // The absorber is in antiphase with the force at ωa: X2 = −k1/k2 static deflections.
    expect(at(x2, 1)).toBeCloseTo(-200 / 40, 9);
    // The main system alone: 1/(1 − r²), negative past its resonance.
    expect(at(alone, 1.5)).toBeCloseTo(1 / (1 - 2.25), 12);
    expect(yDomain(q, 'X1')[0]).toBeLessThan(0);
    expect(yDomain(q, 'X2')[0]).toBeLessThan(0);
    expect(amplitudeLabel('₁')(q)).toBe('X₁ / (F₀/k₁)');
  });

  it('c2 = 0: the Ω marker is on the signed curve, held at the bottom edge with its value when far below', () => {
    const q = withP({ c2: 0, Omega: 0.95 * Math.sqrt(200) });
    const [m] = omegaMarker(q, 'X1');
    const [x1] = mainMassCurves(q, absorber.derive(q));
    expect(m.y).toBeCloseTo(at(x1, 0.95), 9);
    const [m2] = omegaMarker(withP({ c2: 0, Omega: 1.05 * 11.327 }), 'X2');
    expect(m2.y).toBe(yDomain(q, 'X2')[0]);
    expect(m2.label).toMatch(/^↓ −\d/);
  });

  it('a pole crossing is a gap, not a line across the plot; a zero crossing stays joined', () => {
    expect(signedCurve([5, 50, -50, -5], 8).map(Number.isNaN)).toEqual([false, false, true, false]);
    expect(signedCurve([0.2, -0.2, null], 8).map(Number.isNaN)).toEqual([false, false, true]);
  });

  it('c2 > 0: magnitudes from zero up, labelled with bars', () => {
    const q = withP({ c2: 2 });
    const d = absorber.derive(q);
    for (const c of [...mainMassCurves(q, d), ...absorberCurves(q, d)]) for (const v of Array.from(c.y)) if (Number.isFinite(v)) expect(v).toBeGreaterThanOrEqual(0);
    expect(yDomain(q, 'X1')[0]).toBe(0);
    expect(amplitudeLabel('₂')(q)).toBe('|X₂| / (F₀/k₁)');
  });
});
