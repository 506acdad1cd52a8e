import { describe, it, expect } from 'vitest';
import { beam, type BeamParams } from './definition.ts';
import { beamPlaybackRate, beamSlowdown, formatDuration, slowdownFor, slowdownText, WALL_PERIOD } from './playback.ts';
import { defaults } from '../../core/param.ts';

const p0: BeamParams = defaults(beam.params);
const withP = (q: Partial<BeamParams>): BeamParams => ({ ...p0, ...q });

describe('beam playback', () => {
  it('one period of the selected mode takes about 1.5 wall seconds at any frequency (1–2 s)', () => {
    const cases: Partial<BeamParams>[] = [{}, { mode: 8 }, { mode: 20, bc: 'clamped-clamped' }, { E: 3e7, I: 170, A: 8.84, rho: 7.86e3, L: 15 }, { L: 20, E: 1e9 }, { L: 1e4 }];
    for (const q of cases) {
      const p = withP(q);
      const d = beam.derive(p);
      const wall = d.values.Tn! / beamPlaybackRate(p, d);
      expect(wall).toBeGreaterThan(1);
      expect(wall).toBeLessThan(2);
      expect(Math.abs(wall / WALL_PERIOD - 1)).toBeLessThan(0.05);
    }
  });

  it('rounds the factor to two digits, so the label is exact', () => {
    expect(slowdownFor(4.86e-3, 1.5)).toBe(310);
    expect(slowdownFor(6, 1.5)).toBe(0.25);
    expect(slowdownFor(1.5, 1.5)).toBe(1);
    expect(slowdownText(310)).toBe('slowed 310×');
    expect(slowdownText(0.25)).toBe('sped up 4×');
    expect(slowdownText(1)).toBe('in real time');
  });

  it('superposition: the slowest mode takes ≥ 2 s per period and the fastest ≥ 0.15 s', () => {
    const p = withP({ view: 'superposition', a1: 1, a4: 0.3 });
    const d = beam.derive(p);
    const w = d.values.omega;
    const s = beamSlowdown(p, d);
    expect((2 * Math.PI / w[0]!) * s).toBeGreaterThanOrEqual(2 * 0.95);
    expect((2 * Math.PI / w[3]!) * s).toBeGreaterThanOrEqual(0.15 * 0.95);
    // Only mode 2 in the sum: its period sets the pace, about 2 s.
    const p2 = withP({ view: 'superposition', a2: 1 });
    const d2 = beam.derive(p2);
    expect((2 * Math.PI / d2.values.omega[1]!) * beamSlowdown(p2, d2)).toBeCloseTo(2, 1);
  });

  it('formats durations in µs, ms or s', () => {
    expect(formatDuration(0.000767)).toBe('767 µs');
    expect(formatDuration(0.00486)).toBe('4.86 ms');
    expect(formatDuration(3.21)).toBe('3.21 s');
    expect(formatDuration(0)).toBe('0 s');
  });
});
