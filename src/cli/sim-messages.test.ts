/** The CLI's refusals say exactly what happened: a repeated key, and a --dt giving more samples than it prints. */
import { describe, expect, it } from 'vitest';
import { runSim } from './sim.ts';
import { countText, MAX_SAMPLES, sampleCountError, smallestDt } from './sample-count.ts';
import { gridCount } from '../core/trajectory.ts';

function run(argv: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = runSim(argv, { out: (s) => { out += s; }, err: (s) => { err += s; } });
  return { code, out, err };
}

describe('sim: a key given more than once', () => {
  it('different values are refused, every value named, nothing printed', () => {
    expect(run(['free', 'k=1', 'k=2'])).toEqual({ code: 2, out: '', err: 'sim: k is given twice ("1" and "2"); give it once' });
    expect(run(['free', 'k=1', 'k=2', 'k=3']).err).toBe('sim: k is given 3 times ("1", "2", "3"); give it once');
  });

  it('the same value twice is harmless and accepted', () => {
    const r = run(['free', 'k=300', 'k=300', '--t-end=0.02']);
    expect(r.code).toBe(0);
    expect((JSON.parse(r.out) as { params: { k: number } }).params.k).toBe(300);
  });
});

describe('sim: the sample count', () => {
  it('names the exact count of the spec grid (⌊tEnd/dt + 1e-9⌋ + 1), not one less', () => {
    expect(gridCount(10, 1e-5)).toBe(1_000_001); // 10/1e-5 = 999999.9999999999
    expect(run(['free', 'tEnd=10', '--dt=1e-5'])).toEqual({
      code: 2, out: '',
      err: 'sim: --dt=1e-5 over tEnd = 10 s gives 1,000,001 samples, more than the 1,000,000 one run prints, so nothing was printed; use --dt=1.01e-5 or larger',
    });
  });

  it('a tiny --dt: the count exactly while a double holds it, its magnitude beyond', () => {
    expect(sampleCountError('1e-9', 1e-9, 5)).toBe('--dt=1e-9 over tEnd = 5 s gives 5,000,000,001 samples, more than the 1,000,000 one run prints, so nothing was printed; use --dt=5.01e-6 or larger');
    expect(countText(5, 5e-324, gridCount(5, 5e-324))).toBe('about 1.0×10^324');
    expect(sampleCountError('0.01', 0.01, 1000)).toBeNull();
  });

  it('the --dt it suggests fits, and the three-digit value below it does not', () => {
    for (const tEnd of [5, 10, 30, 1000, 1e4, 0.3]) {
      const dt = smallestDt(tEnd);
      const unit = 10 ** (Math.floor(Math.log10(dt)) - 2);
      expect(gridCount(tEnd, dt)).toBeLessThanOrEqual(MAX_SAMPLES);
      expect(gridCount(tEnd, Number((dt - unit).toPrecision(3)))).toBeGreaterThan(MAX_SAMPLES);
    }
  });
});
