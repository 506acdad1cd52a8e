/**
 * The shell's half of the scene's draggable bodies (src/scene/drag-handle.ts): pointer (mouse, pen, touch with
 * capture), keyboard (the ARIA slider pattern) and the value beside the pointer. A drag or a key sets the key
 * through the host's `set` (the frame scheduler, as a slider does: URL, locks, limits and reconcile apply),
 * snapped to the slider step and held inside the valid range. A locked key's body says so and does not move.
 */
import type { NumberParam, ParamDesc, Params } from '../core/param.ts';
import { formatValue } from '../core/format.ts';
import { msg } from '../core/i18n/messages.ts';
import { unitView, type DisplayUnits } from '../core/display-units.ts';
import { svgEl } from '../dom/svg.ts';
import type { DragHandle, Point } from '../scene/drag-handle.ts';
import { snapValue, stepValue } from '../ui/slider-snap.ts';
import { symbolParts, symbolText } from '../ui/symbol.ts';

export interface DragHost {
  params(): Params;
  locked(): readonly string[];
  units(): DisplayUnits;
  /** Stop the clock; returns whether it was playing. */
  pause(): boolean;
  /** Set keys live (shows t = 0: the drawing is the start being set). */
  set(patch: Params): void;
  /** The gesture is over: play from t = 0 when it changed something, else go on as before. */
  end(changed: boolean, wasPlaying: boolean): void;
}

export const KEY_STEPS: Readonly<Record<string, number>> = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 };

const SUBSCRIPT = '₀₁₂₃₄₅₆₇₈₉';

/** The symbol beside the pointer: a digit subscript as Unicode ("x_0" → "x₀"), other subscripts plain. */
function tipSymbol(sym: string): string {
  const { base, sub, after } = symbolParts(sym);
  return /^\d+$/.test(sub) ? `${base}${[...sub].map((c) => SUBSCRIPT[Number(c)]).join('')}${after}` : symbolText(sym);
}

/** The value as the page shows it, "62 mm" in the display units, with a true minus sign. */
function valueText(d: NumberParam, v: number, du: DisplayUnits): string {
  const uv = unitView(d.key, d.unit, du);
  return `${formatValue(v * uv.factor).replace('-', '−')}${uv.unit ? ` ${uv.unit}` : ''}`;
}

function svgPoint(svg: SVGSVGElement, e: PointerEvent): Point {
  const m = svg.getScreenCTM();
  if (!m) return { x: Number.NaN, y: Number.NaN };
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return { x: p.x, y: p.y };
}

/** The floating value beside the pointer (one per page; hidden between drags). */
interface Tip { show(text: string, x: number, y: number): void; hide(): void }

function valueTip(): Tip {
  const el = document.createElement('output');
  el.className = 'drag-value';
  el.setAttribute('aria-hidden', 'true');
  el.hidden = true;
  document.body.append(el);
  return {
    show(text, x, y) {
      el.textContent = text;
      el.hidden = false;
      const left = x + 18 + el.offsetWidth > innerWidth ? x - 18 - el.offsetWidth : x + 18;
      el.style.left = `${Math.max(0, left)}px`;
      el.style.top = `${Math.max(0, y - 40)}px`;
    },
    hide() { el.hidden = true; },
  };
}

let tip: Tip | null = null;

export function installDragHandles(svg: SVGSVGElement, handles: readonly DragHandle[], descs: readonly ParamDesc[], host: DragHost): () => void {
  tip ??= valueTip();
  const shownTip = tip;
  const refreshers = handles.map((h) => wire(svg, h, descs.find((d): d is NumberParam => d.kind === 'number' && d.key === h.key), host, shownTip));
  if (handles.some((h) => h.key)) svg.setAttribute('role', 'group');
  const refresh = (): void => { for (const r of refreshers) r(); };
  refresh();
  return refresh;
}

function titleOf(el: SVGGraphicsElement): SVGTitleElement {
  return el.querySelector(':scope > title') ?? svgEl('title', {}, el);
}

/** What the pointer and key handlers of one body share. */
interface Body {
  h: DragHandle;
  d: NumberParam;
  sym: string;
  host: DragHost;
  locked(): boolean;
  current(): number;
  put(v: number): void;
}

