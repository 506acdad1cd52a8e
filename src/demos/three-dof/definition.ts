/** `three-dof`: three masses, springs and dashpots in a chain (the shared chain definition with n = 3). */
import { defineDemo } from '../../core/demo-model.ts';
import { chainDefinition } from '../shared/dof-chain-definition.ts';
import { threeDofText } from './text.ts';

export const threeDof = defineDemo(chainDefinition({ masses: [1, 2, 3], id: 'three-dof', title: 'Three masses in a chain', text: threeDofText }));
