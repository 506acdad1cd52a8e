// @vitest-environment jsdom
/** The clock says when it is not real time, with the true factor at the chosen speed (issue 17). */
import { describe, expect, it } from 'vitest';
import { formatTime, rateText, STEPS_PER_RUN, transport } from './transport.ts';
import coupledView from '../demos/coupled-pendulums/view.ts';
import beamView from '../demos/beam/view.ts';
import { defaults } from '../core/param.ts';

const noop = { togglePlay() {}, step() {}, seek() {}, setSpeed() {}, setLoop() {}, reset() {} };

describe('transport: the clock label', () => {
  it('rateText: nothing in real time, else the factor faster or slower than real', () => {
    expect(rateText(1)).toBe('');
    expect(rateText(1, 2)).toBe('');
    expect(rateText(2)).toBe('time runs 2× faster than real');
    expect(rateText(4, 0.5)).toBe('time runs 2× faster than real');
    expect(rateText(1 / 12)).toBe('time runs 12× slower than real');
    expect(rateText(1 / 310, 4)).toBe('time runs 77.5× slower than real');
    expect(rateText(2, 0.5)).toBe('at 0.5× time runs as fast as real');
  });

  it('is hidden at rate 1 and shown beside the readout otherwise, following the speed menu', () => {
    const bar = transport(noop);
    document.body.append(bar.el);
    const note = bar.el.querySelector<HTMLElement>('[data-rate]')!;
    expect(note.hidden).toBe(true);
    bar.setRate(4);
    expect(note.hidden).toBe(false);
    expect(note.textContent).toBe('time runs 4× faster than real');
    const speed = bar.el.querySelector<HTMLSelectElement>('select.speed')!;
    speed.value = '2';
    speed.dispatchEvent(new Event('change'));
    expect(note.textContent).toBe('time runs 8× faster than real');
    bar.setSpeed(1);
    expect(note.textContent).toBe('time runs 4× faster than real');
    bar.setRate(1);
    expect(note.hidden).toBe(true);
    // It sits next to the time readout.
    expect(note.previousElementSibling?.querySelector('.time-readout')).not.toBeNull();
  });

  it('the coupled pendulums\' clock is not real time at their defaults, and the label gives its factor', () => {
    const p = defaults(coupledView.model.params);
    const rate = coupledView.playbackRate!(p, coupledView.model.derive(p));
    expect(rate).toBe(2);
    expect(rateText(rate)).toBe('time runs 2× faster than real');
  });

  it('the beam\'s label agrees with its caption\'s slowdown', () => {
    const p = defaults(beamView.model.params);
    const rate = beamView.playbackRate!(p, beamView.model.derive(p));
    expect(rate).toBeLessThan(1);
    expect(rateText(rate)).toMatch(/^time runs \d+(\.\d+)?× slower than real$/);
  });
});

describe('transport: the time readout', () => {
  it('shows every step (tEnd/400): 0.0125 s on a 5 s run reads 0.013 s, not 0.01 s', () => {
    expect(formatTime(0.0125, 5)).toBe('0.013 s');
    expect(formatTime(0.025, 5)).toBe('0.025 s');
    expect(formatTime(0, 10)).toBe('0.000 s');
    expect(formatTime(40, 80)).toBe('40.00 s');
    expect(formatTime(2.5, 1000)).toBe('2.5 s');
    // A beam's run of three periods (0.37 s) in ms, a kilohertz mode's in µs.
    expect(formatTime(0.01227, 0.368)).toBe('12.27 ms');
    expect(formatTime(1e-4, 3e-4)).toBe('100.00 µs');
  });

  it('consecutive steps always read differently, at any duration', () => {
    for (const end of [3e-5, 4e-4, 0.05, 0.368, 1, 5, 7.3, 30, 80, 200, 1000]) {
      const texts = Array.from({ length: STEPS_PER_RUN + 1 }, (_, i) => formatTime((i * end) / STEPS_PER_RUN, end));
      expect(new Set(texts).size, `end ${end}`).toBe(texts.length);
    }
  });
});
