/** `two-dof`: two masses, springs and dashpots in a chain (the shared chain definition with n = 2). */
import { defineDemo } from '../../core/demo-model.ts';
import { chainDefinition } from '../shared/dof-chain-definition.ts';
import { twoDofText } from './text.ts';

export const twoDof = defineDemo(chainDefinition({ masses: [1, 2], id: 'two-dof', title: 'Two masses in a chain', text: twoDofText }));
