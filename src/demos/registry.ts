/**
 * Every demo, in gallery order. The gallery, the pages, the CLI and the generated tests read this list:
 * adding a demo is one folder under src/demos and one line here (its page, entry and card are generated).
 */
import type { AnyDemo as DemoModel } from '../core/demo-model.ts';
import { free } from './free/definition.ts';
import { pulse } from './pulse/definition.ts';
import { base } from './base/definition.ts';
import { forced } from './forced/definition.ts';
import { friction } from './friction/definition.ts';
import { duffing } from './duffing/definition.ts';
import { pendulum } from './pendulum/definition.ts';
import { beam } from './beam/definition.ts';
import { twoDof } from './two-dof/definition.ts';
import { threeDof } from './three-dof/definition.ts';
import { chain } from './chain/definition.ts';
import { coupledPendulums } from './coupled-pendulums/definition.ts';
import { quarterCar } from './quarter-car/definition.ts';
import { absorber } from './absorber/definition.ts';

export const demos: readonly DemoModel[] = [free, pulse, base, forced, friction, duffing, pendulum, beam, twoDof, threeDof, chain, coupledPendulums, quarterCar, absorber];

export function findDemo(id: string): DemoModel | undefined {
  return demos.find((d) => d.id === id);
}
