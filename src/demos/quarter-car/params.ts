/** The quarter-car page's parameter and derived types, and the road part of its parameters. */
import type { DerivedOfDemo, ParamsOfDemo } from '../../core/demo-model.ts';
import type { RoadParams } from '../../models/road-profile.ts';
import type { quarterCar } from './definition.ts';

export type QuarterCarDemoParams = ParamsOfDemo<typeof quarterCar>;
export type QuarterCarDerived = DerivedOfDemo<typeof quarterCar>;

/** Only the road's parameters (the scene keys its cached road by them). */
export function roadOf(p: QuarterCarDemoParams): RoadParams {
  return { road: p.road, Z: p.Z, Omega: p.Omega, speed: p.speed, bumpLength: p.bumpLength, roadClass: p.roadClass, seed: p.seed };
}
