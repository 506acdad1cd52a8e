// Types for odex 2.0.4 (the package ships only its .ts source, which fails a strict check): the subset we use.
export type Derivative = (x: number, y: number[]) => number[];
export type OutputFunction = (
  nr: number,
  xold: number,
  x: number,
  y: number[],
  dense?: (c: number, x: number) => number,
) => boolean | void;
export enum Outcome { Converged, MaxStepsExceeded, EarlyReturn }
export class Solver {
  constructor(n: number);
  n: number;
  maxSteps: number;
  initialStepSize: number;
  maxStepSize: number;
  denseOutput: boolean;
  relativeTolerance: number | number[];
  absoluteTolerance: number | number[];
  solve(f: Derivative, x: number, y0: number[], xend: number, solOut?: OutputFunction): {
    y: number[]; outcome: Outcome; nStep: number; xEnd: number; nAccept: number; nReject: number; nEval: number;
  };
  grid(dt: number, out: (x: number, y: number[]) => boolean | void): OutputFunction;
}
