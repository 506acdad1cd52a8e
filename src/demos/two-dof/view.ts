/** `two-dof`: the shared chain view with two blocks. */
import { chainView } from '../shared/dof-chain-view.ts';
import { twoDof } from './definition.ts';

export const twoDofView = chainView({ model: twoDof, masses: [1, 2] });

export default twoDofView;
