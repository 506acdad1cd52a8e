/** Small static line drawings of each demo's scene for the gallery cards (inline SVG, theme colours). */
const SPRING = 'M10 40 h8 l4 -8 l8 16 l8 -16 l8 16 l8 -16 l4 8 h8';

const drawings: Record<string, string> = {
  free: `<path d="M8 20 v40" class="cd-wall"/><path d="${SPRING}" class="cd-line"/><rect x="74" y="26" width="28" height="28" rx="3" class="cd-mass"/>`,
  pulse: `<path d="M8 20 v40" class="cd-wall"/><path d="${SPRING}" class="cd-line"/><rect x="74" y="26" width="28" height="28" rx="3" class="cd-mass"/><path d="M104 40 h14 m-5 -4 l5 4 l-5 4" class="cd-accent"/>`,
  base: `<path d="M14 20 v40" class="cd-wall"/><path d="M4 40 h6 m-3 -3 l3 3 l-3 3" class="cd-accent"/><path d="${SPRING}" transform="translate(6 0)" class="cd-line"/><rect x="80" y="26" width="28" height="28" rx="3" class="cd-mass"/>`,
  pendulum: `<path d="M40 10 h40" class="cd-wall"/><path d="M60 10 L82 58" class="cd-line"/><circle cx="82" cy="60" r="8" class="cd-mass"/><path d="M60 10 L60 66" class="cd-faint"/>`,
  beam: `<path d="M12 18 v44" class="cd-wall"/><path d="M12 40 C40 40 70 46 108 56" class="cd-line"/><path d="M12 40 C40 40 70 34 108 24" class="cd-faint"/>`,
  'two-dof': `<path d="M6 20 v40" class="cd-wall"/><path d="M6 40 h6 l3 -6 l6 12 l6 -12 l3 6 h4" class="cd-line"/><rect x="34" y="28" width="22" height="24" rx="3" class="cd-mass"/><path d="M56 40 h4 l3 -6 l6 12 l6 -12 l3 6 h4" class="cd-line"/><rect x="82" y="28" width="22" height="24" rx="3" class="cd-mass"/>`,
  'three-dof': `<path d="M4 20 v40" class="cd-wall"/><path d="M4 40 h4 l2 -5 l4 10 l4 -10 l2 5 h2" class="cd-line"/><rect x="22" y="30" width="18" height="20" rx="2" class="cd-mass"/><path d="M40 40 h4 l2 -5 l4 10 l4 -10 l2 5 h2" class="cd-line"/><rect x="58" y="30" width="18" height="20" rx="2" class="cd-mass"/><path d="M76 40 h4 l2 -5 l4 10 l4 -10 l2 5 h2" class="cd-line"/><rect x="94" y="30" width="18" height="20" rx="2" class="cd-mass"/>`,
  'coupled-pendulums': `<path d="M20 10 h80" class="cd-wall"/><path d="M40 10 L34 58 M80 10 L86 58" class="cd-line"/><circle cx="34" cy="60" r="7" class="cd-mass"/><circle cx="86" cy="60" r="7" class="cd-mass"/><path d="M37 36 l6 -3 l6 6 l6 -6 l6 6 l6 -6 l6 6 l6 -3" class="cd-accent"/>`,
  'quarter-car': `<path d="M4 70 q14 -8 28 0 t28 0 t28 0 t28 0" class="cd-wall"/><rect x="40" y="8" width="40" height="18" rx="3" class="cd-mass"/><path d="M60 26 v4 l-5 3 l10 4 l-10 4 l5 3 v4" class="cd-line"/><rect x="48" y="48" width="24" height="10" rx="2" class="cd-mass"/><path d="M60 58 v3 l-4 2 l8 3 l-4 2 v2" class="cd-line"/>`,
  absorber: `<path d="M6 20 v40" class="cd-wall"/><path d="M6 40 h6 l3 -6 l6 12 l6 -12 l3 6 h4" class="cd-line"/><rect x="34" y="24" width="30" height="32" rx="3" class="cd-mass"/><path d="M64 40 h4 l3 -6 l6 12 l6 -12 l3 6 h4" class="cd-accent"/><rect x="90" y="32" width="16" height="16" rx="2" class="cd-mass"/>`,
};

export function cardDrawing(id: string): string {
  const d = drawings[id] ?? '';
  return `<svg viewBox="0 0 120 80" width="120" height="80" focusable="false">${d}</svg>`;
}
