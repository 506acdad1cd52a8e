/**
 * The energy view and the energy balance on the page, generated over the registry: on every page whose demo has
 * the spec's energy channels (KE, PE, Ediss, Ein), the CLI's run at the defaults holds the balance, the bar view
 * at the scrubber's time shows exactly the CLI's channels at that t and its balance bar is KE + PE + Ediss − Ein;
 * then, in the same page load, the page is set (vibrationLab.setParams) to an undamped, a damped and a forced run
 * in turn, and in the series the page itself exports (its CSV) KE + PE + Ediss − Ein stays at its t = 0 value to
 * 1e-8 of the run's largest KE. Each run is checked to be what it is called: undamped means Ediss is 0 throughout,
 * damped that it grows, forced that the forcing did work (Ein ≠ 0), unforced that it did none.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { test, expect, openDemo } from './fixtures.ts';
import { exportedCsv } from './csv-download.ts';
import { demos } from '../../src/demos/registry.ts';
import { hasEnergyChannels } from '../../src/core/energy-channels.ts';
import { defaults, type Params } from '../../src/core/param.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const withEnergy = demos.filter((d) => d.kind === 'time' && hasEnergyChannels(d.channels.map((c) => c.key)));

type Kind = 'undamped' | 'damped' | 'undamped, forced' | 'damped, forced';
/**
 * Each demo's runs (changes from its defaults). Where a demo has no forcing key it is said, and only undamped and
 * damped runs are made; where it is always forced (the pulse's load, the road, the absorber's force: from rest
 * with no forcing nothing moves) its undamped and damped runs are both forced.
 */
const RUNS: Record<string, { noForcing?: string; alwaysForced?: string; runs: [Kind, Params][] }> = {
  free: { noForcing: 'free vibration has no forcing key', runs: [['undamped', { zeta: 0 }], ['damped', { zeta: 0.3, x0: -0.08, v0: 0.9 }]] },
  pulse: { alwaysForced: 'the load pulse is the forcing (F0 > 0)', runs: [['undamped, forced', { zeta: 0, shape: 'half-sine' }], ['damped, forced', { zeta: 0.1, shape: 'ramp', td: 0.7 }]] },
  base: { runs: [['undamped', { zeta: 0, Z: 0, x0: 0.08 }], ['damped', { zeta: 0.2, Z: 0, x0: 0.08 }], ['undamped, forced', { zeta: 0, r: 1.3 }], ['damped, forced', { zeta: 0.3, r: 2.5, x0: 0.05, v0: -0.4 }]] },
  forced: { runs: [['undamped', { zeta: 0, F0: 0, x0: 0.1, tEnd: 10 }], ['damped', { zeta: 0.1, F0: 0, x0: 0.1, tEnd: 10 }], ['damped, forced', { tEnd: 10 }], ['damped, forced', { excitation: 'unbalance', zeta: 0.05, r: 1.4, x0: 0.02, tEnd: 10 }]] },
  friction: { noForcing: 'Coulomb friction has no forcing key', runs: [['undamped', { mu: 0, zeta: 0 }], ['damped', {}], ['damped', { mu: 0.05, zeta: 0.05, v0: 0.8 }]] },
  duffing: { runs: [['undamped', { zeta: 0, F0: 0, x0: 0.1, tEnd: 10 }], ['damped', { zeta: 0.1, F0: 0, x0: 0.15, tEnd: 10 }], ['damped, forced', { tEnd: 10 }], ['undamped, forced', { zeta: 0, tEnd: 10 }]] },
  pendulum: { runs: [['undamped', {}], ['damped', { zeta: 0.1 }], ['damped, forced', { zeta: 0.2, drive: 12, Omega: 2.5, tEnd: 20 }]] },
  'two-dof': { runs: [['undamped', {}], ['damped', { c1: 2, c2: 5 }], ['damped, forced', { c1: 1, F0: 50, Omega: 10.2, forceOn: 2 }]] },
  'three-dof': { runs: [['undamped', {}], ['damped', { c1: 20, c3: 3 }], ['damped, forced', { c2: 4, F0: 100, Omega: 40, forceOn: 2 }]] },
  chain: { noForcing: 'the chain has no forcing key', runs: [['undamped', { tEnd: 10 }], ['damped', { c: 0.5, ends: 'fixed-free', init: 'mass', j: 8, tEnd: 10 }]] },
  'quarter-car': { alwaysForced: 'the road is the forcing', runs: [['undamped, forced', { cSusp: 0, tEnd: 10 }], ['damped, forced', { tEnd: 10 }], ['damped, forced', { road: 'bump', tEnd: 10 }]] },
  absorber: { alwaysForced: 'the force drives it from rest', runs: [['undamped, forced', {}], ['damped, forced', { c2: 5 }]] },
};

