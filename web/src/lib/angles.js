// Relative angles theta are in [0, 360) deg (Planet Eq. 1; positive ahead of the reference). A line chart of them
// would jump from 359 to 0 where a satellite crosses the reference, so the chart shows theta on a window of 360 deg
// whose cut lies in the widest gap of the data (no satellite and no slot there), and breaks a line where it still
// wraps.
export function wrap360(deg) {
  const r = deg % 360;
  return r < 0 ? r + 360 : r;
}

/// The lower end c of the display window [c, c + 360): the middle of the widest empty arc of `angles`.
export function displayCut(angles) {
  const a = angles.filter(Number.isFinite).map(wrap360).sort((x, y) => x - y);
  if (a.length === 0) return 0;
  let best = 360 - a[a.length - 1] + a[0];
  let cut = wrap360(a[a.length - 1] + best / 2);
  for (let k = 1; k < a.length; ++k) {
    const gap = a[k] - a[k - 1];
    if (gap > best) {
      best = gap;
      cut = a[k - 1] + gap / 2;
    }
  }
  // Prefer the conventional [0, 360) or [-180, 180) when they cut through empty space too.
  for (const c of [0, 180]) {
    const inGap = a.every((x) => Math.abs(wrap360(x - c + 180) - 180) > Math.min(best / 4, 20));
    if (inGap) return c === 180 ? -180 : 0;
  }
  return cut > 180 ? cut - 360 : cut;
}

export function toWindow(deg, cut) {
  return wrap360(deg - cut) + cut;
}

/// [[t, theta], ...] in the window, with null points where consecutive samples jump by more than 180 deg.
export function windowedSeries(points, cut) {
  const out = [];
  let prev = null;
  for (const [t, deg] of points) {
    if (!Number.isFinite(deg)) continue;
    const v = toWindow(deg, cut);
    if (prev !== null && Math.abs(v - prev) > 180) out.push([t, null]);
    out.push([t, v]);
    prev = v;
  }
  return out;
}
