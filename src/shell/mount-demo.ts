/**
 * The one place that wires a demo: store → (scheduler) → solve → frame → views, the URL, the clock, the toolbar
 * and the embed API. Parameter changes go through the frame scheduler (at most one recompute per frame, the
 * latest value winning); a time change only looks up. The page handle's reads flush a pending change first.
 */
import { defaults, type Params } from '../core/param.ts';
import { parseQuery } from '../core/query.ts';
import { applyLimits } from '../core/cross-key-limits.ts';
import { lockedChanges, withoutLocked } from '../core/locks.ts';
import { msg } from '../core/i18n/messages.ts';
import { unitsFromOptions, type DisplayUnits } from '../core/display-units.ts';
import { withDisplayOptions } from '../core/display-options.ts';
import { createStage } from '../scene/stage.ts';
import { controlsPanel, type ControlsPanel } from '../ui/controls-panel.ts';
import { notices as noticesArea } from '../ui/notices.ts';
import { readouts as readoutsView, type Readouts } from '../ui/readouts.ts';
import { STEPS_PER_RUN, transport as transportBar } from '../ui/transport.ts';
import { createClock } from './clock.ts';
import type { AnyView } from './demo-view.ts';
import { buildPlots } from './build-plots.ts';
import { energyViews } from './energy-view.ts';
import { buildPanels } from './build-panels.ts';
import { urlWriter } from './url-sync.ts';
import { installKeys } from './keys.ts';
import { toolbar } from './toolbar.ts';
import type { DisplaySettings } from './display-dialog.ts';
import { applyTheme, themeOf, type Theme } from './theme.ts';
import { teachingPanel } from './teaching-panel.ts';
import { describeState, liveDescription } from './scene-description.ts';
import { deferredDataTable } from './deferred-data-table.ts';
import { deferredTool } from './deferred.ts';
import { installDeferredEmbedApi } from './deferred-embed-api.ts';
import type { ShellContext } from './context.ts';
import { installCompactLayout } from './compact-layout.ts';
import { createStore } from './store.ts';
import { createFrameScheduler } from './frame-scheduler.ts';
import { recompute, redrawPlots, showFrame, type BoundViews, type Solved } from './view-bindings.ts';
import { reportedFrame, type DemoHandle } from './demo-handle.ts';
import { installDragHandles, type DragHost } from './drag-handles.ts';
import { installPlotScrub } from './plot-scrub.ts';
import { installDotScrub } from './dot-scrub.ts';
import { installPlotCrosshair } from './plot-crosshair.ts';
import { deferredKeptRuns } from './deferred-kept-runs.ts';
import { h } from '../dom/html.ts';

export type { DemoHandle } from './demo-handle.ts';

function need(id: string): HTMLElement {
  const el = document.getElementById(id);
  if (!el) throw new Error(`page is missing #${id}`);
  return el;
}

