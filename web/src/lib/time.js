// Epochs at the edges are ISO-8601 UTC strings; inside the front end they are milliseconds since 1970 (UTC), which is
// what the chart time axes take. Everything shown is UTC and says so.
export const MS_PER_DAY = 86400000;

export function parseUtc(text) {
  if (text === null || text === undefined || text === '') return NaN;
  let s = String(text).trim();
  // "2016-06-22T00:00:00Z", "...00.000Z", or without the Z (UTC by this project's convention).
  if (!/[zZ]$|[+-]\d\d:\d\d$/.test(s)) s += 'Z';
  return Date.parse(s);
}

function pad(n, w = 2) {
  return String(n).padStart(w, '0');
}

/// "2026-12-13 07:08:04 UTC" (or with minutes only).
export function formatUtc(ms, { seconds = true, suffix = true } = {}) {
  if (!Number.isFinite(ms)) return '-';
  const d = new Date(ms);
  const text = `${d.getUTCFullYear()}-${pad(d.getUTCMonth() + 1)}-${pad(d.getUTCDate())} ${pad(d.getUTCHours())}:` +
    `${pad(d.getUTCMinutes())}${seconds ? `:${pad(d.getUTCSeconds())}` : ''}`;
  return suffix ? `${text} UTC` : text;
}

export function formatUtcDate(ms) {
  if (!Number.isFinite(ms)) return '-';
  const d = new Date(ms);
  return `${d.getUTCFullYear()}-${pad(d.getUTCMonth() + 1)}-${pad(d.getUTCDate())}`;
}

/// A duration for people: "3.2 h", "2.4 d", "45 min", "12 s".
export function formatDuration(seconds) {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds)) return '-';
  const a = Math.abs(seconds);
  const sign = seconds < 0 ? '-' : '';
  if (a < 120) return `${sign}${a.toFixed(0)} s`;
  if (a < 7200) return `${sign}${(a / 60).toFixed(0)} min`;
  if (a < 3 * 86400) return `${sign}${(a / 3600).toFixed(1)} h`;
  return `${sign}${(a / 86400).toFixed(1)} d`;
}

/// Time-axis label formatter in UTC (the axes are set to useUTC as well).
export function axisTimeLabel(ms) {
  const d = new Date(ms);
  if (d.getUTCHours() === 0 && d.getUTCMinutes() === 0) return `${formatUtcDate(ms)}`;
  return `${pad(d.getUTCHours())}:${pad(d.getUTCMinutes())}\n${pad(d.getUTCMonth() + 1)}-${pad(d.getUTCDate())}`;
}
