/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */

// Six beads on a string between two walls, displaced in the shape of the lowest mode (sin(iπ/7)), with the rest line.
const X = [1, 2, 3, 4, 5, 6].map((i) => Math.round((6 + (108 * i) / 7) * 10) / 10);
const Y = X.map((_, i) => 46 - 24 * Math.sin(((i + 1) * Math.PI) / 7)).map((y) => Math.round(y * 10) / 10);
const line = `M6 46 ${X.map((x, i) => `L${x} ${Y[i]}`).join(' ')} L114 46`;
const beads = X.map((x, i) => `<circle cx="${x}" cy="${Y[i]}" r="4" class="cd-mass"/>`).join('');
// One bead ringed: the page plots its x(t).
const ring = `<circle cx="${X[2]}" cy="${Y[2]}" r="7.5" class="cd-accent"/>`;

export const card = `<path d="M6 20 v52" class="cd-wall"/><path d="M114 20 v52" class="cd-wall"/><path d="M6 46 H114" class="cd-faint"/><path d="${line}" class="cd-line"/>${beads}${ring}`;
