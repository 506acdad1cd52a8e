/** `three-dof`: the shared chain view with three blocks. */
import { chainView } from '../shared/dof-chain-view.ts';
import { threeDof } from './definition.ts';

export const threeDofView = chainView({ model: threeDof, masses: [1, 2, 3] });

export default threeDofView;
