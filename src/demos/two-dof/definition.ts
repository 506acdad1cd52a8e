/** `two-dof`: two masses, springs and dashpots in a chain (the shared chain definition with n = 2). */
import { chainDemo } from '../chain-definition.ts';
import { twoDofText } from './text.ts';

export const twoDof = chainDemo(2, 'two-dof', 'Two masses in a chain', twoDofText);
