/** The machine a result came from, so figures from different runs are never compared blindly. */
import { cpus, loadavg, platform, release, totalmem } from 'node:os';

export interface Machine {
  cpu: string;
  cores: number;
  memoryGB: number;
  os: string;
  node: string;
  chromium: string;
  /** 1-minute load average at the start and the end of the run (the machine is shared). */
  loadStart: number;
  loadEnd?: number;
  /** The calibration solve (calibration.ts) at the start and the end, ms. */
  calibrationStart?: number;
  calibrationEnd?: number;
}

export function machine(chromium: string): Machine {
  const c = cpus();
  return {
    cpu: c[0]?.model.trim() ?? 'unknown',
    cores: c.length,
    memoryGB: Math.round((totalmem() / 2 ** 30) * 10) / 10,
    os: `${platform()} ${release()}`,
    node: process.version,
    chromium,
    loadStart: Math.round(loadavg()[0] * 100) / 100,
  };
}

export function currentLoad(): number {
  return Math.round(loadavg()[0] * 100) / 100;
}
