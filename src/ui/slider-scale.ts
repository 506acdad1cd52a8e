/** Map between a parameter value and a slider position (linear, or logarithmic for wide ranges). */
import type { NumberParam } from '../core/param.ts';

export const LOG_STEPS = 1000;

export interface SliderScale {
  min: number;
  max: number;
  step: number | 'any';
  toPos(v: number): number;
  fromPos(pos: number): number;
}

export function sliderScale(d: NumberParam): SliderScale {
  const [a, b] = d.slider;
  if (d.scale === 'log' && a > 0 && b > a) {
    const la = Math.log10(a), lb = Math.log10(b);
    return {
      min: 0, max: LOG_STEPS, step: 1,
      toPos: (v) => Math.round(((Math.log10(Math.min(Math.max(v, a), b)) - la) / (lb - la)) * LOG_STEPS),
      fromPos: (p) => roundSig(10 ** (la + (p / LOG_STEPS) * (lb - la)), 3),
    };
  }
  const step = d.integer ? 1 : d.step ?? niceStep((b - a) / 200);
  return {
    min: a, max: b, step,
    toPos: (v) => Math.min(Math.max(v, a), b),
    fromPos: (p) => (d.integer ? Math.round(p) : roundTo(p, step)),
  };
}

function niceStep(x: number): number {
  const e = 10 ** Math.floor(Math.log10(x));
  const m = x / e;
  return (m < 2 ? 1 : m < 5 ? 2 : 5) * e;
}

function roundTo(v: number, step: number): number {
  const digits = Math.max(0, -Math.floor(Math.log10(step)) + 1);
  return Number(v.toFixed(Math.min(digits, 12)));
}

function roundSig(v: number, s: number): number {
  return Number(v.toPrecision(s));
}
