/** The deferred tools' strings (en-tools.ts) with the page's (messages.ts), for the tools' script only. */
import { enTools } from './en-tools.ts';
import { msg as pageMsg } from './messages.ts';

export const msg = { ...pageMsg, ...enTools };
