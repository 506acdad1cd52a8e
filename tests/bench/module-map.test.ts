import { describe, it, expect } from 'vitest';
import { composition, groupOf, moduleAt, moduleMap } from './module-map.ts';

const bundle = [
  '(function() {',
  '\t// src/core/param.ts',
  '\tfunction a() {}',
  '\t// node_modules/d3-scale/src/linear.js',
  '\tfunction b() {}',
  '\tfunction c() {}',
  '\t// src/plots/time-plot.ts',
  '\tfunction d() {}',
  '})();',
].join('\n');

describe('module map of an unminified bundle', () => {
  it('maps lines to the module that contains them', () => {
    const m = moduleMap(bundle);
    expect(m.paths).toEqual(['src/core/param.ts', 'node_modules/d3-scale/src/linear.js', 'src/plots/time-plot.ts']);
    expect(moduleAt(m, 0)).toBe('(page prologue)');
    expect(moduleAt(m, 2)).toBe('src/core/param.ts');
    expect(moduleAt(m, 5)).toBe('node_modules/d3-scale/src/linear.js');
    expect(moduleAt(m, 8)).toBe('src/plots/time-plot.ts');
  });

  it('groups by package and by src folder, with byte shares that add up', () => {
    expect(groupOf('node_modules/d3-scale/src/linear.js')).toBe('d3-scale');
    expect(groupOf('node_modules/@scope/pkg/x.js')).toBe('@scope/pkg');
    expect(groupOf('src/plots/time-plot.ts')).toBe('src/plots');
    const c = composition(moduleMap(bundle));
    // d3-scale: its mark line and two function lines, each with its newline
    expect(c[0]).toMatchObject({ group: 'd3-scale', bytes: '\t// node_modules/d3-scale/src/linear.js\n'.length + 2 * '\tfunction b() {}\n'.length });
    expect(c.reduce((s, x) => s + x.share, 0)).toBeCloseTo(1, 12);
  });
});
