// The panels of a fleet, shared by the dashboard (data from the API) and the simulation reports (data from the
// CLI's files): each takes normalised data and returns a panel with its chart, or with a message saying what is
// missing and why (never an empty chart).
import { freshnessOption } from '../charts/freshness.js';
import { mountChart } from '../charts/echarts.js';
import { linesOption } from '../charts/lines.js';
import { polarOption } from '../charts/polar.js';
import { thetaOption } from '../charts/theta.js';
import { timelineOption } from '../charts/timeline.js';
import { el, fmt, notice, panel, table } from '../lib/dom.js';
import { formatUtc, formatUtcDate, parseUtc } from '../lib/time.js';

function hasData(s) {
  return ['past', 'estimates', 'predicted'].some((k) => s[k] && s[k].length);
}

/// satellites: [{name, index, reference, past, estimates, predicted, slots}]; missing: names without OD;
/// emptyText: why nothing is there.
export function thetaPanels({ satellites, markers = [], missingText = '', emptyText, note = '' }) {
  const drawn = satellites.filter(hasData);
  const missing = satellites.filter((s) => !hasData(s)).map((s) => s.name);
  const missingNotice = missing.length
    ? notice('no-data', `No OD for ${missing.join(', ')}:`, missingText || 'not plotted.')
    : null;
  if (!drawn.length) {
    const msg = notice('no-data', 'No relative angles to show:', emptyText);
    return [panel('theta', 'Relative angle theta vs slots', msg), panel('polar', 'Polar view (angle = theta, radius = time)',
      notice('no-data', 'No relative angles to show:', emptyText))];
  }
  const refs = drawn.filter((s) => s.reference).map((s) => s.name);
  const theta = panel('theta', 'Relative angle theta vs slots (Planet Fig. 11)',
    el('p', { class: 'note' }, note || `theta of each satellite relative to ${refs.length ? refs.join(', ') : 'the reference'}` +
      ' (positive ahead): solid = from OD, diamonds = per-cycle fits, dashed = predicted by the plan, dotted = assigned slot.'),
    missingNotice,
    mountChart('theta', thetaOption({ satellites: drawn, markers }), { height: 380, meta: { satellites: drawn.map((s) => s.name),
      slotted: drawn.filter((s) => s.slots && s.slots.length).map((s) => s.name) }, label: 'relative angle theta over time per satellite' }));
  const polar = panel('polar', 'Polar view (Planet Fig. 14): angle = theta, radius = time',
    missingNotice ? missingNotice.cloneNode(true) : null,
    mountChart('polar', polarOption({ satellites: drawn }), { height: 420, meta: { satellites: drawn.map((s) => s.name) },
      label: 'relative angle theta in polar form' }));
  return [theta, polar];
}

/// windows: the command windows; contacts, uplinks, blackouts: the operations overlays (charts/timeline.js), optional.
export function timelinePanel({ rows, windows, from, to, now, emptyText, note, contacts = [], uplinks = [], blackouts = [],
  contactSpan = null }) {
  const title = 'Commanded modes (high-drag windows; low drag elsewhere), contacts, uplinks and blackouts';
  if (!rows.length) return panel('commands', title, notice('no-data', 'No satellites:', emptyText));
  const ops = contacts.length + uplinks.length + blackouts.length;
  if (!windows.length && !ops) {
    return panel('commands', title, notice('no-data', 'No command windows in this range:', emptyText));
  }
  return panel('commands', title, note ? el('p', { class: 'note' }, note) : null,
    windows.length ? null : notice('no-data', 'No command windows in this range:', emptyText),
    mountChart('commands', timelineOption({ rows, windows, from, to, now, contacts, uplinks, blackouts }), { height: 70 + 34 * rows.length,
      meta: { from, to, windows: windows.map((w) => ({ satellite: w.satellite, start: w.start, end: w.end, kind: w.kind })),
        contacts: contacts.length, contacts_from: contactSpan && contactSpan.from, contacts_to: contactSpan && contactSpan.to,
        uplinks: uplinks.map((u) => u.satellite), blackouts: blackouts.length },
      label: 'timeline of commanded modes, contacts, uplinks and blackouts per satellite' }));
}

