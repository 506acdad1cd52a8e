/** `three-dof`: the shared chain view with three blocks, and one plot per block behind a toggle. */
import { chainView } from '../shared/dof-chain-view.ts';
import { threeDof } from './definition.ts';
import { blockPlotsPanel } from './block-plots-panel.ts';

export const threeDofView = chainView({ model: threeDof, masses: [1, 2, 3], panels: [blockPlotsPanel] });

export default threeDofView;
