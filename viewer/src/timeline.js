// The timeline: one clock (seconds) that every animated layer follows. A layer
// adds a track {duration, update(t)}; the timeline's duration is the longest
// track's. Markers (e.g. the grasp switches of a manipulation plan) are ticks above
// the slider; bands (the labelled segments of a plan) lie under it. Play/pause, the
// slider and the speed menu are the page's controls.
export class Timeline {
  constructor(ui, onChange) {
    this.ui = ui; // {root, play, slider, speed, clock, markers, bands}
    this.onChange = onChange;
    this.tracks = [];
    this.markers = [];
    this.bands = [];
    this.t = 0;
    this.playing = false;
    this.speed = 1;
    ui.play.addEventListener('click', () => this.toggle());
    ui.slider.addEventListener('input', () => {
      this.pause();
      this.setTime(Number(ui.slider.value));
    });
    ui.speed.addEventListener('change', () => {
      this.speed = Number(ui.speed.value) || 1;
    });
  }

  get duration() {
    return this.tracks.reduce((d, track) => Math.max(d, track.duration), 0);
  }

  addTrack(track) {
    this.tracks.push(track);
    this.ui.root.classList.toggle('hidden', !(this.duration > 0));
    this.ui.slider.max = String(this.duration);
    this.setTime(this.t);
  }

  /// A tick on the timeline at time t [s] with a tooltip.
  addMarker(t, label) {
    const d = this.duration;
    const el = document.createElement('div');
    el.className = 'marker';
    el.title = label;
    el.style.left = `${d > 0 ? (100 * t) / d : 0}%`;
    this.ui.markers.appendChild(el);
    this.markers.push({ t, label, el });
  }

  /// A band under the slider from t0 to t1 [s], coloured, with its label inside
  /// (shown when it fits) and as tooltip.
  addBand(t0, t1, label, color, title = label) {
    const d = this.duration;
    const el = document.createElement('div');
    el.className = 'band';
    el.title = title;
    el.textContent = label;
    el.style.left = `${d > 0 ? (100 * t0) / d : 0}%`;
    el.style.width = `${d > 0 ? (100 * Math.max(0, t1 - t0)) / d : 0}%`;
    el.style.background = color;
    this.ui.bands.classList.remove('hidden');
    this.ui.bands.appendChild(el);
    this.bands.push({ t0, t1, label, el });
  }

  setTime(t) {
    const d = this.duration;
    this.t = Math.min(d, Math.max(0, Number.isFinite(t) ? t : 0));
    for (const track of this.tracks) track.update(this.t);
    this.ui.slider.value = String(this.t);
    this.ui.clock.textContent = `${this.t.toFixed(2)} / ${d.toFixed(2)} s`;
    this.onChange?.(this.t);
  }

  play() {
    if (!(this.duration > 0)) return;
    if (this.t >= this.duration) this.setTime(0);
    this.playing = true;
    this.ui.play.textContent = 'Pause';
  }

  pause() {
    this.playing = false;
    this.ui.play.textContent = 'Play';
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  /// Advances the clock by dt seconds of wall time when playing; stops at the end.
  tick(dt) {
    if (!this.playing) return;
    const next = this.t + dt * this.speed;
    this.setTime(next);
    if (next >= this.duration) this.pause();
  }
}
