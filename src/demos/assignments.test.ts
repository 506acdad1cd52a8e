/**
 * Every instructor note's assignment link locks only what its assignment holds fixed: never a key the students are
 * asked to vary (issue 17: free locked ζ, base r, the absorber c2, the coupled pendulums k, the quarter car its road
 * and cSusp). Checked for every demo of the registry, from the link the page shows.
 */
import { describe, expect, it } from 'vitest';
import { demos, findDemo } from './registry.ts';
import { assignmentLink } from '../core/assignment.ts';
import { parseQuery } from '../core/query.ts';
import { checkValue, defaults, type Params } from '../core/param.ts';
import { applyLimits } from '../core/cross-key-limits.ts';
import { lockedKeysOf } from '../core/locks.ts';

const keysOf = (id: string): string[] => findDemo(id)!.params.map((d) => d.key);

describe('assignment links (every demo of the registry)', () => {
  it('every demo with an instructor note declares its assignment, and every demo has one', () => {
    for (const demo of demos) {
      expect(demo.text?.instructor, demo.id).toBeTruthy();
      expect(demo.text?.assignment, demo.id).toBeDefined();
    }
  });

  for (const demo of demos) {
    describe(demo.id, () => {
      const a = demo.text!.assignment!;
      const link = assignmentLink(demo)!;

      it('names real keys, varies at least one, and holds none fixed that it varies', () => {
        const keys = keysOf(demo.id);
        for (const k of [...a.fixed, ...a.varies, ...Object.keys(a.params)]) expect(keys, `${demo.id}: ${k}`).toContain(k);
        expect(a.varies.length).toBeGreaterThan(0);
        expect(a.fixed.filter((k) => a.varies.includes(k))).toEqual([]);
        expect(new Set(a.fixed).size).toBe(a.fixed.length);
        for (const [k, v] of Object.entries(a.params)) {
          expect(checkValue(demo.params.find((d) => d.key === k)!, v).ok, `${demo.id}: ${k}=${v}`).toBe(true);
        }
      });

      it('its link locks exactly the fixed keys and none the students vary', () => {
        expect(link.lock).toEqual([...a.fixed]);
        for (const k of a.varies) expect(link.lock, `${demo.id} locks ${k}, which its assignment varies`).not.toContain(k);
        expect(link.href.startsWith(`${demo.id}.html?`)).toBe(true);
      });

      it('the page opens the link with that setting, those locks, embedded, and no notice', () => {
        const parsed = parseQuery(demo, link.href.slice(link.href.indexOf('?')));
        expect(parsed.notices).toEqual([]);
        expect(parsed.state.embed).toBe(true);
        expect([...parsed.state.lock].sort()).toEqual([...a.fixed].sort());
        expect(parsed.state.params).toMatchObject({ ...defaults(demo.params), ...a.params });
        // No cross-key limit moves a locked value when the page applies the setting.
        const limited = applyLimits(demo, parsed.state.params as Params, 'lenient');
        for (const k of a.fixed) expect(limited.params[k], `${demo.id}: ${k}`).toBe(parsed.state.params[k]);
      });
    });
  }

  it('the cases the issue names: the key each assignment asks for is free', () => {
    const free = (id: string): string[] => assignmentLink(findDemo(id)!)!.lock;
    expect(free('free')).not.toContain('zeta');
    expect(free('free')).toEqual(expect.arrayContaining(['m', 'k']));
    expect(free('base')).not.toContain('r');
    expect(free('absorber')).not.toContain('c2');
    expect(free('absorber')).not.toContain('k2');
    expect(free('coupled-pendulums')).not.toContain('k');
    expect(free('quarter-car')).not.toContain('cSusp');
    expect(free('quarter-car')).toEqual(expect.arrayContaining(['road', 'roadClass', 'speed']));
    expect(free('forced')).not.toContain('r');
    expect(free('friction')).not.toContain('mu');
    expect(free('duffing')).not.toContain('Omega');
    expect(free('chain')).toEqual(['ends']);
  });

  it('the quarter car\'s "repeat with the Sports car" is possible under its lock', () => {
    const qc = findDemo('quarter-car')!;
    const link = assignmentLink(qc)!;
    const p = parseQuery(qc, link.href.slice(link.href.indexOf('?'))).state.params;
    for (const id of ['sedan', 'sports']) {
      const preset = qc.presets!.find((x) => x.id === id)!;
      expect(lockedKeysOf(link.lock, p, preset.params as Params), id).toEqual([]);
    }
    expect(p).toMatchObject(qc.presets!.find((x) => x.id === 'sedan')!.params);
  });
});
