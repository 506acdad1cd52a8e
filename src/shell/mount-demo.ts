/**
 * The one place that wires a demo: params → trajectory → frame → views, URL state and the clock.
 * A parameter change re-solves and redraws synchronously; a time change only looks the trajectory up.
 */
import type { Derived } from '../core/demo-model.ts';
import { defaults, type Params } from '../core/param.ts';
import { parseQuery, type PageState } from '../core/query.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import { sampleTrajectory, type Sampled } from '../plots/sampled.ts';
import { createStage } from '../scene/stage.ts';
import { controlsPanel } from '../ui/controls-panel.ts';
import { notices as noticesArea } from '../ui/notices.ts';
import { readouts as readoutsView } from '../ui/readouts.ts';
import { transport as transportBar } from '../ui/transport.ts';
import { createClock } from './clock.ts';
import type { DemoView } from './demo-view.ts';
import { buildPlots } from './build-plots.ts';
import { urlWriter } from './url-sync.ts';
import { installKeys } from './keys.ts';
import { buildPanels } from './build-panels.ts';

export interface DemoHandle {
  state(): { params: Params; t: number; playing: boolean; derived: Derived; frame: Frame; truncated: false | string };
  setParams(p: Params): string[];
  setTime(t: number): void;
  play(on: boolean): void;
}

function need(id: string): HTMLElement {
  const el = document.getElementById(id);
  if (!el) throw new Error(`page is missing #${id}`);
  return el;
}

export function mountDemo(view: DemoView): DemoHandle {
  const { model } = view;
  const parsed = parseQuery(model, location.search);
  const page: PageState = parsed.state;
  if (page.embed) document.documentElement.classList.add('embed');
  if (page.hideControls) document.documentElement.classList.add('no-controls');
  const notices = noticesArea(need('notices'));
  notices.set('url', parsed.notices);

  let traj!: Trajectory;
  let derived!: Derived;
  let sampled!: Sampled;
  let frame!: Frame;
  let t = page.t ?? 0;

  const panel = controlsPanel(model.params, model.presets ?? [], (key, value) => setParams({ ...page.params, [key]: value }),
    (preset) => setParams({ ...page.params, ...preset.params }), () => setParams(defaults(model.params)));
  need('controls').append(panel.el);
  panel.lock(page.lock);
  const stage = createStage(need('scene'), view.scene.width, view.scene.height, view.scene.label);
  const sceneUpdate = view.scene.build(stage);
  const plots = buildPlots(need('plots'), view.plots);
  const ro = readoutsView(model.derived);
  need('readouts').append(ro.el);
  const writeUrl = urlWriter(model);
  const panels = buildPanels(view.panels ?? [], need('plots'), need('readouts'), {
    setParams: (p) => setParams({ ...page.params, ...p }),
    params: () => ({ ...page.params }),
  });

  const clock = createClock({
    now: () => t,
    end: () => traj.tReached,
    rate: () => view.playbackRate?.(page.params, derived) ?? 1,
    advance: (nt) => showTime(nt),
    stopped: () => bar.show(t, traj.tEnd, clock.playing()),
  });
  const bar = transportBar({
    togglePlay: () => { if (clock.playing()) clock.pause(); else clock.play(); bar.show(t, traj.tEnd, clock.playing()); writeState(); },
    step: (dir) => { clock.pause(); showTime(t + dir * traj.tEnd / 400); },
    seek: (nt) => { clock.pause(); showTime(nt); },
    setSpeed: (s) => clock.setSpeed(s),
    setLoop: (on) => clock.setLoop(on),
    reset: () => { clock.pause(); showTime(0); },
  });
  need('transport').append(bar.el);

  function writeState(): void {
    writeUrl({ ...page, t: clock.playing() ? null : t });
  }

  function recompute(): void {
    derived = model.derive(page.params);
    traj = model.solve(page.params);
    sampled = sampleTrajectory(traj);
    notices.set('solve', traj.truncated ? [traj.truncated] : []);
    for (const p of plots) p.update({ params: page.params, derived, traj, sampled });
    ro.update(derived);
    for (const p of panels) p.update(page.params, derived, traj);
    panel.show(page.params);
    bar.setRange(traj.tEnd);
    showTime(Math.min(t, traj.tReached), true);
  }

  function showTime(nt: number, force = false): void {
    const clamped = Math.min(Math.max(Number.isFinite(nt) ? nt : 0, 0), traj.tReached);
    if (!force && clamped === t && frame) return;
    t = clamped;
    frame = traj.at(t);
    sceneUpdate(page.params, frame, derived);
    for (const p of plots) p.cursor(frame);
    for (const p of panels) p.frame?.(frame, page.params);
    bar.show(t, traj.tEnd, clock.playing());
    if (!clock.playing()) writeState();
  }

  function setParams(next: Params): string[] {
    let p = next;
    const msgs: string[] = [];
    if (model.reconcile) {
      const r = model.reconcile(p);
      p = r.params;
      msgs.push(...r.notices);
    }
    notices.set('params', msgs);
    page.params = p;
    recompute();
    writeState();
    return msgs;
  }

  recompute();
  installKeys(() => bar.el.querySelector<HTMLButtonElement>('[data-action="play"]')!.click());
  new ResizeObserver(() => { for (const p of plots) p.update({ params: page.params, derived, traj, sampled }); for (const p of plots) p.cursor(frame); }).observe(need('plots'));
  const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
  if (page.t === null && !reduced && page.options.play !== '0') { clock.play(); bar.show(t, traj.tEnd, true); }

  return {
    state: () => ({ params: { ...page.params }, t, playing: clock.playing(), derived, frame, truncated: traj.truncated }),
    setParams: (p) => setParams({ ...page.params, ...p }),
    setTime: (nt) => { clock.pause(); showTime(nt); },
    play: (on) => { if (on) clock.play(); else clock.pause(); bar.show(t, traj.tEnd, clock.playing()); },
  };
}
