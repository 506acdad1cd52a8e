/** The layer rule the linter applies (build/eslint-layers.js): one wrong-way import per layer is refused. */
import { describe, expect, it } from 'vitest';
import { violation } from '../../build/eslint-layers.js';

describe('import layers', () => {
  const wrong: [string, string][] = [
    ['src/solvers/x.ts', 'src/core/param.ts'],
    ['src/core/x.ts', 'src/models/oscillator.ts'],
    ['src/dom/x.ts', 'src/core/param.ts'],
    ['src/models/x.ts', 'src/dom/html.ts'],
    ['src/scene/x.ts', 'src/models/oscillator.ts'],
    ['src/plots/x.ts', 'src/ui/readouts.ts'],
    ['src/ui/x.ts', 'src/shell/store.ts'],
    ['src/shell/x.ts', 'src/demos/free/view.ts'],
    ['src/shell/x.ts', 'src/demos/shared/modal-panel.ts'],
    ['src/demos/free/view.ts', 'src/demos/pulse/definition.ts'],
    ['src/demos/shared/x.ts', 'src/demos/free/definition.ts'],
    ['src/demos/free/definition.ts', 'src/shell/store.ts'],
    ['src/demos/free/text.ts', 'src/dom/html.ts'],
    ['src/cli/sim.ts', 'src/shell/store.ts'],
  ];
  it.each(wrong)('%s may not import %s', (from, to) => expect(violation(from, to)).not.toBeNull());

  const right: [string, string][] = [
    ['src/models/x.ts', 'src/solvers/dopri5.ts'],
    ['src/scene/x.ts', 'src/dom/svg.ts'],
    ['src/shell/x.ts', 'src/plots/time-plot.ts'],
    ['src/demos/free/view.ts', 'src/demos/shared/spring-damper-block-scene.ts'],
    ['src/demos/free/view.ts', 'src/shell/demo-view.ts'],
    ['src/demos/free/definition.ts', 'src/models/free-vibration.ts'],
    ['src/demos/free/text.ts', 'src/demos/free/card.ts'],
    ['src/cli/sim.ts', 'src/demos/registry.ts'],
    ['src/models/x.test.ts', 'tests/support/shared-dir.ts'],
  ];
  it.each(right)('%s may import %s', (from, to) => expect(violation(from, to)).toBeNull());
});
