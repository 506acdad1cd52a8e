/** The quarter-car page's typed view of its parameters (the definition validates them). */
import { num, word } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { QuarterCarParams } from '../../models/quarter-car.ts';
import type { RoadClass } from '../../models/iso8608.ts';
import type { RoadKind, RoadParams } from '../../models/road-profile.ts';

export function carOf(p: Params): QuarterCarParams {
  return { mBody: num(p, 'mBody'), mWheel: num(p, 'mWheel'), kSusp: num(p, 'kSusp'), kTire: num(p, 'kTire'), cSusp: num(p, 'cSusp') };
}

export function roadOf(p: Params): RoadParams {
  return {
    road: word(p, 'road') as RoadKind, Z: num(p, 'Z'), Omega: num(p, 'Omega'), speed: num(p, 'speed'),
    bumpLength: num(p, 'bumpLength'), roadClass: word(p, 'roadClass') as RoadClass, seed: num(p, 'seed'),
  };
}
