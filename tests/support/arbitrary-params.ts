/**
 * fast-check arbitraries built from parameter descriptors, for the registry-generated property tests
 * (tests/properties). Every value they produce passes `checkValue` of its descriptor, so a property
 * over `modelParamsArb(model)` covers exactly the inputs a URL, the CLI or the embed API may send.
 *
 * A number parameter is drawn from a mixture, so that both the ordinary and the extreme parts of the VALID
 * range (not only the slider's) are hit:
 *   - typical (weight 10): log-uniform magnitude over the 15 decades below the range's largest magnitude
 *     (a range that reaches 0, e.g. (0, 1e6], is sampled over [1e-9, 1e6]); 15 decades span every physical
 *     scale the spec's ranges mean while keeping each decade's share large enough to matter;
 *   - slider (weight 3): uniform over the slider range, the settings a student actually uses;
 *   - edges (weight 2): the closed bounds, the doubles just inside open bounds, 0, −0 and ±1 where they are
 *     valid (inside the 15-decade window; the window's floor stands for an open bound at 0);
 * and in the 'extreme' tier also
 *   - deep (weight 3): log-uniform magnitude over the whole double range inside the bounds, down to the
 *     smallest subnormal, e.g. m = 1e-250 kg, and every edge (±Number.MIN_VALUE): nothing valid is out of reach.
 * For a range that crosses 0, the sign is chosen first (each side with probability ½). Integers are the
 * rounded log-uniform value, clamped to the valid integers. Word parameters are drawn from their words.
 */
import fc from 'fast-check';
import type { DemoModel } from '../../src/core/demo-model.ts';
import { inRange, type NumberParam, type ParamDesc, type Params, type WordParam } from '../../src/core/param.ts';
import { applyLimits } from '../../src/core/cross-key-limits.ts';

/** Decades below the largest magnitude that the typical component covers. */
export const TYPICAL_DECADES = 15;

const GRID = 2 ** 30;

/** The neighbouring double of x towards +∞ (dir = 1) or −∞ (dir = −1). */
export function nextAfter(x: number, dir: 1 | -1): number {
  if (Number.isNaN(x) || !Number.isFinite(x)) return x;
  if (x === 0) return dir * Number.MIN_VALUE;
  const buf = new DataView(new ArrayBuffer(8));
  buf.setFloat64(0, x);
  const bits = buf.getBigInt64(0);
  // Away from zero the bit pattern grows, towards zero it shrinks (sign-magnitude layout).
  const away = (x > 0) === (dir > 0);
  buf.setBigInt64(0, away ? bits + 1n : bits - 1n);
  return buf.getFloat64(0);
}

/** The smallest and largest valid doubles of a number parameter (open bounds stepped inside). */
export function validInterval(d: NumberParam): [number, number] {
  let lo = d.min.open ? nextAfter(d.min.value, 1) : d.min.value;
  let hi = d.max.open ? nextAfter(d.max.value, -1) : d.max.value;
  if (d.integer) {
    lo = Math.ceil(lo);
    hi = Math.floor(hi);
  }
  if (!(lo <= hi)) throw new Error(`parameter ${d.key} has an empty valid range`);
  return [lo, hi];
}

/**
 * The edge values of a number parameter that are valid: its bounds, their inside neighbours, 0, −0, ±1 and
 * ±Number.MIN_VALUE. `floor` > 0 leaves out nonzero magnitudes below it (the typical tier's window).
 */
export function edgeValues(d: NumberParam, floor = 0): number[] {
  const [lo, hi] = validInterval(d);
  const cands = [lo, hi, nextAfter(lo, 1), nextAfter(hi, -1), 0, -0, Number.MIN_VALUE, -Number.MIN_VALUE, 1, -1];
  const out: number[] = [];
  for (const x of cands) {
    if (x !== 0 && Math.abs(x) < floor) continue;
    if (inRange(d, x) && !out.some((y) => Object.is(x, y))) out.push(x);
  }
  return out;
}

/** Log-uniform magnitude over [a, b] (0 < a ≤ b), clamped into [a, b] against rounding of the exponential. */
function logUniform(a: number, b: number): fc.Arbitrary<number> {
  if (a === b) return fc.constant(a);
  const la = Math.log10(a), lb = Math.log10(b);
  // The exponent is uniform on a grid of 2^30 points: fc.double would crowd it near 0 (doubles are dense
  // there), i.e. the values near 1.
  return fc.integer({ min: 0, max: GRID })
    .map((i) => Math.min(b, Math.max(a, 10 ** (la + ((lb - la) * i) / GRID))));
}

