/** The gallery card's line drawing of this demo (inner SVG of a 120×80 box; classes cd-wall, cd-line, cd-mass, cd-accent, cd-faint). */

// Above: the resonance curve leaning over to the right, its unstable middle branch (dashed) and the jump down off
// its end (accent). Below: a spring
// whose coils crowd together as it stretches (a hardening spring), the block and the force on it.
export const card = '<path d="M12 34 C40 32 62 20 80 6" class="cd-line"/>'
  + '<path d="M66 30 C84 29 98 32 112 33" class="cd-line"/>'
  + '<path d="M66 30 C72 22 76 14 80 7" class="cd-faint"/>'
  + '<path d="M82 9 V27 m-3 -4 l3 4 l3 -4" class="cd-accent"/>'
  + '<path d="M8 44 v32" class="cd-wall"/>'
  + '<path d="M10 60 h6 l4 -7 l8 14 l7 -14 l6 14 l5 -14 l4 14 l3 -14 l3 14 l2 -7 h16" class="cd-line"/>'
  + '<rect x="74" y="48" width="26" height="24" rx="3" class="cd-mass"/>'
  + '<path d="M102 60 h12 m-3 -3 l3 3 l-3 3" class="cd-accent"/>';
