/**
 * URL state: every parameter and the scrubber time `t` live in the query string, so a link is the share and
 * embed link. Parsing never throws and always ends in a valid state; every refused value is reported.
 */
import type { DemoModel } from './demo-model.ts';
import { applyLimits } from './cross-key-limits.ts';
import { defaults, parseNumber, type Params } from './param.ts';
import { resolveParams } from './resolve.ts';
import { clip } from './clip.ts';
import { keptValue, parseKept } from './kept-runs.ts';

/** Page options that are not physics parameters (they never collide with a spec key). */
/** The words each page option accepts (fuzz takes any short word). */
export const OPTION_WORDS: Readonly<Record<string, readonly string[]>> = {
  theme: ['auto', 'light', 'dark', 'projector'],
  angle: ['rad', 'deg'],
  freq: ['rads', 'Hz'],
  damping: ['ratio', 'percent'],
  play: ['0', '1'],
  grid: ['0', '1'],
};

export const RESERVED = ['t', 'embed', 'lock', 'controls', 'theme', 'fuzz', 'angle', 'freq', 'damping', 'play', 'grid', 'keep'] as const;

export interface PageState {
  params: Params;
  /** Scrubber time, or null when the URL gives none. */
  t: number | null;
  embed: boolean;
  /** Keys locked for an assignment (their controls are disabled). */
  lock: string[];
  /** Hide the parameter controls (embed option). */
  hideControls: boolean;
  /** Kept runs (their parameters, each complete and valid), drawn as ghosts; absent when the link keeps none. */
  kept?: Params[];
  /** Other page options, raw (theme, display units…), already checked to be short and printable. */
  options: Record<string, string>;
}

export interface ParsedQuery {
  state: PageState;
  notices: string[];
}

const MAX_QUERY = 4096;

export function parseQuery(model: DemoModel, search: string): ParsedQuery {
  const notices: string[] = [];
  let q = typeof search === 'string' ? search : '';
  if (q.length > MAX_QUERY) {
    notices.push(`The link is too long (${q.length} characters); the defaults are shown.`);
    q = '';
  }
  let sp: URLSearchParams;
  try {
    sp = new URLSearchParams(q.startsWith('?') ? q.slice(1) : q);
  } catch {
    sp = new URLSearchParams();
  }
  const entries = [...sp.entries()];
  const reserved = new Set<string>(RESERVED);
  const r = resolveParams(model, entries, defaults(model.params), reserved);
  notices.push(...r.errors.map((e) => `Link: ${e}. The default is used.`));
  notices.push(...r.warnings.map((w) => `Link: ${w}.`));
  const limited = applyLimits(model, r.params, 'lenient');
  const params = limited.params;
  notices.push(...limited.notices);
  const state: PageState = { params, t: null, embed: false, lock: [], hideControls: false, options: {} };
  const first = (k: string): string | null => sp.get(k);
  const tRaw = first('t');
  if (tRaw !== null) {
    const t = parseNumber(tRaw);
    if (t === null || t < 0) notices.push(`Link: t "${clip(tRaw)}" is not a time ≥ 0; starting at 0.`);
    else state.t = t;
  }
  state.embed = first('embed') === '1';
  state.hideControls = first('controls') === '0';
  const lock = first('lock');
  if (lock) {
    for (const k of lock.split(',').map((s) => s.trim()).filter(Boolean)) {
      if (model.params.some((d) => d.key === k)) state.lock.push(k);
      else notices.push(`Link: lock names an unknown parameter "${clip(k)}".`);
    }
  }
  const kept = sp.getAll('keep');
  if (kept.length) {
    const r = parseKept(model, kept);
    if (r.runs.length) state.kept = r.runs;
    notices.push(...r.notices);
  }
  for (const k of ['theme', 'angle', 'freq', 'damping', 'fuzz', 'play', 'grid']) {
    const v = first(k);
    if (v === null) continue;
    const allowed = OPTION_WORDS[k];
    if (/^[A-Za-z0-9_-]{1,24}$/.test(v) && (!allowed || allowed.includes(v))) state.options[k] = v;
    else notices.push(`Link: ${k} "${clip(v)}" is not understood${allowed ? ` (use ${allowed.join(', ')})` : ''}; the default is used.`);
  }
  return { state, notices };
}

/** The query string for a state: parameters that differ from the default, then t and page options. */
export function serializeQuery(model: DemoModel, state: PageState, full = false): string {
  const sp = new URLSearchParams();
  for (const d of model.params) {
    const v = state.params[d.key];
    if (!full && v === d.default) continue;
    sp.set(d.key, typeof v === 'number' ? fmtExact(v) : v);
  }
  if (state.t !== null && state.t > 0) sp.set('t', fmtExact(Number(state.t.toPrecision(6))));
  if (state.embed) sp.set('embed', '1');
  if (state.hideControls) sp.set('controls', '0');
  if (state.lock.length) sp.set('lock', state.lock.join(','));
  for (const [k, v] of Object.entries(state.options)) sp.set(k, v);
  for (const run of state.kept ?? []) sp.append('keep', keptValue(model, run));
  return sp.toString().replace(/%2C/g, ',').replace(/%3A/g, ':');
}

/** Shortest decimal that reads back to the same double. */
function fmtExact(x: number): string {
  for (let p = 1; p <= 17; p++) {
    const s = Number(x.toPrecision(p)).toString();
    if (Number(s) === x) return s;
  }
  return String(x);
}