/** Magnitudes on one side of 0: [lo, hi] with 0 ≤ lo ≤ hi, sampled log-uniformly from `floor` up. */
function sideMagnitude(lo: number, hi: number, floor: number): fc.Arbitrary<number> {
  if (hi === 0) return fc.constant(0);
  const a = Math.min(hi, Math.max(lo, floor, Number.MIN_VALUE));
  return logUniform(a, hi);
}

/** Log-uniform over the valid interval [lo, hi], magnitudes below `floorOf(M)` left out (M the largest). */
function logUniformSigned(lo: number, hi: number, floorOf: (M: number) => number): fc.Arbitrary<number> {
  const M = Math.max(Math.abs(lo), Math.abs(hi));
  const floor = floorOf(M);
  if (lo >= 0) return sideMagnitude(lo, hi, floor);
  if (hi <= 0) return sideMagnitude(-hi, -lo, floor).map((x) => -x);
  return fc.oneof(sideMagnitude(0, hi, floor), sideMagnitude(0, -lo, floor).map((x) => -x));
}

/** Snap a drawn number onto the parameter's valid set (integers rounded, bounds respected). */
function snap(d: NumberParam, x: number): number {
  const [lo, hi] = validInterval(d);
  let v = d.integer ? Math.round(x) : x;
  v = Math.min(hi, Math.max(lo, v));
  return inRange(d, v) ? v : lo;
}

export interface NumberArbOptions {
  /**
   * 'typical' (default): magnitudes within TYPICAL_DECADES of the range's largest, the slider range, and the
   * edges inside that window. 'extreme': also the deep component (down to the smallest subnormal) and every
   * edge, e.g. m = Number.MIN_VALUE for m in (0, 1e6].
   */
  tier?: 'typical' | 'extreme';
  /** Decades below the range's largest magnitude for the typical component (default TYPICAL_DECADES). */
  decades?: number;
}

export function numberParamArb(d: NumberParam, opts: NumberArbOptions = {}): fc.Arbitrary<number> {
  const [lo, hi] = validInterval(d);
  const M = Math.max(Math.abs(lo), Math.abs(hi));
  const floor = M * 10 ** -(opts.decades ?? TYPICAL_DECADES);
  const typical = logUniformSigned(lo, hi, () => floor);
  const [s0, s1] = [Math.max(lo, d.slider[0]), Math.min(hi, d.slider[1])];
  // Uniform on a grid of 2^30 points (fc.double would favour subnormals, which are no slider setting).
  const slider = s0 <= s1 ? fc.integer({ min: 0, max: GRID }).map((i) => s0 + ((s1 - s0) * i) / GRID) : typical;
  const extreme = opts.tier === 'extreme';
  // The typical tier's lowest edge of a range like (0, 1e6] is the window's floor itself.
  const edges = extreme ? edgeValues(d) : [...edgeValues(d, floor), ...(lo < floor && floor <= hi ? [floor] : [])];
  const parts: fc.WeightedArbitrary<number>[] = [
    { weight: 10, arbitrary: typical },
    { weight: 3, arbitrary: slider },
    { weight: 2, arbitrary: fc.constantFrom(...edges) },
  ];
  if (extreme) parts.push({ weight: 3, arbitrary: logUniformSigned(lo, hi, () => Number.MIN_VALUE) });
  return fc.oneof(...parts).map((x) => snap(d, x));
}

export function wordParamArb(d: WordParam): fc.Arbitrary<string> {
  return fc.constantFrom(...d.words);
}

export function paramArb(d: ParamDesc, opts: NumberArbOptions = {}): fc.Arbitrary<number | string> {
  return d.kind === 'word' ? wordParamArb(d) : numberParamArb(d, opts);
}

/** A complete parameter set: every descriptor's key with a valid value (before reconcile). */
export function paramsArb(descs: readonly ParamDesc[], opts: NumberArbOptions = {}): fc.Arbitrary<Params> {
  const rec: Record<string, fc.Arbitrary<number | string>> = {};
  for (const d of descs) rec[d.key] = paramArb(d, opts);
  return fc.record(rec) as fc.Arbitrary<Params>;
}

/** A valid parameter set of a model after its cross-key limits and reconcile() (the state a page, URL or CLI run ends in). */
export function modelParamsArb(model: DemoModel, opts: NumberArbOptions = {}): fc.Arbitrary<Params> {
  return paramsArb(model.params, opts).map((p) => applyLimits(model, p, 'lenient').params);
}
