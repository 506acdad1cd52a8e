// @vitest-environment jsdom
/** The clock says when it is not real time, with the true factor at the chosen speed (issue 17). */
import { describe, expect, it } from 'vitest';
import { rateText, transport } from './transport.ts';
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
