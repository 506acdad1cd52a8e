/**
 * The one place that wires a demo: params → trajectory → frame → views, URL state, the clock, the toolbar and
 * the embed API. A parameter change re-solves and redraws synchronously; a time change only looks up.
 */
import type { Derived } from '../core/demo-model.ts';
import { defaults, type Params } from '../core/param.ts';
import { parseQuery, type PageState } from '../core/query.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import { unitsFromOptions, type DisplayUnits } from '../core/display-units.ts';
import { sampleTrajectory, type Sampled } from '../plots/sampled.ts';
import { createStage } from '../scene/stage.ts';
import { controlsPanel, type ControlsPanel } from '../ui/controls-panel.ts';
import { notices as noticesArea } from '../ui/notices.ts';
import { readouts as readoutsView, type Readouts } from '../ui/readouts.ts';
import { transport as transportBar } from '../ui/transport.ts';
import { createClock } from './clock.ts';
import type { DemoView } from './demo-view.ts';
import { buildPlots } from './build-plots.ts';
import { buildPanels } from './build-panels.ts';
import { urlWriter } from './url-sync.ts';
import { installKeys } from './keys.ts';
import { toolbar } from './toolbar.ts';
import { displayDialog } from './display-dialog.ts';
import { applyTheme, themeOf, type Theme } from './theme.ts';
import { teachingPanel } from './teaching-panel.ts';
import { describeState, liveDescription } from './scene-description.ts';
import { attachDataTable } from './data-table.ts';
import { installEmbedApi, postHeight } from './embed-api.ts';
import type { ShellContext } from './context.ts';
import { installCompactLayout } from './compact-layout.ts';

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
  const root = document.documentElement;
  root.classList.toggle('embed', page.embed);
  root.classList.toggle('no-controls', page.hideControls);
  let theme: Theme = themeOf(page.options.theme);
  let units: DisplayUnits = unitsFromOptions(page.options);
  applyTheme(theme);
  const notices = noticesArea(need('notices'));
  notices.set('url', parsed.notices);

  let traj!: Trajectory;
  let derived!: Derived;
  let sampled!: Sampled;
  let frame!: Frame;
  let t = page.t ?? 0;

  const controlsBox = need('controls');
  let panel!: ControlsPanel;
  const buildControls = (): void => {
    panel = controlsPanel(model.params, model.presets ?? [], (key, value) => setParams({ ...page.params, [key]: value }),
      (preset) => setParams({ ...page.params, ...preset.params }), () => setParams(defaults(model.params)), units);
    controlsBox.replaceChildren(panel.el);
    panel.lock(page.lock);
  };
  buildControls();
  const stage = createStage(need('scene'), view.scene.width, view.scene.height, view.scene.label);
  const sceneUpdate = view.scene.build(stage);
  const plots = buildPlots(need('plots'), view.plots);
  const tables = plots.map(attachDataTable);
  const readoutsBox = need('readouts');
  let ro!: Readouts;
  const buildReadouts = (): void => { ro = readoutsView(model.derived, units); readoutsBox.replaceChildren(ro.el); };
  buildReadouts();
  const writeUrl = urlWriter(model);
  const panels = buildPanels(view.panels ?? [], need('plots'), readoutsBox, {
    setParams: (p) => setParams({ ...page.params, ...p }),
    params: () => ({ ...page.params }),
    setTime: (nt) => ctx.setTime(nt),
    play: (on) => ctx.play(on),
  });
  const describe = liveDescription(need('scene-description'));

  const clock = createClock({
    now: () => t,
    end: () => traj.tReached,
    rate: () => view.playbackRate?.(page.params, derived) ?? 1,
    advance: (nt) => showTime(nt),
    stopped: () => { bar.show(t, traj.tEnd, clock.playing()); writeState(); },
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

  function redrawPlots(): void {
    for (const p of plots) p.update({ params: page.params, derived, traj, sampled, units });
    for (const p of plots) p.cursor(frame);
    for (const tb of tables) tb.refresh();
  }

  function recompute(): void {
    // Phase marks (vl:*) for the benchmark; cleared first, so they never pile up.
    for (const m of performance.getEntriesByType('mark')) if (m.name.startsWith('vl:')) performance.clearMarks(m.name);
    performance.mark('vl:start');
    derived = model.derive(page.params);
    performance.mark('vl:derive');
    traj = model.solve(page.params);
    performance.mark('vl:solve');
    sampled = sampleTrajectory(traj);
    performance.mark('vl:sample');
    notices.set('solve', traj.truncated ? [traj.truncated] : []);
    ro.update(derived);
    panel.show(page.params);
    performance.mark('vl:readouts');
    for (const p of panels) p.update(page.params, derived, traj);
    performance.mark('vl:panels');
    bar.setRange(traj.tEnd);
    t = Math.min(t, traj.tReached);
    frame = traj.at(t);
    redrawPlots();
    performance.mark('vl:plots');
    showTime(t, true);
    performance.mark('vl:scene');
    describe(describeState(model, page.params, derived));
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

  const statusEl = need('status');
  const ctx: ShellContext = {
    model, stage, plots,
    page: () => page, params: () => ({ ...page.params }), t: () => t, frame: () => frame, derived: () => derived,
    traj: () => traj, playing: () => clock.playing(),
    setParams: (p) => setParams({ ...page.params, ...p }),
    setTime: (nt) => { clock.pause(); showTime(nt); },
    play: (on) => { if (on) clock.play(); else clock.pause(); bar.show(t, traj.tEnd, clock.playing()); },
    status: (msg) => { statusEl.textContent = msg; },
    refresh: () => { buildControls(); buildReadouts(); recompute(); },
  };
  const display = displayDialog(() => ({ theme, units }), (s) => {
    theme = s.theme;
    units = s.units;
    applyTheme(theme);
    const o = { ...page.options };
    for (const [k, v, dflt] of [['theme', theme, 'auto'], ['angle', units.angle, 'rad'], ['freq', units.freq, 'rad/s'], ['damping', units.damping, 'ratio']] as const) {
      if (v === dflt) delete o[k]; else o[k] = v === 'rad/s' ? 'rads' : v;
    }
    page.options = o;
    ctx.refresh();
    writeState();
  });
  toolbar(need('toolbar'), ctx, () => display.open());
  teachingPanel(need('teaching'), model, (p) => setParams({ ...page.params, ...p }), model.text?.instructor ?? null);

  recompute();
  installCompactLayout(page.embed, () => requestAnimationFrame(() => redrawPlots()));
  installKeys(() => bar.el.querySelector<HTMLButtonElement>('[data-action="play"]')!.click());
  new ResizeObserver(() => redrawPlots()).observe(need('plots'));
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => redrawPlots());
  const api = installEmbedApi(ctx);
  postHeight(api.parentOrigin);
  const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
  if (page.t === null && !reduced && page.options.play !== '0') { clock.play(); bar.show(t, traj.tEnd, true); }

  return {
    state: () => ({ params: { ...page.params }, t, playing: clock.playing(), derived, frame, truncated: traj.truncated }),
    setParams: ctx.setParams,
    setTime: ctx.setTime,
    play: ctx.play,
  };
}