export function mountDemo(view: AnyView): DemoHandle {
  const { model } = view;
  const parsed = parseQuery(model, location.search);
  const store = createStore({ ...parsed.state, time: parsed.state.t ?? 0, playing: false });
  const root = document.documentElement;
  root.classList.toggle('embed', parsed.state.embed);
  root.classList.toggle('no-controls', parsed.state.hideControls);
  let theme: Theme = themeOf(parsed.state.options.theme);
  let units: DisplayUnits = unitsFromOptions(parsed.state.options);
  let grid = parsed.state.options.grid === '1';
  applyTheme(theme);
  root.classList.toggle('show-grid', grid);
  const notices = noticesArea(need('notices'));
  notices.set('url', parsed.notices);

  const params = (): Params => store.params();
  const scheduler = createFrameScheduler((patch) => applyParams({ ...params(), ...patch }));
  const request = (patch: Params): void => scheduler.request(patch);
  const setNow = (patch: Params): string[] => {
    let out: string[] = [];
    scheduler.request(patch, (n) => { out = n; });
    scheduler.flush();
    return out;
  };

  const controlsBox = need('controls');
  let panel!: ControlsPanel;
  const buildControls = (): void => {
    panel = controlsPanel(model.params, model.presets ?? [], (key, value) => request({ [key]: value }),
      (preset) => request(preset.params as Params), () => request(withoutLocked(store.get().lock, defaults(model.params))), units);
    controlsBox.replaceChildren(panel.el);
    panel.lock(store.get().lock);
  };
  buildControls();
  const stage = createStage(need('scene'), view.scene.width, view.scene.height, view.scene.label);
  const plots = [...buildPlots(need('plots'), view.plots), ...energyViews(need('plots'), model.channels)];
  // Kept runs: solved once here, redrawn with the plots, carried in the URL (`keep`).
  const keptBar = h('div', { class: 'kept-bar', role: 'group', 'aria-label': 'Kept runs' });
  need('plots').before(keptBar);
  const kept = deferredKeptRuns(model, keptBar, parsed.state.kept ?? [], () => store.params(), (runs) => {
    store.update({ kept: runs.length ? runs : undefined });
    redrawPlots(views, params(), solved);
    writeState();
  }, () => redrawPlots(views, params(), solved));
  const readoutsBox = need('readouts');
  let ro!: Readouts;
  const buildReadouts = (): void => { ro = readoutsView(model.derived, units); readoutsBox.replaceChildren(ro.el); };
  buildReadouts();
  const writeUrl = urlWriter(model);
  const describe = liveDescription(need('scene-description'));
  const bar = transportBar({
    togglePlay: () => { if (clock.playing()) clock.pause(); else clock.play(); showClock(); writeState(); },
    step: (dir) => { clock.pause(); showTime(solved.t + dir * solved.traj.tEnd / STEPS_PER_RUN); },
    seek: (nt) => { clock.pause(); showTime(nt); },
    setSpeed: (s) => clock.setSpeed(s),
    setLoop: (on) => clock.setLoop(on),
    reset: () => { clock.pause(); showTime(0); },
  });
  need('transport').append(bar.el);
  const views: BoundViews = {
    scene: view.scene.build(stage),
    plots,
    tables: plots.map(deferredDataTable),
    panels: buildPanels(view.panels ?? [], need('plots'), readoutsBox, {
      setParams: (p) => setNow(p as Params),
      params,
      setTime: (nt) => ctx.setTime(nt),
      play: (on) => ctx.play(on),
    }),
    readouts: () => ro,
    controls: () => panel,
    notices,
    units: () => units,
    ghosts: (p) => kept.ghosts(p),
    showClock: (t, tEnd) => bar.show(t, tEnd, clock.playing()),
    setRange: (tEnd) => bar.setRange(tEnd),
    setRate: (p, d) => bar.setRate(view.playbackRate?.(p, d) ?? 1),
    describe: (p, d) => describe(describeState(model, p, d)),
  };

  const clock = createClock({
    now: () => solved.t,
    end: () => solved.traj.tReached,
    rate: () => view.playbackRate?.(params(), solved.derived) ?? 1,
    advance: (nt) => showTime(nt),
    stopped: () => { showClock(); writeState(); },
  });
  const showClock = (): void => bar.show(solved.t, solved.traj.tEnd, clock.playing());

  function writeState(): void {
    const s = store.get();
    writeUrl({ ...s, t: clock.playing() ? null : solved.t });
  }

  function showTime(nt: number, force = false): void {
    const clamped = Math.min(Math.max(Number.isFinite(nt) ? nt : 0, 0), solved.traj.tReached);
    if (!force && clamped === solved.t) return;
    solved = { ...solved, t: clamped, frame: solved.traj.at(clamped) };
    store.update({ time: clamped });
    showFrame(views, params(), solved);
    if (!clock.playing()) writeState();
  }

  function applyParams(next: Params): string[] {
    const r = applyLimits(model, next, 'lenient');
    const broken = lockedChanges(store.get().lock, params(), r.params);
    if (broken.length) {
      // A locked key never changes from the page: the whole change is refused, and the controls show the state.
      const refused = [msg.lockedRefused(broken.join(', '))];
      notices.set('params', refused);
      panel.show(params());
      return refused;
    }
    notices.set('params', r.notices);
    store.update({ params: r.params });
    solved = recompute(model, views, r.params, solved.t);
    store.update({ time: solved.t });
    refreshTeaching(r.params);
    writeState();
    return r.notices;
  }

  let solved: Solved = recompute(model, views, params(), store.get().time);
  // Dragging a body or a plot's marker sets its key like a slider (the scheduler), showing t = 0 while it moves.
  const dragHost: DragHost = {
    params, locked: () => store.get().lock, units: () => units,
    pause: () => { const was = clock.playing(); clock.pause(); showClock(); return was; },
    set: (patch) => { if (solved.t !== 0) showTime(0); request(patch); },
    end: (changed, was) => {
      scheduler.flush();
      showTime(solved.t, true);
      if (changed ? !matchMedia('(prefers-reduced-motion: reduce)').matches : was) clock.play();
      showClock();
      writeState();
    },
  };
  // The page's plots and the panels' own (forced's log plot, duffing's phase portrait): markers, dots, time axes.
  const wired = [...plots, ...views.panels.flatMap((p) => p.plots ?? [])];
  const refreshers = [stage, ...wired].map((v) => {
    const svg = 'svg' in v ? v.svg : v.root.querySelector('svg');
    return svg && v.handles?.length ? installDragHandles(svg, v.handles, model.params, dragHost) : () => {};
  });
  const refreshHandles = (): void => { for (const r of refreshers) r(); };
  const scrubTo = (nt: number): void => { clock.pause(); showTime(nt); showClock(); };
  installPlotScrub(wired, scrubTo);
  installPlotCrosshair(plots);
  const refreshDots = installDotScrub(wired, { t: () => solved.t, tEnd: () => solved.traj.tReached, seek: scrubTo });
  store.subscribe((_, changed) => {
    if (changed.has('params')) refreshHandles();
    if (changed.has('params') || changed.has('time')) refreshDots();
  });
  if (parsed.state.t !== null && parsed.state.t > solved.traj.tReached) {
    notices.set('url', [...parsed.notices, msg.timeClamped(parsed.state.t, solved.traj.tReached)]);
  }
  const ctx: ShellContext = {
    model, stage, plots,
    page: () => { scheduler.flush(); return store.get(); },
    params: () => { scheduler.flush(); return params(); },
    storedParams: params,
    lock: () => store.get().lock,
    t: () => solved.t, frame: () => solved.frame, derived: () => solved.derived,
    traj: () => solved.traj, playing: () => clock.playing(),
    ghosts: () => kept.ghosts(params()),
    setParams: (p) => setNow(p),
    setTime: (nt) => { scheduler.flush(); clock.pause(); showTime(nt); },
    play: (on) => { scheduler.flush(); if (on) clock.play(); else clock.pause(); showClock(); },
    status: (msg) => { need('status').textContent = msg; },
    refresh: () => { buildControls(); buildReadouts(); solved = recompute(model, views, params(), solved.t); },
  };
  const display = deferredTool((t) => t.displayDialog(() => ({ theme, units, grid }), (s: DisplaySettings) => {
    theme = s.theme;
    units = s.units;
    grid = s.grid;
    applyTheme(theme);
    root.classList.toggle('show-grid', grid);
    store.update({ options: withDisplayOptions(store.get().options, s) });
    ctx.refresh();
    refreshHandles();
    writeState();
  }), ctx.status);
  toolbar(need('toolbar'), ctx, () => display((d) => d.open()));
  // "Set it up" sets the prompt's parameters, then rewinds to t = 0, pauses and brings the drawing into view:
  // "press the button, then play" works wherever the page was.
  const setUp = (p: Params): void => {
    setNow(p);
    clock.pause();
    showTime(0, true);
    showClock();
    need('scene').scrollIntoView({ block: 'nearest', behavior: matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth' });
  };
  const refreshTeaching = teachingPanel(need('teaching'), model, setUp, model.text?.instructor ?? null, store.get().lock);
  refreshTeaching(params());

  installCompactLayout(store.get().embed, () => requestAnimationFrame(() => redrawPlots(views, params(), solved)));
  installKeys(() => bar.el.querySelector<HTMLButtonElement>('[data-action="play"]')!.click());
  new ResizeObserver(() => redrawPlots(views, params(), solved)).observe(need('plots'));
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => redrawPlots(views, params(), solved));
  installDeferredEmbedApi(ctx, scheduler);
  const reduced = matchMedia('(prefers-reduced-motion: reduce)').matches;
  if (parsed.state.t === null && !reduced && parsed.state.options.play !== '0') { clock.play(); showClock(); }

  return {
    state: () => {
      scheduler.flush();
      return { params: params(), t: solved.t, playing: clock.playing(), derived: solved.derived, frame: reportedFrame(solved.frame), truncated: solved.traj.truncated };
    },
    setParams: ctx.setParams,
    setTime: ctx.setTime,
    play: ctx.play,
  };
}
