/**
 * The animation clock: advances the scrubber time while playing, at a chosen speed, looping or stopping at
 * the end; pauses while the tab is hidden. Time only looks the trajectory up; it never solves.
 */
export interface Clock {
  playing(): boolean;
  play(): void;
  pause(): void;
  setSpeed(s: number): void;
  setLoop(on: boolean): void;
  speed(): number;
  loop(): boolean;
}

export interface ClockHost {
  /** Current time and the last solved time. */
  now(): number;
  end(): number;
  /** Simulated seconds per wall second at 1× (1 for real time). */
  rate(): number;
  advance(t: number): void;
  stopped(): void;
}

export function createClock(host: ClockHost): Clock {
  let playing = false;
  let speed = 1;
  let loop = true;
  let last = 0;
  let raf = 0;
  const tick = (ts: number): void => {
    if (!playing) return;
    const dt = Math.min((ts - last) / 1000, 0.1);
    last = ts;
    let t = host.now() + dt * speed * host.rate();
    const end = host.end();
    if (t >= end) {
      if (loop && end > 0) t = 0;
      else {
        t = end;
        playing = false;
        host.advance(t);
        host.stopped();
        return;
      }
    }
    host.advance(t);
    raf = requestAnimationFrame(tick);
  };
  const clock: Clock = {
    playing: () => playing,
    play() {
      if (playing) return;
      if (host.now() >= host.end()) host.advance(0);
      playing = true;
      last = performance.now();
      raf = requestAnimationFrame(tick);
    },
    pause() {
      playing = false;
      cancelAnimationFrame(raf);
    },
    setSpeed(s) { speed = s; },
    setLoop(on) { loop = on; },
    speed: () => speed,
    loop: () => loop,
  };
  let resumeOnShow = false;
  document.addEventListener('visibilitychange', () => {
    if (document.hidden && playing) { resumeOnShow = true; clock.pause(); host.stopped(); }
    else if (!document.hidden && resumeOnShow) { resumeOnShow = false; clock.play(); host.stopped(); }
  });
  return clock;
}