function wire(svg: SVGSVGElement, h: DragHandle, d: NumberParam | undefined, host: DragHost, tip: Tip): () => void {
  const { el } = h;
  if (!d || !h.grab) {
    el.classList.add('drag-none');
    titleOf(el).textContent = h.why ?? '';
    return () => {};
  }
  const sym = symbolText(d.symbol) || d.key;
  const attrs = { 'data-key': d.key, tabindex: '0', role: 'slider', 'aria-label': msg.dragName(h.name, d.label.toLowerCase(), sym), 'aria-valuemin': String(d.min.value), 'aria-valuemax': String(d.max.value) };
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  const title = titleOf(el);
  const b: Body = {
    h, d, sym, host,
    // Locked: its key, or a key set with it that would change (the chain's init or j).
    locked: () => {
      const locks = host.locked(), p = host.params();
      return locks.includes(d.key) || Object.entries(h.also ?? {}).some(([k, v]) => locks.includes(k) && p[k] !== v);
    },
    current: () => { const p = host.params(); return h.value ? h.value(p) : Number(p[d.key]); },
    put: (v) => host.set({ ...h.also, [d.key]: v }),
  };
  wirePointer(svg, b, tip);
  wireKeys(b);
  return () => {
    const v = b.current();
    const lock = b.locked();
    el.setAttribute('aria-valuenow', String(v));
    el.setAttribute('aria-valuetext', valueText(d, v, host.units()));
    el.classList.toggle('locked', lock);
    if (lock) el.setAttribute('aria-disabled', 'true');
    else el.removeAttribute('aria-disabled');
    title.textContent = lock ? msg.dragLocked(sym) : `${msg.dragHint(sym)}${h.note ? ` ${h.note}` : ''}`;
  };
}

function wirePointer(svg: SVGSVGElement, b: Body, tip: Tip): void {
  const { h, d, host } = b;
  const el = h.el;
  let map: ((pt: Point) => number) | null = null;
  let pointer = -1, moved = false, was = false;
  const shown = tipSymbol(d.symbol) || d.key;
  const say = (v: number, e: PointerEvent): void => tip.show(`${shown} = ${valueText(d, v, host.units())}`, e.clientX, e.clientY);
  el.addEventListener('pointerdown', (e) => {
    if (b.locked() || (e.pointerType === 'mouse' && e.button !== 0) || map) return;
    e.preventDefault();
    el.setPointerCapture(e.pointerId);
    pointer = e.pointerId;
    was = host.pause();
    moved = false;
    map = h.grab!(svgPoint(svg, e));
    el.classList.add('dragging');
    say(b.current(), e);
  });
  el.addEventListener('pointermove', (e) => {
    if (!map || e.pointerId !== pointer) return;
    const v = snapValue(d, map(svgPoint(svg, e)));
    if (v !== null && (!moved || v !== b.current())) { b.put(v); moved = true; }
    say(v ?? b.current(), e);
  });
  const stop = (e: PointerEvent): void => {
    if (!map || e.pointerId !== pointer) return;
    map = null;
    pointer = -1;
    el.classList.remove('dragging');
    tip.hide();
    h.release?.();
    host.end(moved, was);
  };
  el.addEventListener('pointerup', stop);
  el.addEventListener('pointercancel', stop);
  el.addEventListener('lostpointercapture', stop);
  // A touch on the body never scrolls the page (touch-action: none in CSS, and this where SVG ignores it).
  el.addEventListener('touchstart', (e) => { if (!b.locked()) e.preventDefault(); }, { passive: false });
}

function wireKeys(b: Body): void {
  const { h, d, host } = b;
  let keyed = false, was = false;
  h.el.addEventListener('keydown', (e) => {
    const n = KEY_STEPS[e.key] ?? 0;
    const edge = e.key === 'Home' ? d.slider[0] : e.key === 'End' ? d.slider[1] : null;
    if ((!n && edge === null) || b.locked()) return;
    e.preventDefault();
    const v = edge !== null ? snapValue(d, edge) : stepValue(d, b.current(), e.shiftKey ? 10 * n : n);
    if (v === null) return;
    if (!keyed) was = host.pause();
    keyed = true;
    b.put(v);
  });
  h.el.addEventListener('keyup', (e) => {
    if (!keyed || !(e.key in KEY_STEPS || e.key === 'Home' || e.key === 'End')) return;
    keyed = false;
    host.end(true, was);
  });
}
