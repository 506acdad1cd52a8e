/**
 * The free page's words about critical damping, checked against the model: from rest, ζ = 1 returns without
 * overshoot; pushed towards rest faster than ωn|x0| it crosses zero exactly once; and the assignment (fastest to
 * within 1 % of rest, m, k and the release from rest held fixed) has an answer below ζ = 1, as the text says.
 */
import { describe, expect, it } from 'vitest';
import { free } from './definition.ts';
import { defaults } from '../../core/param.ts';
import { freeExact } from '../../models/free-vibration.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';

type P = ParamsOfDemo<typeof free>;
const base = { ...defaults(free.params) } as P;
const a = free.text!.assignment!;
const setting = { ...base, ...a.params } as P;

/** Sign changes of x on a fine grid over [0, tEnd]. */
function crossings(p: P, tEnd: number): number {
  let n = 0;
  let last = freeExact(p, 0)[0];
  for (let i = 1; i <= 20000; i++) {
    const x = freeExact(p, (tEnd * i) / 20000)[0];
    if (x !== 0 && last !== 0 && Math.sign(x) !== Math.sign(last)) n++;
    if (x !== 0) last = x;
  }
  return n;
}

/** The last time |x| leaves the band 1 % of x0, on a fine grid (the time to get within 1 % of rest for good). */
function settle(p: P, tEnd: number): number {
  const band = 0.01 * Math.abs(p.x0);
  let t = 0;
  for (let i = 0; i <= 40000; i++) {
    const ti = (tEnd * i) / 40000;
    if (Math.abs(freeExact(p, ti)[0]) > band) t = ti;
  }
  return t;
}

describe('free: critical damping as the About text says it', () => {
  it('the text says "fastest return to rest without overshoot" and names the one crossing', () => {
    const about = free.text!.about;
    expect(about).not.toContain('overshooting more than once');
    expect(about).toContain('the fastest return to rest without overshoot');
    expect(about).toContain('crosses it once');
  });

  it('from rest, ζ = 1 never crosses zero; less damping overshoots, more is slower into a small band', () => {
    const crit = { ...setting, zeta: 1 };
    expect(crossings(crit, 10)).toBe(0);
    // Any ζ below 1 overshoots (crosses); any above is slower into the band.
    expect(crossings({ ...setting, zeta: 0.95 }, 10)).toBeGreaterThan(0);
    expect(settle({ ...setting, zeta: 1.2 }, 10)).toBeGreaterThan(settle(crit, 10));
  });

  it('pushed towards rest faster than ωn|x0| (the second prompt), ζ = 1 crosses exactly once', () => {
    const p = { ...base, ...free.text!.tryThis![1].params } as P;
    const wn = Math.sqrt(p.k / p.m);
    expect(p.zeta).toBe(1);
    expect(Math.sign(p.v0)).toBe(-Math.sign(p.x0));
    expect(Math.abs(p.v0)).toBeGreaterThan(wn * Math.abs(p.x0));
    expect(crossings(p, 10)).toBe(1);
    expect(crossings({ ...p, v0: -0.5 * wn * p.x0 }, 10)).toBe(0);
  });

  it('the assignment: the fastest ζ into 1 % of rest lies below 1 (a little overshoot), so it is worth asking', () => {
    expect(a.varies).toEqual(['zeta']);
    expect(setting.v0).toBe(0);
    let best = { zeta: 0, t: Infinity };
    for (let z = 0.5; z <= 1.5 + 1e-9; z += 0.01) {
      const t = settle({ ...setting, zeta: z }, 5);
      if (t < best.t) best = { zeta: z, t };
    }
    expect(best.zeta).toBeGreaterThan(0.7);
    expect(best.zeta).toBeLessThan(0.95);
    expect(best.t).toBeLessThan(settle({ ...setting, zeta: 1 }, 5));
  });
});
