/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
import { CARD_SPRING } from '../shared/card-parts.ts';

export const card = `<path d="M14 20 v40" class="cd-wall"/><path d="M4 40 h6 m-3 -3 l3 3 l-3 3" class="cd-accent"/><path d="${CARD_SPRING}" transform="translate(6 0)" class="cd-line"/><rect x="80" y="26" width="28" height="28" rx="3" class="cd-mass"/>`;