/// The plan in force's close-approach screening (issue 24): approaches [{satellites, epoch, distance_m, radial_m,
/// along_track_m, cross_track_m}] below threshold_m, the pairs' minima; uplinks [{satellite, station, rise, set,
/// effective}] or missed; null screen: the plan was not screened.
export function operationsPanel({ screen, uplinks, missed, emptyText }) {
  const body = [];
  if (!screen) {
    body.push(notice('no-data', 'No close-approach screening:', emptyText));
  } else {
    const n = screen.approaches.length;
    body.push(el('p', { class: 'note' }, `Plan version ${screen.plan_version} screened from ${formatUtc(parseUtc(screen.from))} to ${
      formatUtc(parseUtc(screen.to))}: ${n} approach(es) below ${fmt(screen.threshold_m, 0, 'm')}; closest pair distance ${
      fmt(screen.min_separation_m, 0, 'm')}.`));
    if (n) {
      body.push(notice('warning', `${n} close approach(es) below ${fmt(screen.threshold_m, 0, 'm')}:`,
        'check the pairs before the upload (distance with its radial / along-track / cross-track parts).'));
      body.push(table(['pair', 'time (UTC)', 'distance', 'radial', 'along-track', 'cross-track'],
        screen.approaches.map((a) => [a.satellites.join(' / '), formatUtc(parseUtc(a.epoch)), fmt(a.distance_m, 0, 'm'),
          fmt(a.radial_m, 0, 'm'), fmt(a.along_track_m, 0, 'm'), fmt(a.cross_track_m, 0, 'm')]), { class: 'approaches' }));
    }
    const closest = [...(screen.pair_minima || [])].sort((a, b) => a.distance_m - b.distance_m).slice(0, 8);
    if (closest.length) {
      body.push(el('details', { open: !n }, el('summary', {}, `Closest pairs over the span (${closest.length} of ${screen.pair_minima.length})`),
        table(['pair', 'time (UTC)', 'distance'], closest.map((m) => [m.satellites.join(' / '), formatUtc(parseUtc(m.epoch)),
          (m.lower_bound ? '> ' : '') + fmt(m.distance_m, 0, 'm')]), { class: 'pair-minima' })));
    }
  }
  if (uplinks.length || missed.length) {
    if (missed.length) {
      body.push(notice('warning', `No uplink contact for ${missed.join(', ')}:`,
        'the plan in force did not reach them; they fly their on-board commands.'));
    }
    body.push(table(['satellite', 'station', 'pass (UTC)', 'new commands in force from (UTC)'],
      uplinks.map((u) => [u.satellite, u.station, `${formatUtc(u.rise)} - ${formatUtc(u.set)}`, formatUtc(u.effective)]),
      { class: 'uplinks' }));
  }
  return panel('operations', 'Operations: close approaches and uplinks of the plan in force', ...body);
}

/// series: [{name, index, data: [[t, thetaddot]]}]
export function authorityPanel({ series, emptyText, note }) {
  const title = 'Control authority theta-ddot over the horizon';
  const drawn = series.filter((s) => s.data.length);
  if (!drawn.length) return panel('authority', title, notice('no-data', 'No control authority:', emptyText));
  return panel('authority', title, note ? el('p', { class: 'note' }, note) : null,
    mountChart('authority', linesOption({ series: drawn.map((s) => ({ ...s, id: `${s.name}/authority` })),
      yName: 'theta-ddot [deg/day^2]', label: 'theta-ddot', unit: 'deg/day^2', digits: 5 }), { meta: { satellites: drawn.map((s) => s.name) } }));
}

/// series: [{name, index, low: [[t, bc]], high: [[t, bc]]}]
export function bcPanel({ series, emptyText, note }) {
  const title = 'Ballistic-coefficient estimates (solid: low drag BC_L, dashed: high drag BC_H)';
  const lines = [];
  for (const s of series) {
    if (s.low.length) lines.push({ id: `${s.name}/BC_L`, name: s.name, index: s.index, data: s.low, step: 'end' });
    if (s.high.length) lines.push({ id: `${s.name}/BC_H`, name: s.name, index: s.index, data: s.high, step: 'end', dash: [6, 4] });
  }
  if (!lines.length) return panel('bc', title, notice('no-data', 'No BC estimates:', emptyText));
  return panel('bc', title, note ? el('p', { class: 'note' }, note) : null,
    mountChart('bc', linesOption({ series: lines, yName: 'BC [kg/m^2]', label: 'BC', unit: 'kg/m^2', digits: 2 }),
      { meta: { satellites: series.map((s) => s.name) } }));
}

/// rows: [{satellite, age_s, status, latest_epoch_ms}]
export function freshnessChart({ rows, limitS }) {
  const withOd = rows.filter((r) => Number.isFinite(r.age_s));
  if (!withOd.length) return notice('no-data', 'No OD received for any satellite of this fleet.', 'Post OD to POST /api/v1/ephemerides.');
  return mountChart('od-freshness', freshnessOption({ rows: withOd, limitS }), { height: 60 + 30 * withOd.length,
    meta: { satellites: withOd.map((r) => r.satellite) }, label: 'age of the latest OD per satellite' });
}

/// Generic: a line chart panel or a message.
export function linesPanel(id, title, { series, yName, label, unit, digits = 3, emptyText, note, markers = [], yExtra = {} }) {
  const drawn = series.filter((s) => s.data.length);
  if (!drawn.length) return panel(id, title, notice('no-data', `No ${label} data:`, emptyText));
  return panel(id, title, note ? el('p', { class: 'note' }, note) : null,
    mountChart(id, linesOption({ series: drawn, yName, label, unit, digits, markers, yExtra }), { meta: { series: drawn.map((s) => s.name) } }));
}

