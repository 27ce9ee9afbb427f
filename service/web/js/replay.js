// Replay of a finished run from its stored trace, at 1×, 10× or as fast as the page draws,
// with a scrubber over its events (the vehicle follows the flown path by mission time).
export class Replay {
  /// apply(event) feeds the views, reset() clears them, at(t) places the vehicle at time t.
  constructor(bar, scrubber, time, { reset, apply, at, done }) {
    this.bar = bar;
    this.scrubber = scrubber;
    this.time = time;
    this.hooks = { reset, apply, at, done };
    this.events = [];
    this.next = 0;
    this.timer = null;
    for (const b of bar.querySelectorAll('button[data-speed]'))
      b.onclick = () => this.play(Number(b.dataset.speed));
    bar.querySelector('#replay-stop').onclick = () => this.stop();
    scrubber.oninput = () => this.seek(Number(scrubber.value));
  }

  load(events) {
    this.stop();
    this.events = events;
    this.next = events.length;
    this.scrubber.max = String(events.length);
    this.scrubber.value = String(events.length);
    this.bar.hidden = events.length === 0;
    this.show_time();
  }

  now() {
    return this.next > 0 ? this.events[this.next - 1].t : 0;
  }

  show_time() {
    const end = this.events.length ? this.events[this.events.length - 1].t : 0;
    this.time.textContent = `${this.now().toFixed(2)} / ${end} s · event ${this.next} of ${this.events.length}`;
    this.scrubber.value = String(this.next);
  }

  /// Views as they were after the first `n` events.
  seek(n) {
    this.hooks.reset();
    this.next = 0;
    while (this.next < n) this.hooks.apply(this.events[this.next++], false);
    this.hooks.at(this.now(), true);
    this.show_time();
  }

  /// speed: mission seconds per wall second (0: as fast as the page draws).
  play(speed) {
    this.stop();
    if (this.next >= this.events.length) this.seek(0);
    let clock = this.now();
    let last = performance.now();
    const tick = () => {
      const wall = performance.now();
      clock = speed > 0 ? clock + (speed * (wall - last)) / 1000 : Infinity;
      last = wall;
      let budget = speed > 0 ? Infinity : 200;  // max: 200 events a frame
      while (this.next < this.events.length && this.events[this.next].t <= clock && budget-- > 0)
        this.hooks.apply(this.events[this.next++], true);
      this.hooks.at(speed > 0 ? Math.min(clock, this.events[this.events.length - 1].t) : this.now(), false);
      this.show_time();
      if (this.next < this.events.length) this.timer = requestAnimationFrame(tick);
      else { this.timer = null; this.hooks.done(); }
    };
    this.timer = requestAnimationFrame(tick);
  }

  stop() {
    if (this.timer !== null) cancelAnimationFrame(this.timer);
    this.timer = null;
  }

  playing() {
    return this.timer !== null;
  }
}
