/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
import { CARD_SPRING } from '../shared/card-parts.ts';

// Wall, spring, the block with its rotor (the eccentric mass on its arm), the force arrow, and a resonance peak.
export const card = `<path d="M8 20 v40" class="cd-wall"/><path d="${CARD_SPRING}" class="cd-line"/><rect x="74" y="26" width="28" height="28" rx="3" class="cd-mass"/><circle cx="88" cy="40" r="8" class="cd-faint"/><path d="M88 40 l6 -5" class="cd-accent"/><circle cx="94" cy="35" r="2.5" class="cd-accent"/><path d="M104 40 h14 m-5 -4 l5 4 l-5 4" class="cd-accent"/><path d="M20 22 C32 22 36 6 40 6 C44 6 48 22 62 22" class="cd-faint"/>`;
