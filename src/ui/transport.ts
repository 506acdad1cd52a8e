/**
 * The time controls: play/pause, step, speed (0.25×–4×), loop, and a draggable time slider with a readout. A page
 * whose clock is not real time (its view's playbackRate ≠ 1) says so beside the readout, with the true factor at
 * the chosen speed: "time runs 4× faster than real".
 */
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
  /** Simulated seconds per wall second at 1× (the view's playbackRate): labels the clock when it is not 1. */
  setRate(rate: number): void;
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
  const rateNote = h('span', { class: 'time-rate', 'data-rate': '', hidden: true });
  let tEnd = 1;
  let rate = 1;
  const showRate = (): void => {
    const text = rateText(rate, Number(speed.value));
    if (rateNote.textContent !== text) rateNote.textContent = text;
    rateNote.hidden = text === '';
  };
  play.addEventListener('click', () => handlers.togglePlay());
  back.addEventListener('click', () => handlers.step(-1));
  fwd.addEventListener('click', () => handlers.step(1));
  reset.addEventListener('click', () => handlers.reset());
  speed.addEventListener('change', () => { showRate(); handlers.setSpeed(Number(speed.value)); });
  loop.addEventListener('change', () => handlers.setLoop(loop.checked));
  scrub.addEventListener('input', () => handlers.seek((Number(scrub.value) / SCRUB_STEPS) * tEnd));
  const el = h('div', { class: 'transport-bar', role: 'group', 'aria-label': msg.timeControls },
    h('div', { class: 'transport-buttons' }, reset, back, play, fwd),
    h('div', { class: 'transport-scrub' }, scrub, readout),
    rateNote,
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
    setSpeed(s) { speed.value = String(s); showRate(); },
    setLoop(on) { loop.checked = on; },
    setRate(r) { rate = Number.isFinite(r) && r > 0 ? r : 1; showRate(); },
  };
}

/**
 * The clock's label for a page that is not in real time ("" when it is, at 1×): the factor between the
 * animation and true time at the chosen speed, "time runs 4× faster than real", "time runs 310× slower than real".
 * At 1× a page in real time needs none (the menu says the factor); a page that is not keeps its label at every speed.
 */
export function rateText(rate: number, speed = 1): string {
  if (Math.abs(rate - 1) < 1e-9) return '';
  const f = rate * speed;
  if (Math.abs(f - 1) < 1e-9) return `at ${formatValue(speed, 3)}× time runs as fast as real`;
  return f > 1 ? `time runs ${formatValue(f, 3)}× faster than real` : `time runs ${formatValue(1 / f, 3)}× slower than real`;
}

/**
 * Steps per run of the step buttons: the shell steps by tEnd/STEPS_PER_RUN (src/shell/mount-demo.ts), and the
 * readout shows enough digits for one step to be seen.
 */
export const STEPS_PER_RUN = 400;

/**
 * The scrubber time in the unit its duration needs (s, ms below 1 s, µs below 1 ms) with one digit more than
 * the step (tEnd/400) needs, so every step shows and reads evenly: "0.013 s" after one step of a 5 s run
 * (0.0125 s), "12.27 ms" for a beam's 0.37 s, "2.5 s" for 1000 s.
 */
export function formatTime(t: number, end: number): string {
  if (!(end > 0) || !Number.isFinite(end)) return `${t.toFixed(2)} s`;
  const [unit, f] = end < 1e-3 ? ['µs', 1e6] : end < 1 ? ['ms', 1e3] : ['s', 1];
  const step = (end * f) / STEPS_PER_RUN;
  const digits = Math.min(6, Math.max(0, Math.ceil(-Math.log10(step) - 1e-9)) + 1);
  return `${(t * f).toFixed(digits)} ${unit}`;
}
