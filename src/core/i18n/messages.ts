/** The shell's strings for the page's language (English is the only translation so far). */
import { en, type Messages } from './en.ts';

export const msg: Messages = en;
