/** Pieces shared by the gallery-card drawings (SVG path data in the cards' 120×80 box). */
export const CARD_SPRING = 'M10 40 h8 l4 -8 l8 16 l8 -16 l8 16 l8 -16 l4 8 h8';
