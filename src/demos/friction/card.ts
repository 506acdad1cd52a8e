/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
import { CARD_SPRING } from '../shared/card-parts.ts';

// Wall and spring, the block on a rough floor (grit below the line), the friction arrow against the motion and
// the stick band marked on the floor.
export const card = `<path d="M8 20 v40" class="cd-wall"/><path d="${CARD_SPRING}" class="cd-line"/><rect x="74" y="26" width="28" height="28" rx="3" class="cd-mass"/><path d="M4 55 h112" class="cd-wall"/><path d="M8 60 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3 m6 0 l3 -3 l3 3" class="cd-line"/><path d="M76 66 h26 M76 62 v8 M102 62 v8" class="cd-faint"/><path d="M104 48 h13 m-5 -4 l5 4 l-5 4" class="cd-accent"/>`;
