/**
 * The energy view, generated over the registry: on every page whose demo has the spec's energy channels (KE, PE,
 * Ediss, Ein), the bar view at the scrubber's time shows exactly the CLI's channels at that t, its balance bar
 * is KE + PE + Ediss − Ein, and over the CLI's whole run the balance stays at its t = 0 value to 1e-8 of the
 * largest KE (at the defaults: undamped, damped and forced runs are the unit tests' job, energy-channels.test.ts).
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { test, expect, openDemo } from './fixtures.ts';
import { demos } from '../../src/demos/registry.ts';
import { hasEnergyChannels } from '../../src/core/energy-channels.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const withEnergy = demos.filter((d) => d.kind === 'time' && hasEnergyChannels(d.channels.map((c) => c.key))).map((d) => d.id);

function cli(id: string): { t: number[]; series: Record<string, number[]> } {
  const r = spawnSync('node', ['scripts/sim.mjs', id, '--format=json'], { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`sim ${id}: ${r.stderr}`);
  return JSON.parse(r.stdout) as { t: number[]; series: Record<string, number[]> };
}

test('the registry has demos with energy channels', () => {
  expect(withEnergy.length).toBeGreaterThanOrEqual(8);
});

for (const id of withEnergy) {
  test(`${id}: the energy bars equal the CLI's channels at the scrubber's time; the balance holds`, async ({ page, log }) => {
    void log;
    const out = cli(id);
    const { KE, PE, Ediss, Ein } = out.series;
    const balance = KE.map((_, i) => KE[i] + PE[i] + Ediss[i] - Ein[i]);
    const maxKE = Math.max(...KE);
    expect(maxKE).toBeGreaterThan(0);
    const drift = Math.max(...balance.map((b) => Math.abs(b - balance[0])));
    expect(drift / maxKE, 'balance drift over max KE').toBeLessThan(1e-8);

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
  });
}
