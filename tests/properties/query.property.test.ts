/**
 * The URL parser (parseQuery) never throws, for any string, and always ends in a state whose parameters pass
 * every descriptor's validation (checkValue) and the model's reconcile unchanged; and parseQuery ∘
 * serializeQuery is the identity on valid states (numbers bit-exact, t to the serializer's 6 digits), with no
 * notices.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { demos } from '../../src/demos/registry.ts';
import { modelParamsArb } from '../support/arbitrary-params.ts';
import { checkValue } from '../../src/core/param.ts';
import { OPTION_WORDS, parseQuery, serializeQuery, type PageState } from '../../src/core/query.ts';
import type { DemoModel } from '../../src/core/demo-model.ts';
import { anyString, queryFor } from './hostile.ts';
import { check, runs, TIMEOUT } from './config.ts';

const OPTION_KEYS = ['theme', 'angle', 'freq', 'damping', 'fuzz', 'play', 'grid'] as const;

function checkState(model: DemoModel, state: PageState, notices: unknown): void {
  expect(Array.isArray(notices) && notices.every((n) => typeof n === 'string')).toBe(true);
  expect(Object.keys(state.params).sort()).toEqual(model.params.map((d) => d.key).sort());
  for (const d of model.params) {
    const v = state.params[d.key];
    const c = checkValue(d, v);
    if (!c.ok) throw new Error(`${d.key} = ${String(v)} fails its own validation: ${c.message}`);
    expect(Object.is(c.value, v) || (c.value === 0 && v === 0), d.key).toBe(true);
  }
  if (model.reconcile) {
    const rec = model.reconcile(state.params);
    expect(rec.notices, 'reconcile has nothing left to change').toEqual([]);
    expect(rec.params).toEqual(state.params);
  }
  // Every kept run (a ghost) is a complete, valid parameter set.
  for (const run of state.kept ?? []) for (const d of model.params) expect(checkValue(d, run[d.key]).ok, `kept ${d.key}`).toBe(true);
  expect(state.t === null || (typeof state.t === 'number' && Number.isFinite(state.t) && state.t >= 0)).toBe(true);
  for (const k of state.lock) expect(model.params.map((d) => d.key)).toContain(k);
  for (const [k, v] of Object.entries(state.options)) {
    expect(OPTION_KEYS as readonly string[]).toContain(k);
    expect(v).toMatch(/^[A-Za-z0-9_-]{1,24}$/);
  }
  expect(typeof state.embed).toBe('boolean');
  expect(typeof state.hideControls).toBe('boolean');
}

function stateArb(model: DemoModel): fc.Arbitrary<PageState> {
  const t = fc.oneof(
    fc.constant(null),
    fc.constantFrom(0, Number.MIN_VALUE, 1e-300, 0.1, 1, 1e300, Number.MAX_VALUE),
    fc.double({ min: -12, max: 6, noNaN: true }).map((e) => 10 ** e),
  );
  // A valid state's options: each option's own words (fuzz takes any short word).
  const option = (k: string): fc.Arbitrary<string> => (OPTION_WORDS[k] ? fc.constantFrom(...OPTION_WORDS[k]) : fc.stringMatching(/^[A-Za-z0-9_-]{1,24}$/));
  const options = fc.subarray([...OPTION_KEYS], { maxLength: 3 })
    .chain((keys) => fc.tuple(...keys.map(option)).map((vs) => Object.fromEntries(keys.map((k, i) => [k, vs[i]]))));
  return fc.record({
    params: modelParamsArb(model),
    t,
    embed: fc.boolean(),
    lock: fc.subarray(model.params.map((d) => d.key)),
    hideControls: fc.boolean(),
    options,
  });
}

for (const model of demos) {
  describe(`${model.id} URL`, () => {
    it('parseQuery never throws and always ends in a valid, reconciled state (any string)', () => {
      check(fc.property(anyString, (s) => {
        const r = parseQuery(model, s);
        checkState(model, r.state, r.notices);
      }), runs(300));
    }, TIMEOUT);

    it('parseQuery never throws and always ends in a valid state (real keys with junk values, repeats, long links)', () => {
      check(fc.property(queryFor(model), (q) => {
        const r = parseQuery(model, q);
        checkState(model, r.state, r.notices);
      }), runs(300));
    }, TIMEOUT);

    it('parseQuery(serializeQuery(state)) gives the state back: numbers bit-exact, t to 6 digits, no notices', () => {
      check(fc.property(stateArb(model), fc.boolean(), (state, full) => {
        const q = serializeQuery(model, state, full);
        const r = parseQuery(model, `?${q}`);
        expect(r.notices, q).toEqual([]);
        for (const d of model.params) {
          const a = state.params[d.key], b = r.state.params[d.key];
          // −0 is written "0" (and equals the default 0): the sign of a zero is not state.
          if (!(Object.is(a, b) || (a === 0 && b === 0))) throw new Error(`${d.key}: ${String(a)} came back as ${String(b)} from "${q}"`);
        }
        // t is rounded to 6 significant digits; t = 0 is the start, written as no t at all.
        const tWant = state.t === null || state.t === 0 ? null : Number(state.t.toPrecision(6));
        expect(r.state.t, q).toBe(tWant);
        expect(r.state.embed).toBe(state.embed);
        expect(r.state.hideControls).toBe(state.hideControls);
        expect(r.state.lock).toEqual(state.lock);
        expect(r.state.options).toEqual(state.options);
      }), runs(300));
    }, TIMEOUT);
  });
}