function cli(id: string): { t: number[]; series: Record<string, number[]> } {
  const r = spawnSync('node', ['scripts/sim.mjs', id, '--format=json'], { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`sim ${id}: ${r.stderr}`);
  return JSON.parse(r.stdout) as { t: number[]; series: Record<string, number[]> };
}

test('the registry has demos with energy channels, and each has its undamped, damped and forced runs here', () => {
  expect(withEnergy.length).toBeGreaterThanOrEqual(8);
  expect(Object.keys(RUNS).sort()).toEqual(withEnergy.map((d) => d.id).sort());
  for (const [id, r] of Object.entries(RUNS)) {
    const kinds = r.runs.map(([k]) => k);
    expect(kinds.some((k) => k.startsWith('undamped')) && kinds.some((k) => k.startsWith('damped')), id).toBe(true);
    expect(kinds.some((k) => k.endsWith('forced')), `${id}: a forced run, or the reason there is none`).toBe(!r.noForcing);
    if (r.alwaysForced) expect(kinds.every((k) => k.endsWith('forced')), id).toBe(true);
  }
});

for (const model of withEnergy) {
  const id = model.id;
  test(`${id}: the energy bars equal the CLI's channels; the page's own series hold the balance on undamped, damped and forced runs`, async ({ page, log }) => {
    void log;
    const out = cli(id);
    const { KE, PE, Ediss, Ein } = out.series;
    const balance = KE.map((_, i) => KE[i] + PE[i] + Ediss[i] - Ein[i]);
    const maxKE = Math.max(...KE);
    expect(maxKE).toBeGreaterThan(0);
    expect(Math.max(...balance.map((v) => Math.abs(v - balance[0]))) / maxKE, 'the CLI at the defaults: balance drift over max KE').toBeLessThan(1e-8);

    await openDemo(page, id, 't=0');
    await expect(page.locator('[data-plot="energy"] path.series')).toHaveCount(4);
    const n = out.t.length - 1;
    for (const i of [0, 37, Math.floor(n / 3), Math.floor((4 * n) / 5)]) {
      await page.evaluate((t) => window.vibrationLab!.setTime(t), out.t[i]);
      const shown = await page.locator('[data-plot="energy-bars"] text.bar-value').evaluateAll((ts) =>
        Object.fromEntries(ts.map((t) => [t.getAttribute('data-key'), Number((t as SVGTextElement).dataset.value)])));
      const want = { KE: KE[i], PE: PE[i], Ediss: Ediss[i], Ein: Ein[i], balance: balance[i] };
      for (const [k, v] of Object.entries(want)) {
        expect(Math.abs(shown[k] - v), `${k} at t = ${out.t[i]}`).toBeLessThanOrEqual(1e-12 * Math.max(maxKE, Math.abs(v)));
      }
      await expect(page.locator('[data-plot="energy-bars"] text.bar-value[data-key="KE"]')).toContainText(' J');
    }

    // The runs, in this page load: each set whole (defaults and the run's changes) through the page's handle, then
    // the page's CSV export read back. Durations of at most 20 s keep the spec's time down (the defaults' longer
    // runs are the CLI's check above).
    await page.locator('[data-action="export"]').click();
    const { runs, noForcing, alwaysForced } = RUNS[id] as { runs: [string, Params][]; noForcing?: string; alwaysForced?: string };
    if (noForcing) test.info().annotations.push({ type: 'no forced run', description: noForcing });
    if (alwaysForced) test.info().annotations.push({ type: 'every run forced', description: alwaysForced });
    for (const [kind, change] of runs) {
      const what = `${id} ${kind} ${JSON.stringify(change)}`;
      const notices = await page.evaluate((p) => window.vibrationLab!.setParams(p), { ...defaults(model.params), ...change });
      expect(notices, what).toEqual([]);
      const { cols, meta } = await exportedCsv(page);
      expect(meta.truncated, `${what}: solved to its end`).toBeUndefined();
      const [ke, pe, ed, ei] = ['KE [J]', 'PE [J]', 'Ediss [J]', 'Ein [J]'].map((h) => cols[h]);
      expect(ke.length, what).toBeGreaterThan(100);
      const b = ke.map((_, i) => ke[i] + pe[i] + ed[i] - ei[i]);
      const top = Math.max(...ke);
      expect(top, what).toBeGreaterThan(0);
      const drift = Math.max(...b.map((v) => Math.abs(v - b[0]))) / top;
      expect(drift, `${what}: balance drift over the largest KE`).toBeLessThan(1e-8);
      if (kind.startsWith('undamped')) expect(Math.max(...ed.map(Math.abs)), `${what}: nothing dissipated`).toBe(0);
      if (kind.startsWith('damped')) expect(ed.at(-1)!, `${what}: energy dissipated`).toBeGreaterThan(1e-3 * top);
      if (kind.endsWith('forced')) expect(Math.max(...ei.map(Math.abs)), `${what}: the forcing did work`).toBeGreaterThan(1e-3 * top);
      else expect(Math.max(...ei.map(Math.abs)), `${what}: no forcing`).toBe(0);
    }
  });
}
