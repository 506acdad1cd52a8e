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

export interface NumberParam {
  kind: 'number';
  key: string;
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
}

export interface WordParam {
  kind: 'word';
  key: string;
  label: string;
  symbol?: string;
  words: readonly string[];
  /** Display names of the words, e.g. { 'half-sine': 'Half sine' }. */
  wordLabels?: Readonly<Record<string, string>>;
  default: string;
  help?: string;
}

export type ParamDesc = NumberParam | WordParam;
export type ParamValue = number | string;
export type Params = Record<string, ParamValue>;

export function defaults(descs: readonly ParamDesc[]): Params {
  const p: Params = {};
  for (const d of descs) p[d.key] = d.default;
  return p;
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
  const x = typeof raw === 'number' ? raw : parseNumber(String(raw));
  if (x === null || !inRange(d, x)) {
    return { ok: false, message: `${d.key}: "${clip(String(raw))}" is outside the valid range; ${d.key} must be ${describeRange(d)}` };
  }
  return { ok: true, value: x };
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

