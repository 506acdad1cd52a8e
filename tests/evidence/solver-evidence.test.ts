/**
 * The solver evidence the verification page publishes (tests/evidence/solver-evidence.json) is what the code
 * computes today (`VL_UPDATE_EVIDENCE=1` rewrites the file after an intended change).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { solverEvidence, type SolverEvidence } from './solver-evidence.ts';
import { sameError } from './reference-lines.ts';

const file = resolve(__dirname, 'solver-evidence.json');

describe('published solver evidence', () => {
  const now = solverEvidence();
  if (process.env.VL_UPDATE_EVIDENCE === '1') writeFileSync(file, JSON.stringify(now, null, 1) + '\n');
  const was = JSON.parse(readFileSync(file, 'utf8')) as SolverEvidence;

  it('DOPRI5 takes exactly the steps of dopri5.f on the Arenstorf orbit, as published', () => {
    for (const a of now.arenstorf) expect(a.ours).toEqual(a.fortran);
    expect(now.arenstorf).toEqual(was.arenstorf);
  });

  it('the undamped demos conserve energy to 1e-8 of the largest kinetic energy, as published', () => {
    expect(now.energy.map((e) => e.demo)).toEqual(was.energy.map((e) => e.demo));
    now.energy.forEach((e, i) => {
      expect(e.drift, e.demo).toBeLessThan(1e-8);
      expect(sameError(e.drift, was.energy[i].drift), `${e.demo}: ${e.drift} now, ${was.energy[i].drift} published`).toBe(true);
    });
  });

  it('the beam roots agree with the literature to its 9 digits, as published', () => {
    for (const b of now.beam) expect(Math.abs(b.ours - b.literature) / b.literature, `${b.bc} mode ${b.mode}`).toBeLessThan(5e-9);
    expect(now.beam).toEqual(was.beam);
  });
});
