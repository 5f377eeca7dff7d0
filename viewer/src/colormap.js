// The colour scale of vertex costs: a perceptually ordered ramp (dark blue ->
// teal -> green -> yellow, close to matplotlib's viridis), given as sRGB control
// points so the legend (CSS) and the 3D points (three.js, linear) agree.
const STOPS = [
  [0.0, [0.267, 0.005, 0.329]],
  [0.25, [0.229, 0.322, 0.546]],
  [0.5, [0.128, 0.567, 0.551]],
  [0.75, [0.369, 0.789, 0.383]],
  [1.0, [0.993, 0.906, 0.144]],
];

/// sRGB colour [r, g, b] in 0..1 for u in 0..1 (clamped).
export function rampColor(u) {
  const x = Math.min(1, Math.max(0, Number.isFinite(u) ? u : 0));
  for (let i = 1; i < STOPS.length; ++i) {
    const [u1, c1] = STOPS[i];
    if (x <= u1) {
      const [u0, c0] = STOPS[i - 1];
      const s = (x - u0) / (u1 - u0);
      return [0, 1, 2].map((k) => c0[k] + s * (c1[k] - c0[k]));
    }
  }
  return STOPS[STOPS.length - 1][1].slice();
}

/// A CSS linear-gradient of the ramp, left (low) to right (high).
export function cssGradient() {
  const parts = STOPS.map(([u, c]) => `rgb(${c.map((v) => Math.round(v * 255)).join(',')}) ${u * 100}%`);
  return `linear-gradient(to right, ${parts.join(', ')})`;
}

/// Maps a value in [lo, hi] to 0..1; a degenerate range maps everything to 0.
export function normalizer(lo, hi) {
  const span = hi - lo;
  return span > 0 ? (v) => (v - lo) / span : () => 0;
}
