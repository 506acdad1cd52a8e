/**
 * The plots' linear and log scales: a number in the domain to a pixel, with the ticks, tick labels and `nice`
 * that our axis (axis.ts) asks of a scale. Ours, not d3-scale's: a numeric scale is all the plots need, and d3-scale brings
 * d3-interpolate, d3-color, d3-format and d3-array with it for colour and date ranges (about 10 KB of the
 * 40 KB a page may ship). The tick rule is the usual 1–2–5 one: the step is 1, 2 or 5 × 10ⁿ, chosen so that
 * about `count` ticks fall in the domain, and tick values are computed as integers over a power of ten so that
 * they print exactly ("0.3", not "0.30000000000000004").
 */

export interface Scale {
  (v: number): number;
  readonly kind: 'linear' | 'log';
  domain(): [number, number];
  domain(d: readonly [number, number]): Scale;
  range(): [number, number];
  range(r: readonly [number, number]): Scale;
  invert(px: number): number;
  ticks(count?: number): number[];
  tickFormat(count?: number, spec?: string): (v: number) => string;
  nice(count?: number): Scale;
  copy(): Scale;
}

const E10 = Math.sqrt(50), E5 = Math.sqrt(10), E2 = Math.sqrt(2);

/**
 * The tick step for about `count` ticks on [a, b]: as [i0, i1, inc] where the ticks are i/−inc (inc < 0, a step
 * below 1: −inc is the number of steps per unit) or i·inc (inc > 0), for i from i0 to i1.
 */
export function tickSteps(a: number, b: number, count: number): [number, number, number] {
  const step = (b - a) / Math.max(0, count);
  const power = Math.floor(Math.log10(step));
  const err = step / 10 ** power;
  const factor = err >= E10 ? 10 : err >= E5 ? 5 : err >= E2 ? 2 : 1;
  let i0: number, i1: number, inc: number;
  if (power < 0) {
    inc = 10 ** -power / factor;
    i0 = Math.round(a * inc); i1 = Math.round(b * inc);
    if (i0 / inc < a) i0++;
    if (i1 / inc > b) i1--;
    inc = -inc;
  } else {
    inc = 10 ** power * factor;
    i0 = Math.round(a / inc); i1 = Math.round(b / inc);
    if (i0 * inc < a) i0++;
    if (i1 * inc > b) i1--;
  }
  if (i1 < i0 && count >= 0.5 && count < 2) return tickSteps(a, b, count * 2);
  return [i0, i1, inc];
}

/** Ticks of a linear domain (either order), ascending in the domain's direction. */
export function linearTicks(d0: number, d1: number, count = 10): number[] {
  if (!(count > 0) || !Number.isFinite(d0) || !Number.isFinite(d1)) return [];
  if (d0 === d1) return [d0];
  const rev = d1 < d0, a = rev ? d1 : d0, b = rev ? d0 : d1;
  const [i0, i1, inc] = tickSteps(a, b, count);
  if (!(i1 >= i0) || !Number.isFinite(inc) || inc === 0) return [];
  const out: number[] = [];
  for (let i = i0; i <= i1; i++) {
    const v = inc < 0 ? i / -inc : i * inc;
    out.push(v === 0 ? 0 : v); // no −0 tick
  }
  return rev ? out.reverse() : out;
}

/** d3's "−" (U+2212) for negatives, no sign on a value that rounds to zero, thousands grouped with commas. */
export function signed(text: string, group = true): string {
  const neg = text.startsWith('-');
  const body = neg ? text.slice(1) : text;
  if (neg && /^[0.]+$/.test(body)) return body;
  const [int, frac] = body.split('.');
  const grouped = !group || /e/i.test(int) ? int : int.replace(/\B(?=(\d{3})+$)/g, ',');
  return (neg ? '−' : '') + grouped + (frac !== undefined ? `.${frac}` : '');
}

/** Shortest general form to six significant digits ("~g"): 0.0001, 250, 1e-7, 1e+6. */
export function shortG(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  const p = Number(v.toPrecision(6));
  if (a >= 1e-6 && a < 1e6) return signed(String(p), false);
  const [m, e] = p.toExponential().split('e');
  return signed(`${m}e${e}`, false);
}

function linearStep(d: [number, number], count: number): number {
  const a = Math.min(d[0], d[1]), b = Math.max(d[0], d[1]);
  const [, , inc] = tickSteps(a, b, count);
  return inc < 0 ? 1 / -inc : inc;
}

