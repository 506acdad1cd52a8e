/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */
export const card = `<path d="M12 18 v44" class="cd-wall"/><path d="M12 40 C40 40 70 46 108 56" class="cd-line"/><path d="M12 40 C40 40 70 34 108 24" class="cd-faint"/>`;
