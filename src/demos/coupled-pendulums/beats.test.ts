/**
 * A whole beat on the page: the beats preset and every beats prompt set what fixes the beat period and a tEnd
 * that shows at least one whole beat (the spec's default tEnd of 80 s, kept, shows about half of one), and the
 * beats panel says how long a whole beat takes and how much of one the run shows.
 */
import { describe, expect, it } from 'vitest';
import { coupledPendulums as demo, type CoupledPendulumsParams } from './definition.ts';
import { defaults } from '../../core/param.ts';
import { BEATS, BEAT_KEYS } from './params.ts';
import { beatsShown } from './beats-panel.ts';

const base = defaults(demo.params) as CoupledPendulumsParams;
const tbeat = (setting: Readonly<Record<string, number | string>>): number =>
  demo.derive({ ...base, ...setting } as CoupledPendulumsParams).values.Tbeat!;
const tEndDesc = demo.params.find((d) => d.key === 'tEnd')!;
const slider = tEndDesc.kind === 'number' ? tEndDesc.slider : [0, 0];

describe('coupled pendulums: a whole beat', () => {
  it('at the defaults a whole beat takes 150.5 s: the spec\'s 80 s shows about half of one', () => {
    expect(base.tEnd).toBe(80);
    expect(tbeat({})).toBeCloseTo(150.5, 1);
    expect(base.tEnd / tbeat({})).toBeCloseTo(0.53, 2);
  });

  const beatSettings: [string, Readonly<Record<string, number | string>>][] = [
    ['the beats preset', demo.presets!.find((p) => p.id === 'beats')!.params],
    ...demo.text!.tryThis!.filter((tt) => tt.params.theta10 !== tt.params.theta20).map((tt, i): [string, Readonly<Record<string, number | string>>] => [`prompt ${i + 1}`, tt.params]),
    ['the assignment', demo.text!.assignment!.params],
  ];
  for (const [name, setting] of beatSettings) {
    it(`${name} fixes the beat period and shows a whole beat within the slider`, () => {
      for (const k of BEAT_KEYS) expect(setting, `${name}: ${k}`).toHaveProperty(k);
      const T = tbeat(setting);
      expect(setting.tEnd as number, name).toBeGreaterThanOrEqual(T);
      expect(setting.tEnd as number).toBeLessThanOrEqual(slider[1]);
      // Whatever the page showed before: the same beat from a very different state.
      const other = demo.derive({ ...base, m1: 7, m2: 3, L: 2, a: 1, g: 20, k: 5, ...setting } as CoupledPendulumsParams).values.Tbeat!;
      expect(other).toBeCloseTo(T, 9);
    });
  }
  it('the preset, three prompts and the assignment are checked', () => {
    expect(beatSettings.length).toBe(5);
    const { model: _model, ...rest } = BEATS;
    expect(demo.presets!.find((p) => p.id === 'beats')!.params).toEqual(rest);
  });

  it('the prompts\' numbers are the model\'s: k = 0.2 halves the beat near enough, 6.02 s in phase', () => {
    const p2 = demo.text!.tryThis![1].params;
    expect(tbeat(p2) / tbeat(BEATS)).toBeCloseTo(0.51, 2);
    const w1 = demo.derive({ ...base, ...demo.text!.tryThis![3].params } as CoupledPendulumsParams).values.w[0];
    expect((2 * Math.PI) / w1).toBeCloseTo(6.02, 2);
  });

  it('the panel says how long a whole beat takes and how much of one the run shows', () => {
    expect(beatsShown(150.5, 80)).toBe('A whole beat takes 150.5 s; this 80 s run shows 0.53 of one: set t_end to 151 s or more to see the energy come back.');
    expect(beatsShown(150.5, 160)).toBe('A whole beat takes 150.5 s; this 160 s run shows 1.1 beats.');
    expect(beatsShown(76.7, 160)).toBe('A whole beat takes 76.7 s; this 160 s run shows 2.1 beats.');
    expect(beatsShown(100, 100)).toBe('A whole beat takes 100 s; this 100 s run shows one whole beat.');
    expect(beatsShown(null, 80)).toBe('');
  });
});
