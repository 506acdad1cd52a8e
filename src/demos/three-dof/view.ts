/** `three-dof`: the shared chain view with three blocks. */
import { chainView } from '../chain-view.ts';
import { threeDof } from './definition.ts';

export const threeDofView = chainView(threeDof, 3);
