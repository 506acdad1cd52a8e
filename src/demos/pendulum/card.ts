/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
export const card = `<path d="M40 10 h40" class="cd-wall"/><path d="M60 10 L82 58" class="cd-line"/><circle cx="82" cy="60" r="8" class="cd-mass"/><path d="M60 10 L60 66" class="cd-faint"/>`;
