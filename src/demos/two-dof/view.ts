/** `two-dof`: the shared chain view with two blocks. */
import { chainView } from '../chain-view.ts';
import { twoDof } from './definition.ts';

export const twoDofView = chainView(twoDof, 2);
