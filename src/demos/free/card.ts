/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
import { CARD_SPRING } from '../shared/card-parts.ts';

export const card = `<path d="M8 20 v40" class="cd-wall"/><path d="${CARD_SPRING}" class="cd-line"/><rect x="74" y="26" width="28" height="28" rx="3" class="cd-mass"/>`;