const STATUS_WORDS = {
  converged: ['converged', 'good', 'every pair of satellites reaches its slot within the planning horizon.'],
  beyond_horizon: ['beyond the planning horizon', 'warn',
    'some pair reaches its slot only after the horizon; the time past it assumes the last authority is held.'],
  unreachable: ['unreachable with the current authority', 'bad',
    'some pair cannot reach its slot within the cap (10 horizons); the values shown are the cap, not a prediction.'],
};

const finite = (v) => typeof v === 'number' && Number.isFinite(v);
const days = (s) => fmt(s / 86400, 1, 'd');

/// The interval of a plan, or null when it carries none (older plans, runners without one: lqr, test doubles).
export function phasingInterval(p) {
  if (!p || !finite(p.p10_s) || !finite(p.p50_s) || !finite(p.p90_s)) return null;
  return { p10_s: p.p10_s, p50_s: p.p50_s, p90_s: p.p90_s, status: p.status || null };
}

/// "12.3 d (2026-05-01)": a time from the cycle epoch, as days and as the UTC date it lands on.
function dayAndDate(epochMs, s, cls) {
  return el('span', { class: cls, dataset: { seconds: String(s), days: (s / 86400).toFixed(1) } },
    `day ${(s / 86400).toFixed(1)}`, ` (${formatUtcDate(epochMs + s * 1000)})`);
}

