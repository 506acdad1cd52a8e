/**
 * The "Comfort and road holding" panel of quarter-car: the RMS body acceleration (ride comfort) and the RMS
 * tire deflection (road holding: the tire's load varies by k_t times it) over the run, the tire's static
 * deflection, and the first time a real wheel would leave the road (the tire stretched past its static
 * deflection), with a button that shows that moment — all from one scan of the trajectory (rideScan).
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { quarterCarFrequencies, rideScan, staticTireDeflection } from '../../models/quarter-car.ts';
import { makeRoad } from '../../models/road-profile.ts';
import { h } from '../../dom/html.ts';
import type { QuarterCarDemoParams, QuarterCarDerived } from './params.ts';
// window.vibrationLab (the page's handle) is declared by the shell's page entry.
import type {} from '../../shell/start-demo.ts';

/** Samples per period of the fastest motion for the RMS and lift-off scans, within [MIN, MAX] in all. */
const PER_PERIOD = 16, MIN_SAMPLES = 20000, MAX_SAMPLES = 100000;

/** The scan's sample count: enough for the wheel hop and the road's fastest content over the run. */
export function scanSamples(p: QuarterCarDemoParams, tSpan: number): number {
  const [, wHop] = quarterCarFrequencies(p);
  const road = makeRoad(p);
  const fastest = Math.max(wHop, Number.isFinite(road.rate) ? road.rate : 0);
  const n = Math.ceil((PER_PERIOD * tSpan * fastest) / (2 * Math.PI));
  return Math.min(MAX_SAMPLES, Math.max(MIN_SAMPLES, n + (n % 2)));
}

/**
 * ISO 2631-1:1997 Annex C's likely reactions to a frequency-weighted RMS acceleration (m/s²); its bands
 * overlap, so each is cut at the start of the next. Our value is not weighted: only a sense of size.
 */
const COMFORT: [number, string][] = [
  [0.315, 'not uncomfortable'], [0.63, 'a little uncomfortable'], [1, 'fairly uncomfortable'],
  [1.6, 'uncomfortable'], [2.5, 'very uncomfortable'], [Infinity, 'extremely uncomfortable'],
];

export function comfortWord(rms: number): string {
  return COMFORT.find(([limit]) => rms < limit)![1];
}

function mm(m: number): string {
  return `${formatValue(m * 1000, 3)} mm`;
}

export const ridePanel: PanelSpec<QuarterCarDemoParams, QuarterCarDerived> = {
  id: 'ride',
  title: 'Comfort and road holding',
  place: 'info',
  build(el) {
    const dd = (key: string): HTMLElement => h('dd', { 'data-ride': key });
    const c = { acc: dd('accRms'), tire: dd('tireRms'), share: dd('tireShare'), limit: dd('static'), lift: dd('liftoff') };
    const row = (text: string, v: HTMLElement): HTMLElement => h('div', { class: 'readout' }, h('dt', {}, text), v);
    const verdict = h('p', { class: 'ride-verdict', 'data-ride': 'verdict' });
    const comfort = h('p', { class: 'ride-note', 'data-ride': 'comfort' });
    const show = h('button', { type: 'button', class: 'btn btn-liftoff', 'data-action': 'show-liftoff', hidden: true }, 'Show that moment');
    let liftAt: number | null = null;
    show.addEventListener('click', () => { if (liftAt !== null) window.vibrationLab?.setTime(liftAt); });
    el.append(
      h('dl', { class: 'readouts' },
        row('RMS body acceleration (comfort)', c.acc),
        row('RMS tire deflection (road holding)', c.tire),
        row('… as a share of the static deflection', c.share),
        row('Static tire deflection δₛₜ = weight / kₜ', c.limit),
        row('First lift-off', c.lift)),
      comfort, verdict, show,
      h('p', { class: 'ride-note' }, 'RMS values are over the whole run, start-up included.'),
    );
    return {
      update(p, _d, traj) {
        const limit = staticTireDeflection(p);
        const n = scanSamples(p, traj.tReached - traj.t0);
        const { accRms: acc, tireRms: tire, liftoff } = rideScan(traj, limit, n);
        liftAt = liftoff;
        c.acc.textContent = `${formatValue(acc, 3)} m/s²`;
        comfort.textContent = `For scale: on ISO 2631-1's comfort scale this reads "${comfortWord(acc)}" (the standard weights the acceleration by frequency; this value is unweighted).`;
        c.tire.textContent = mm(tire);
        c.share.textContent = `${formatValue((100 * tire) / limit, 2)} %`;
        c.limit.textContent = mm(limit);
        c.lift.textContent = liftAt === null ? 'none' : `t = ${formatValue(liftAt, 4)} s`;
        verdict.textContent = liftAt === null
          ? 'The tire stays compressed all through the run: the wheel keeps its grip.'
          : `At t = ${formatValue(liftAt, 4)} s the tire is stretched past its static deflection (x − u > ${mm(limit)}): a real wheel would leave the road. `
            + 'The model\'s tire can pull, so its wheel stays down; from then on it is not a real car.';
        show.hidden = liftAt === null;
      },
    };
  },
};
