/** `three-dof`: three masses, springs and dashpots in a chain (the shared chain definition with n = 3). */
import { chainDemo } from '../chain-definition.ts';
import { threeDofText } from './text.ts';

export const threeDof = chainDemo(3, 'three-dof', 'Three masses in a chain', threeDofText);