/// The predicted phasing time of the plan in force with its P10-P90 interval and status, the re-entry warning, the
/// satellites' remaining lifetimes, and the interval over the fleet's cycles (issue 21).
/// plan: {plan_version, runner, cycle_epoch_ms, phasing_time_s, p10_s, p50_s, p90_s, status, message,
///   reentry_before_phasing, lifetime: {remaining_lifetime_s: {sat: s|null}, earliest_reentry_s, earliest_reentry_satellite},
///   duty_trade: [{reference_duty, in_force, p10_s, p50_s, p90_s, altitude_loss_m, earliest_reentry_s, reentry_before_phasing}]}
///   or null (no plan: emptyText says why); history: [{version, cycle_epoch_ms, runner, p10_s, p50_s, p90_s, status}].
export function phasingPanel({ plan, history = [], emptyText, note = '' }) {
  const title = 'Predicted phasing time (P50 with its P10-P90 interval)';
  if (!plan) return panel('phasing', title, notice('no-data', 'No prediction:', emptyText));
  const body = [];
  const epoch = plan.cycle_epoch_ms;
  const interval = phasingInterval(plan);
  const lt = plan.lifetime || {};
  if (plan.reentry_before_phasing) {
    const who = lt.earliest_reentry_satellite || 'a satellite';
    const when = finite(lt.earliest_reentry_s) ? ` on day ${(lt.earliest_reentry_s / 86400).toFixed(1)} (${
      formatUtcDate(epoch + lt.earliest_reentry_s * 1000)})` : '';
    body.push(el('div', { class: 'notice notice-failed alarm', role: 'alert', dataset: { message: 'reentry-before-phasing',
      satellite: lt.earliest_reentry_satellite || '', reentrySeconds: finite(lt.earliest_reentry_s) ? String(lt.earliest_reentry_s) : '' } },
      el('strong', {}, 'RE-ENTRY BEFORE PHASING: '),
      el('span', {}, `${who} re-enters${when} at its planned duty, before the fleet is phased${interval ? ` (P90 day ${
        (interval.p90_s / 86400).toFixed(1)})` : ''}.`)));
  }
  const facts = [['plan', `version ${plan.plan_version} (runner ${plan.runner}), cycle epoch ${formatUtc(epoch)}`]];
  if (!interval) {
    body.push(el('div', { class: 'notice notice-no-data', role: 'status', dataset: { message: 'no-interval' } },
      el('strong', {}, 'No interval for this plan:'),
      el('span', {}, ` its runner (${plan.runner}) gives no P10/P50/P90 phasing-time prediction${
        finite(plan.phasing_time_s) ? '; only the point estimate below' : ''}.`)));
  } else {
    const [words, kind, explain] = STATUS_WORDS[interval.status] || [interval.status || 'unknown', 'neutral', ''];
    facts.push(['completion (P50)', el('span', { class: 'p50' }, dayAndDate(epoch, interval.p50_s, 'quantile'),
      ' after the cycle epoch')]);
    facts.push(['interval (P10 - P90)', el('span', { class: 'interval' }, dayAndDate(epoch, interval.p10_s, 'quantile p10'), ' to ',
      dayAndDate(epoch, interval.p90_s, 'quantile p90'), `, width ${days(interval.p90_s - interval.p10_s)}`)]);
    facts.push(['status', el('span', { class: 'phasing-status', dataset: { status: interval.status || '' } },
      el('span', { class: `badge badge-${kind}` }, words), explain ? ` ${explain}` : '')]);
    if (plan.message) facts.push(['prediction', plan.message]);
  }
  facts.push(['point estimate', finite(plan.phasing_time_s)
    ? [dayAndDate(epoch, plan.phasing_time_s, 'point'), ' (the command generator\'s own, without interval)']
    : 'none (the plan did not bring every pair in within its horizon)']);
  const sats = Object.entries(lt.remaining_lifetime_s || {});
  if (finite(lt.earliest_reentry_s)) {
    facts.push(['earliest re-entry', [`${lt.earliest_reentry_satellite || '-'}, `, dayAndDate(epoch, lt.earliest_reentry_s, 'reentry')]]);
  }
  body.push(el('dl', { class: 'facts phasing-facts' }, facts.map(([k, v]) => [el('dt', {}, k), el('dd', {}, v)])));
  if (sats.length) {
    body.push(el('details', {}, el('summary', {}, 'Remaining lifetime per satellite at its planned duty'),
      table(['satellite', 'remaining lifetime', 're-entry (UTC date)'], sats.map(([sat, s]) => [sat,
        finite(s) ? days(s) : 'no decay modelled', finite(s) ? formatUtcDate(epoch + s * 1000) : '-']), { class: 'lifetimes' })));
  }
  // The phasing-time / altitude trade over the law's base duty (switching feedback): the operator's setting
  // reference_duty chooses.
  const trade = (plan.duty_trade || []).filter((o) => finite(o.p50_s));
  if (trade.length) {
    body.push(el('details', { open: plan.reentry_before_phasing ? true : undefined },
      el('summary', {}, 'Phasing time against altitude: the law\'s base duty (fleet setting reference_duty)'),
      table(['base duty', 'completion (P50)', 'P10 - P90', 'altitude lost by the P50', 'earliest re-entry'],
        trade.map((o) => [
          el('span', { class: 'trade-duty', dataset: { duty: String(o.reference_duty), inForce: o.in_force ? '1' : '0' } },
            `${o.reference_duty.toFixed(2)}${o.in_force ? ' (in force)' : ''}`),
          el('span', { class: 'trade-p50', dataset: { seconds: String(o.p50_s) } }, days(o.p50_s)),
          `${days(o.p10_s)} - ${days(o.p90_s)}`,
          `${(o.altitude_loss_m / 1000).toFixed(1)} km`,
          finite(o.earliest_reentry_s) ? [`day ${(o.earliest_reentry_s / 86400).toFixed(1)}`,
            o.reentry_before_phasing ? el('strong', { class: 'trade-reentry' }, ' before phasing') : ''] : 'no decay modelled',
        ]), { class: 'duty-trade' })));
  }
  // The interval over the cycles: does it narrow?
  const withInterval = history.map((h) => ({ ...h, interval: phasingInterval(h) })).filter((h) => h.interval && finite(h.cycle_epoch_ms));
  const chartTitle = 'Predicted phasing time per cycle (days from each cycle epoch)';
  if (!withInterval.length) {
    body.push(notice('no-data', `${chartTitle}:`, history.length
      ? `none of the ${history.length} plan(s) listed carries an interval.${note ? ` ${note}` : ''}` : `no plan history.${note ? ` ${note}` : ''}`));
  } else {
    const line = (q, colour, dash, width) => ({ id: `phasing-${q}`, name: q.toUpperCase(), colour, dash, width,
      symbol: true, data: withInterval.map((h) => [h.cycle_epoch_ms, h.interval[`${q}_s`] / 86400]) });
    body.push(el('p', { class: 'note' }, `${chartTitle}: ${withInterval.length} of ${history.length} plan(s) carry an interval. ` +
      'A consistent prediction falls by one day per day of campaign; a band that narrows from cycle to cycle is one that ' +
      'grows more certain.' + (note ? ` ${note}` : '')));
    body.push(mountChart('phasing-history', linesOption({
      series: [line('p90', '#D55E00', 'dashed', 1.5), line('p50', '#0072B2', 'solid', 2.5), line('p10', '#009E73', 'dashed', 1.5)],
      yName: 'phasing time [d]', label: 'phasing time', unit: 'd', digits: 1, xName: 'cycle epoch (UTC)',
    }), { height: 300, meta: { versions: withInterval.map((h) => h.version), statuses: withInterval.map((h) => h.interval.status),
      cycle_epochs: withInterval.map((h) => h.cycle_epoch_ms) }, label: 'P10, P50 and P90 of the predicted phasing time per cycle' }));
  }
  return panel('phasing', title, ...body);
}