function build(kind: 'linear' | 'log', dom: [number, number], ran: [number, number]): Scale {
  const fwd = kind === 'log' ? Math.log10 : (v: number) => v;
  const back = kind === 'log' ? (u: number) => 10 ** u : (u: number) => u;
  let u0 = 0, k = 0;
  const rescale = (): void => {
    u0 = fwd(dom[0]);
    const du = fwd(dom[1]) - u0;
    k = du === 0 ? 0 : (ran[1] - ran[0]) / du;
  };
  const s = ((v: number) => (k === 0 ? (ran[0] + ran[1]) / 2 : ran[0] + (fwd(v) - u0) * k)) as Scale;
  Object.defineProperty(s, 'kind', { value: kind });
  s.domain = ((d?: readonly [number, number]) => {
    if (d === undefined) return [dom[0], dom[1]];
    dom = [d[0], d[1]]; rescale();
    return s;
  }) as Scale['domain'];
  s.range = ((r?: readonly [number, number]) => {
    if (r === undefined) return [ran[0], ran[1]];
    ran = [r[0], r[1]]; rescale();
    return s;
  }) as Scale['range'];
  s.invert = (px) => back(k === 0 ? u0 : u0 + (px - ran[0]) / k);
  s.ticks = (count = 10) => (kind === 'log' ? logTicks(dom, count) : linearTicks(dom[0], dom[1], count));
  s.tickFormat = (count = 10, spec) => {
    if (kind === 'log' || spec === '~g') return logLabel(kind === 'log' ? s.ticks(count).length : 0, count);
    const step = linearStep(dom, count);
    const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    // Fixed decimals while they read well; beyond (steps under 1e-12, values from 1e15) "~g": 1.5e-250, 2e+20.
    if (digits > 12 || Math.max(Math.abs(dom[0]), Math.abs(dom[1])) >= 1e15) return shortG;
    return (v) => signed(v.toFixed(digits));
  };
  s.nice = (count = 10) => {
    if (kind === 'log') {
      dom = [10 ** Math.floor(Math.log10(dom[0])), 10 ** Math.ceil(Math.log10(dom[1]))];
    } else niceLinear(dom, count);
    rescale();
    return s;
  };
  s.copy = () => build(kind, [dom[0], dom[1]], [ran[0], ran[1]]);
  rescale();
  return s;
}

/** Widen a linear domain (in place) to whole tick steps, as d3's `nice` does (at most ten refinements). */
function niceLinear(dom: [number, number], count: number): void {
  const rev = dom[1] < dom[0];
  let a = rev ? dom[1] : dom[0], b = rev ? dom[0] : dom[1];
  if (!(b > a) || !Number.isFinite(a) || !Number.isFinite(b)) return;
  let prev: number | undefined;
  for (let n = 0; n < 10; n++) {
    const [, , inc] = tickSteps(a, b, count);
    if (inc === prev || !Number.isFinite(inc) || inc === 0) break;
    if (inc > 0) { a = Math.floor(a / inc) * inc; b = Math.ceil(b / inc) * inc; }
    else { a = Math.ceil(a * inc) / inc; b = Math.floor(b * inc) / inc; }
    prev = inc;
  }
  if (rev) { dom[0] = b; dom[1] = a; } else { dom[0] = a; dom[1] = b; }
}

/** Ticks of a log domain: 1…9 × 10ⁿ when few decades are shown, else every decade (or every few). */
export function logTicks(dom: [number, number], count: number): number[] {
  const lo = Math.min(dom[0], dom[1]), hi = Math.max(dom[0], dom[1]);
  if (!(lo > 0) || !Number.isFinite(hi)) return [];
  const i = Math.floor(Math.log10(lo)), j = Math.ceil(Math.log10(hi));
  const out: number[] = [];
  if (j - i < count) {
    for (let e = i; e <= j; e++) for (let m = 1; m < 10; m++) {
      const v = e < 0 ? m / 10 ** -e : m * 10 ** e;
      if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) out.push(v);
    }
  } else {
    const every = Math.ceil((j - i) / Math.max(1, count));
    for (let e = Math.ceil(i / every) * every; e <= j; e += every) {
      const v = e < 0 ? 1 / 10 ** -e : 10 ** e;
      if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) out.push(v);
    }
  }
  // Less than a decade shown: too few of those, so the linear rule's ticks instead.
  const ticks = out.length * 2 < count ? linearTicks(lo, hi, count) : out;
  return dom[1] < dom[0] ? ticks.reverse() : ticks;
}

/**
 * Log tick labels: every tick when there are few; with many (1…9 per decade) only the mantissas 1, 2 and 5
 * are labelled, the rest left blank so that the labels do not run into each other.
 */
function logLabel(nTicks: number, count: number): (v: number) => string {
  const sparse = nTicks > count * 2;
  return (v) => {
    if (!sparse) return shortG(v);
    const m = Math.round(v / 10 ** Math.floor(Math.log10(v) + 1e-12));
    return m === 1 || m === 2 || m === 5 ? shortG(v) : '';
  };
}

export function scaleLinear(): Scale { return build('linear', [0, 1], [0, 1]); }
export function scaleLog(): Scale { return build('log', [1, 10], [0, 1]); }
