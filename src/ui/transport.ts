/** The time controls: play/pause, step, speed (0.25×–4×), loop, and a draggable time slider with a readout. */
import { msg } from '../core/i18n/messages.ts';
import { formatValue } from '../core/format.ts';
import { h, uid } from '../dom/html.ts';
import { icon } from './icons.ts';

export interface TransportHandlers {
  togglePlay(): void;
  step(dir: 1 | -1): void;
  seek(t: number): void;
  setSpeed(s: number): void;
  setLoop(on: boolean): void;
  reset(): void;
}

export interface Transport {
  el: HTMLElement;
  show(t: number, tEnd: number, playing: boolean): void;
  setRange(tEnd: number): void;
  setSpeed(s: number): void;
  setLoop(on: boolean): void;
}

export const SPEEDS = [0.25, 0.5, 1, 2, 4] as const;
const SCRUB_STEPS = 2000;

export function transport(handlers: TransportHandlers): Transport {
  const id = uid('time');
  const play = h('button', { type: 'button', class: 'btn btn-play', 'aria-label': msg.play, 'data-action': 'play' }, icon('play'));
  const back = h('button', { type: 'button', class: 'btn', 'aria-label': msg.stepBack, 'data-action': 'step-back' }, icon('back'));
  const fwd = h('button', { type: 'button', class: 'btn', 'aria-label': msg.stepForward, 'data-action': 'step-forward' }, icon('forward'));
  const reset = h('button', { type: 'button', class: 'btn', 'aria-label': msg.backToZero, 'data-action': 'reset' }, icon('reset'));
  const speed = h('select', { class: 'speed', 'aria-label': msg.speed, 'data-action': 'speed' });
  for (const s of SPEEDS) speed.append(h('option', { value: String(s) }, `${s}×`));
  speed.value = '1';
  const loopId = uid('loop');
  const loop = h('input', { type: 'checkbox', id: loopId, 'data-action': 'loop' });
  loop.checked = true;
  const scrub = h('input', { type: 'range', id, min: 0, max: SCRUB_STEPS, step: 1, value: 0, class: 'scrubber', 'aria-label': msg.time, 'data-action': 'scrub' });
  const readout = h('output', { class: 'time-readout', for: id, 'aria-live': 'off' }, 't = 0 s');
  let tEnd = 1;
  play.addEventListener('click', () => handlers.togglePlay());
  back.addEventListener('click', () => handlers.step(-1));
  fwd.addEventListener('click', () => handlers.step(1));
  reset.addEventListener('click', () => handlers.reset());
  speed.addEventListener('change', () => handlers.setSpeed(Number(speed.value)));
  loop.addEventListener('change', () => handlers.setLoop(loop.checked));
  scrub.addEventListener('input', () => handlers.seek((Number(scrub.value) / SCRUB_STEPS) * tEnd));
  const el = h('div', { class: 'transport-bar', role: 'group', 'aria-label': msg.timeControls },
    h('div', { class: 'transport-buttons' }, reset, back, play, fwd),
    h('div', { class: 'transport-scrub' }, scrub, readout),
    h('div', { class: 'transport-options' },
      speed,
      h('label', { for: loopId, class: 'loop-label' }, loop, ` ${msg.loop}`)));
  return {
    el,
    show(t, end, playing) {
      tEnd = end;
      scrub.value = String(Math.round((t / (end || 1)) * SCRUB_STEPS));
      scrub.setAttribute('aria-valuetext', msg.timeOf(formatValue(t, 3), formatValue(end, 3)));
      readout.textContent = `t = ${formatTime(t, end)}`;
      if (play.dataset.state !== String(playing)) { play.replaceChildren(icon(playing ? 'pause' : 'play')); play.dataset.state = String(playing); }
      play.setAttribute('aria-label', playing ? msg.pause : msg.play);
      play.setAttribute('aria-pressed', String(playing));
    },
    setRange(end) { tEnd = end; },
    setSpeed(s) { speed.value = String(s); },
    setLoop(on) { loop.checked = on; },
  };
}

/** The scrubber time with the digits its duration needs: "1.23 s", "45.6 s", "1.21 ms" for a beam's period. */
export function formatTime(t: number, end: number): string {
  if (end < 0.1) return `${(t * 1000).toFixed(end < 0.01 ? 3 : 2)} ms`;
  return `${t.toFixed(t < 10 ? 2 : 1)} s`;
}
