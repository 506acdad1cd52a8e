/**
 * Parameter descriptors: the single source for sliders, typed entry, URL keys, CLI keys and CSV headers.
 * Keys, units and ranges come from ../shared/spec/demos.md and are never renamed once published.
 */
import { clip } from './clip.ts';

/** A bound of a valid range; `open` excludes the bound itself, e.g. (0, 1e6]. */
export interface Bound {
  value: number;
  open?: boolean;
}

export interface NumberParam<K extends string = string> {
  kind: 'number';
  key: K;
  /** Plain-text label, e.g. "Mass". */
  label: string;
  /** Symbol shown beside the label, plain Unicode, e.g. "m", "ζ", "θ₀". */
  symbol: string;
  /** SI unit as printed, e.g. "kg", "N/m", "" for dimensionless. */
  unit: string;
  /** The comfortable teaching range of the slider. */
  slider: [number, number];
  /** The wider range accepted from typed entry, URL, CLI and the embed API. */
  min: Bound;
  max: Bound;
  default: number;
  /** Slider step (linear scale); log sliders step in ratio. */
  step?: number;
  scale?: 'linear' | 'log';
  integer?: boolean;
  /** One-line help text for the control. */
  help?: string;
  /**
   * A cross-key limit: this value may not exceed the value of another key (a ≤ L, me ≤ m, j ≤ N). The spec's
   * rule (near its top): `clamp: 'always'` clamps everywhere with a notice (j, r ≤ N); otherwise the CLI and the
   * embed API refuse a value over the limit, and a URL, typed entry or a change of the other key clamps it.
   */
  atMost?: {
    key: string;
    clamp?: 'always';
    /** The limit holds only when these word parameters have these values (me ≤ m for `excitation=unbalance`). */
    when?: Readonly<Record<string, string>>;
  };
}

export interface WordParam<K extends string = string, W extends string = string> {
  kind: 'word';
  key: K;
  label: string;
  symbol?: string;
  words: readonly W[];
  /** Display names of the words, e.g. { 'half-sine': 'Half sine' }. */
  wordLabels?: Readonly<Partial<Record<W, string>>>;
  default: W;
  help?: string;
}

export type ParamDesc = NumberParam | WordParam;
export type ParamValue = number | string;
/** Parameters of some demo, keys erased (the shell, the URL codec and the CLI see every demo this way). */
export type Params = Record<string, ParamValue>;

/** The value type a descriptor describes: its words for a word parameter, else a number. */
export type ValueOf<D> = D extends WordParam<string, infer W> ? W : number;

/** The typed parameters of a descriptor list: `{ m: number; shape: 'rect' | 'ramp'; … }`. */
export type ParamsOf<L extends readonly ParamDesc[]> = { [D in L[number] as D['key']]: ValueOf<D> };

export function defaults<L extends readonly ParamDesc[]>(descs: L): ParamsOf<L> {
  const p: Params = {};
  for (const d of descs) p[d.key] = d.default;
  return p as ParamsOf<L>;
}

export function formatBound(d: NumberParam): string {
  const lo = `${d.min.open ? '(' : '['}${fmtNum(d.min.value)}`;
  const hi = `${fmtNum(d.max.value)}${d.max.open ? ')' : ']'}`;
  return `${lo}, ${hi}`;
}

/** The valid range in words, for messages: "k must be a number in (0, 1e9] N/m". */
export function describeRange(d: ParamDesc): string {
  if (d.kind === 'word') return `one of ${d.words.join(', ')}`;
  const unit = d.unit ? ` ${d.unit}` : '';
  return `${d.integer ? 'an integer' : 'a number'} in ${formatBound(d)}${unit}`;
}

export function fmtNum(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-3) {
    const [m, e] = x.toExponential().split('e');
    return `${String(Number(Number(m).toPrecision(6)))}e${e.replace('+', '')}`;
  }
  return String(Number(x.toPrecision(8)));
}

export function inRange(d: NumberParam, x: number): boolean {
  if (!Number.isFinite(x)) return false;
  if (d.integer && !Number.isInteger(x)) return false;
  const okLo = d.min.open ? x > d.min.value : x >= d.min.value;
  const okHi = d.max.open ? x < d.max.value : x <= d.max.value;
  return okLo && okHi;
}

export type Checked = { ok: true; value: ParamValue } | { ok: false; message: string };

/**
 * Parse and validate one raw value (from a URL, the CLI, a text field or postMessage).
 * Accepts a decimal comma ("0,05") and the constant "pi" forms used in the spec (π/4, pi/4).
 */
export function checkValue(d: ParamDesc, raw: unknown): Checked {
  if (d.kind === 'word') {
    const s = typeof raw === 'string' ? raw.trim() : '';
    if (d.words.includes(s)) return { ok: true, value: s };
    return { ok: false, message: `${d.key}: "${clip(String(raw))}" is not allowed; use ${describeRange(d)}` };
  }
  const text = String(raw);
  if (typeof raw !== 'number' && isAmbiguousNumber(text)) {
    return { ok: false, message: `${d.key}: "${clip(text)}" is ambiguous (a thousands separator or a decimal comma?); write it without the comma, e.g. 1000 or 1.5; ${d.key} must be ${describeRange(d)}` };
  }
  const x = typeof raw === 'number' ? raw : parseNumber(text);
  if (x === null || (typeof raw === 'number' && !Number.isFinite(raw))) {
    return { ok: false, message: `${d.key}: "${clip(text)}" is not a number; ${d.key} must be ${describeRange(d)}` };
  }
  if (!inRange(d, x)) {
    const why = d.integer && !Number.isInteger(x) ? 'is not a whole number' : 'is outside the valid range';
    return { ok: false, message: `${d.key}: "${clip(text)}" ${why}; ${d.key} must be ${describeRange(d)}` };
  }
  return { ok: true, value: x };
}

/**
 * "1,000" could be a thousand (a thousands separator) or one (a decimal comma): refused rather than guessed.
 * A comma with exactly three digits after it and one to three non-zero-led digits before it is ambiguous;
 * "0,005" and "2,5" are decimal commas.
 */
export function isAmbiguousNumber(s: string): boolean {
  return /^\s*[+-]?[1-9]\d{0,2}(,\d{3})+\s*$/.test(s);
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** A strict number parser: no hex, no "Infinity", no trailing junk; "pi", "2pi", "pi/4", "3π/4" allowed. */
export function parseNumber(s: string): number | null {
  const t = s.trim().replace(/π/g, 'pi').replace(/\s+/g, '');
  if (t.length === 0 || t.length > 64) return null;
  const pi = /^([+-]?)(\d*\.?\d*)\*?pi(?:\/(\d+\.?\d*))?$/i.exec(t);
  if (pi) {
    const k = pi[2] === '' ? 1 : Number(pi[2]);
    const div = pi[3] === undefined ? 1 : Number(pi[3]);
    const v = (pi[1] === '-' ? -1 : 1) * k * Math.PI / div;
    return Number.isFinite(v) ? v : null;
  }
  const dot = /^[+-]?\d+,\d+(e[+-]?\d+)?$/i.test(t) ? t.replace(',', '.') : t;
  if (!NUMBER.test(dot)) return null;
  const v = Number(dot);
  return Number.isFinite(v) ? v : null;
}

