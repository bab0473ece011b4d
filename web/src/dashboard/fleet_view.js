// The fleet view: what a night-shift operator looks at first (did the last cycle run, is every satellite's OD fresh,
// is the plan in force a real one, when will the fleet be phased and how sure is that), then theta against the slots
// (past and predicted), the command timeline, the control authority and the BC estimates, the cycle history.
import { authorityPanel, bcPanel, freshnessChart, operationsPanel, phasingPanel, thetaPanels, timelinePanel } from '../panels/fleet_panels.js';
import { el, fmt, notice, panel, table } from '../lib/dom.js';
import { formatDuration, formatUtc, MS_PER_DAY, parseUtc } from '../lib/time.js';
import { gather, q } from './api.js';

let commandRangeDays = 8;

function badge(status) {
  const kind = { succeeded: 'good', fresh: 'good', refused: 'bad', failed: 'bad', stale: 'bad', none: 'bad',
    cancelled: 'warn', running: 'warn', queued: 'warn', disabled: 'neutral' }[status] || 'neutral';
  return el('span', { class: `badge badge-${kind}`, dataset: { status } }, status);
}

function cyclePanel(fleet, cycles, running) {
  const items = [];
  const last = fleet.last_cycle;
  if (running) {
    items.push(notice('running', `A cycle is running (job ${running.id}, ${running.status}).`,
      running.progress && running.progress.stage ? `Stage: ${running.progress.stage}.` : ''));
  }
  if (!last) {
    items.push(notice('no-data', 'No cycle has run yet.', `The daily cycle runs at ${fleet.cycle_utc} UTC, or on demand (POST /api/v1/fleets/${fleet.name}/cycles).`));
  } else if (last.status === 'refused') {
    const stale = /stale OD/i.test(last.message);
    items.push(el('div', { class: 'notice notice-warning alarm', role: 'alert', dataset: { message: stale ? 'stale-od' : 'refused' } },
      el('strong', {}, stale ? `Last cycle REFUSED: stale OD - no new commands were made.` : 'Last cycle REFUSED.'),
      el('span', {}, ` ${formatUtc(parseUtc(last.cycle_epoch))}: ${last.message}`)));
  } else if (last.status === 'failed' || last.status === 'cancelled') {
    items.push(el('div', { class: 'notice notice-failed alarm', role: 'alert', dataset: { message: 'cycle-failed' } },
      el('strong', {}, `Last cycle ${last.status.toUpperCase()}.`), el('span', {}, ` ${formatUtc(parseUtc(last.cycle_epoch))}: ${last.message}`)));
  }
  const plan = fleet.plan_in_force;
  const facts = [
    ['last cycle', last ? [badge(last.status), ` ${formatUtc(parseUtc(last.cycle_epoch))} (${last.trigger}, ${fmt(last.duration_s, 1, 's')})`] : 'none'],
    ['daily cycle', `${fleet.cycle_utc} UTC`],
    ['plan in force', plan ? `version ${plan.version}, cycle epoch ${formatUtc(parseUtc(plan.cycle_epoch))}, runner ${plan.runner}, ${plan.commands} commands` : 'none'],
    ['slot plan', fleet.slots ? `${fleet.slots.kind}${fleet.slots.spacing_deg ? ` ${fleet.slots.spacing_deg} deg` : ''}${
      Array.isArray(fleet.slots.angles_deg) && fleet.slots.angles_deg.length ? ` [${fleet.slots.angles_deg.join(', ')}] deg` : ''} (version ${
      fleet.slots.version})` : 'none (equally spaced)'],
    ['reference', fleet.reference_satellite || 'first satellite / as planned'],
    ['OD age limit', formatDuration(fleet.od_max_age_s)],
  ];
  if (plan && plan.runner === 'test-double') {
    items.push(notice('warning', 'TEST DOUBLE runner:', 'the plan in force is a fixed pattern from the test doubles, not a control solution.'));
  }
  const history = cycles && cycles.length ? table(['cycle epoch (UTC)', 'trigger', 'status', 'duration', 'message'],
    cycles.slice(0, 12).map((c) => el('tr', { class: c.status !== 'succeeded' ? 'row-alert' : '' },
      el('td', {}, formatUtc(parseUtc(c.cycle_epoch))), el('td', {}, c.trigger), el('td', {}, badge(c.status)),
      el('td', {}, fmt(c.duration_s, 1, 's')), el('td', {}, c.message || ''))), { class: 'cycles' }) : null;
  return panel('status', `Fleet ${fleet.name} (${fleet.method})`, ...items,
    el('dl', { class: 'facts' }, facts.map(([k, v]) => [el('dt', {}, k), el('dd', {}, v)])),
    history ? el('details', { open: true }, el('summary', {}, 'Cycle history'), history) : null);
}

function freshnessPanel(freshness) {
  const rows = freshness.satellites.map((s) => ({ satellite: s.satellite, age_s: s.age_s, status: s.status,
    latest_epoch_ms: parseUtc(s.latest_epoch), state_vectors: s.state_vectors }));
  const stale = rows.filter((r) => r.status === 'stale' || r.status === 'none');
  return panel('od', 'OD freshness per satellite',
    stale.length ? notice('warning', `OD missing or stale for ${stale.map((r) => r.satellite).join(', ')}:`,
      `the next cycle refuses stale OD (limit ${formatDuration(freshness.od_max_age_s)}); a satellite without OD gets no commands and stays in safe low-drag mode.`) : null,
    table(['satellite', 'status', 'latest OD (UTC)', 'age', 'state vectors'], rows.map((r) => [r.satellite, badge(r.status),
      Number.isFinite(r.latest_epoch_ms) ? formatUtc(r.latest_epoch_ms) : 'no OD', formatDuration(r.age_s), String(r.state_vectors)]),
    { class: 'od-table' }),
    freshnessChart({ rows, limitS: freshness.od_max_age_s }));
}

function thetaData(fleet, hist, predictions, estimates) {
  const names = fleet.satellites.map((s) => s.name);
  const predicted = new Map();
  let predictedEnd = -Infinity;
  for (const p of predictions || []) {
    const pts = p.theta.map((s) => [parseUtc(s.t), s.theta_deg]);
    predicted.set(p.satellite, { pts, slot: p.slot_deg });
    if (pts.length) predictedEnd = Math.max(predictedEnd, pts[pts.length - 1][0]);
  }
  const histBy = new Map((hist ? hist.satellites : []).map((s) => [s.satellite, s]));
  const slotSteps = new Map();
  for (const p of estimates || []) {
    for (const [sat, deg] of Object.entries(p.slot_assignment || {})) {
      if (!slotSteps.has(sat)) slotSteps.set(sat, []);
      slotSteps.get(sat).push([parseUtc(p.cycle_epoch), deg]);
    }
  }
  return names.map((name, index) => {
    const h = histBy.get(name);
    const pr = predicted.get(name);
    let slots = slotSteps.get(name) || [];
    if (pr && Number.isFinite(pr.slot)) {
      slots = slots.length ? [...slots] : (pr.pts.length ? [[pr.pts[0][0], pr.slot]] : []);
      if (Number.isFinite(predictedEnd)) slots.push([predictedEnd, pr.slot]);
    }
    return {
      name, index, reference: h ? h.reference : name === (hist && hist.reference),
      past: h ? h.od.map((p) => [parseUtc(p.t), p.theta_deg]) : [],
      estimates: h ? h.estimates.map((e) => [parseUtc(e.t), e.theta_deg, e.theta_sigma_deg]) : [],
      predicted: pr ? pr.pts : [],
      slots,
    };
  });
}

/// GET .../blackouts of the plan in force: {blackouts: {satellites: {id: [{start, end, reason}]}}} -> a flat list.
function blackoutList(data) {
  const by = (data.blackouts && data.blackouts.satellites) || {};
  return Object.entries(by).flatMap(([satellite, list]) => (Array.isArray(list) ? list : []).map((b) => ({
    satellite, start: parseUtc(b.start), end: parseUtc(b.end), reason: b.reason })));
}

/// GET .../phasing-time -> the phasing panel's plan (null without a plan). The interval's fields are absent or null
/// for plans that carry none (older plans, lqr and test-double runners).
function phasingOf(res) {
  if (!res.ok) return null;
  const d = res.data;
  return { plan_version: d.plan_version, runner: d.runner, cycle_epoch_ms: parseUtc(d.cycle_epoch), phasing_time_s: d.phasing_time_s,
    p10_s: d.phasing_time_p10_s, p50_s: d.phasing_time_p50_s, p90_s: d.phasing_time_p90_s, status: d.phasing_time_status,
    message: d.phasing_time_message, reentry_before_phasing: Boolean(d.reentry_before_phasing), lifetime: d.lifetime || null,
    duty_trade: Array.isArray(d.duty_trade) ? d.duty_trade : [] };
}

/// GET .../estimate-history (every cycle plan, oldest first, the latest 200) -> the interval per cycle.
function phasingHistory(res) {
  if (!res.ok) return [];
  return res.data.plans.map((p) => ({ version: p.version, runner: p.runner, cycle_epoch_ms: parseUtc(p.cycle_epoch),
    p10_s: p.phasing_time_p10_s, p50_s: p.phasing_time_p50_s, p90_s: p.phasing_time_p90_s, status: p.phasing_time_status }));
}

export async function renderFleet(main, name) {
  const base = `/api/v1/fleets/${q(name)}`;
  const now = Date.now();
  const from = new Date(now - MS_PER_DAY).toISOString();
  const to = new Date(now + commandRangeDays * MS_PER_DAY).toISOString();
  // The span starts at the last 10-minute mark: the same request for 10 minutes of polls, answered from the
  // daemon's cache while no OD arrives.
  const contactFrom = Math.floor(now / 600000) * 600000;
  const contactSpan = { from: new Date(contactFrom).toISOString(),
    to: new Date(contactFrom + Math.min(2, commandRangeDays) * MS_PER_DAY).toISOString() };
  const r = await gather({
    fleet: base,
    cycles: `${base}/cycles?limit=20`,
    freshness: `${base}/od-freshness`,
    theta: `${base}/theta-history`,
    phasing: `${base}/phasing-time`,
    authority: `${base}/control-authority`,
    estimates: `${base}/estimate-history`,
    commands: `${base}/commands?from=${q(from)}&to=${q(to)}`,
    // Contacts over at most the next 2 days (each is a propagation of every satellite's OD on the daemon).
    contacts: `${base}/contacts?from=${q(contactSpan.from)}&to=${q(contactSpan.to)}`,
    uplink: `${base}/uplink`,
    blackouts: `${base}/blackouts`,
    approaches: `${base}/close-approaches?limit=1`,
    jobs: '/api/v1/jobs?status=running',
  });
  if (!r.fleet.ok) {
    main.append(notice('failed', `Fleet ${name}:`, r.fleet.error.message));
    return 30000;
  }
  const fleet = r.fleet.data;
  main.dataset.view = 'fleet';
  main.dataset.fleet = fleet.name;
  const running = r.jobs.ok ? r.jobs.data.jobs.find((j) => j.kind === 'cycle' && j.request && j.request.fleet === fleet.name) : null;
  const panels = [cyclePanel(fleet, r.cycles.ok ? r.cycles.data.cycles : [], running)];
  if (r.freshness.ok) panels.push(freshnessPanel(r.freshness.data));

  const noPlan = !r.phasing.ok;
  const noPlanText = noPlan ? (r.phasing.error.code === 'no_plan' ? 'no plan yet: run a cycle.' : r.phasing.error.message) : '';
  panels.push(phasingPanel({ plan: phasingOf(r.phasing), history: phasingHistory(r.estimates), emptyText: noPlanText,
    note: r.estimates.ok ? '' : `(history: ${r.estimates.error.message})` }));
  const sats = thetaData(fleet, r.theta.ok ? r.theta.data : null, r.phasing.ok ? r.phasing.data.predictions : [],
    r.estimates.ok ? r.estimates.data.plans : []);
  const markers = [{ t: now, label: 'now' }];
  if (fleet.plan_in_force) markers.push({ t: parseUtc(fleet.plan_in_force.cycle_epoch), label: `plan v${fleet.plan_in_force.version}` });
  const unmatched = r.theta.ok ? r.theta.data.satellites.filter((s) => s.unmatched > 0) : [];
  panels.push(...thetaPanels({
    satellites: sats, markers,
    missingText: 'no commands for them; they stay in safe low-drag mode until OD arrives.',
    emptyText: fleet.satellites.length ? 'no OD has been received for this fleet and there is no plan yet.' : 'the fleet has no satellites yet.',
    note: `theta relative to ${r.theta.ok && r.theta.data.reference ? r.theta.data.reference : 'the reference'} (positive ahead): solid = ` +
      'osculating theta at the stored OD epochs, diamonds = the estimator\'s fit at each cycle, dashed = predicted by the plan in force, ' +
      `dotted = assigned slot.${noPlan ? ` Prediction: ${noPlanText}` : ''}${unmatched.length ? ` OD epochs without a reference state ` +
      `within 1 s are not shown (${unmatched.map((s) => `${s.satellite}: ${s.unmatched}`).join(', ')}).` : ''}`,
  }));

  const windows = r.commands.ok ? r.commands.data.commands.map((c) => ({ satellite: c.satellite, start: parseUtc(c.start),
    end: parseUtc(c.end), kind: c.kind, plan_version: c.plan_version, acknowledged: Boolean(c.acknowledged_at),
    duty: c.profile && c.profile.duty })) : [];
  const range = el('select', { id: 'command-range', 'aria-label': 'timeline range' },
    [1, 8, 30, 90].map((d) => el('option', { value: d, selected: d === commandRangeDays }, `next ${d} d`)));
  range.addEventListener('change', () => {
    commandRangeDays = Number(range.value);
    window.dispatchEvent(new HashChangeEvent('hashchange'));
  });
  const contacts = r.contacts.ok ? r.contacts.data.contacts.map((c) => ({ satellite: c.satellite, station: c.station,
    start: parseUtc(c.rise), end: parseUtc(c.set), max_elevation_deg: c.max_elevation_deg })) : [];
  const uplinkSats = r.uplink.ok ? Object.entries(r.uplink.data.uplink.satellites || {}) : [];
  const uplinks = uplinkSats.filter(([, u]) => !u.missed).map(([satellite, u]) => ({ satellite, station: u.station,
    rise: parseUtc(u.rise), set: parseUtc(u.set), effective: parseUtc(u.effective) }));
  const missed = uplinkSats.filter(([, u]) => u.missed).map(([satellite]) => satellite);
  const blackouts = r.blackouts.ok ? blackoutList(r.blackouts.data) : [];
  const timeline = timelinePanel({
    contacts, uplinks, blackouts, contactSpan,
    rows: fleet.satellites.map((s) => s.name), windows, from: parseUtc(from), to: parseUtc(to), now,
    emptyText: r.commands.ok ? (fleet.plan_in_force ? `the plan in force has no windows between ${formatUtc(parseUtc(from))} and ${formatUtc(parseUtc(to))}.` : 'no plan yet: run a cycle.') : r.commands.error.message,
    note: `${formatUtc(parseUtc(from))} to ${formatUtc(parseUtc(to))}; faded bars are not acknowledged by the upload job yet; ` +
      `thin blue strips: ground-station contacts${r.contacts.ok ? ` (next ${Math.min(2, commandRangeDays)} d)` : ` (${r.contacts.error.message})`}; ` +
      'triangles: the instant the plan in force\'s commands take effect after their uplink; grey boxes: blackouts (no high drag).',
  });
  timeline.querySelector('h2').after(el('label', { class: 'range' }, 'range ', range));
  timeline.dataset.from = from;
  timeline.dataset.to = to;
  panels.push(timeline);
  const screen = r.approaches.ok && r.approaches.data.plans.length ? r.approaches.data.plans[0] : null;
  panels.push(operationsPanel({ screen, uplinks, missed,
    emptyText: r.approaches.ok ? 'no plan of this fleet was screened yet (run a cycle).' : r.approaches.error.message }));

  const ca = r.authority.ok ? r.authority.data : null;
  const caStart = ca ? parseUtc(ca.cycle_epoch) : NaN;
  const stepMs = ca && ca.control_authority ? ca.control_authority.step_days * MS_PER_DAY : NaN;
  panels.push(authorityPanel({
    series: fleet.satellites.map((s, index) => ({ name: s.name, index,
      data: ca && ca.control_authority && ca.control_authority.theta_ddot_deg_per_day2[s.name]
        ? ca.control_authority.theta_ddot_deg_per_day2[s.name].map((v, k) => [caStart + k * stepMs, v]) : [] })),
    emptyText: r.authority.ok ? 'the plan in force gives none.' : (r.authority.error.code === 'no_plan' ? 'no plan yet: run a cycle.' : r.authority.error.message),
    note: ca ? `From plan version ${ca.plan_version} (Planet Eq. 2-5), relative to the reference; dynamic pressure of the reference q_ref = ${
      fmt(1e6 * [].concat(ca.control_authority.q_ref_pa)[0], 3, 'uPa')} at the cycle epoch.` : '',
  }));
  const plans = r.estimates.ok ? r.estimates.data.plans : [];
  panels.push(bcPanel({
    series: fleet.satellites.map((s, index) => {
      const low = [];
      const high = [];
      for (const p of plans) {
        const e = (p.bc_estimates || []).find((b) => b.satellite === s.name);
        if (e) {
          low.push([parseUtc(p.cycle_epoch), e.bc_low_kg_m2]);
          high.push([parseUtc(p.cycle_epoch), e.bc_high_kg_m2]);
        }
      }
      // The latest estimate holds until the next cycle: drawn on to now.
      if (low.length && now > low[low.length - 1][0]) {
        low.push([now, low[low.length - 1][1]]);
        high.push([now, high[high.length - 1][1]]);
      }
      return { name: s.name, index, low, high };
    }),
    emptyText: plans.length ? 'the plans of this fleet carry no BC estimates (their runner gives none).' : 'no plan yet: run a cycle.',
    note: `The controller's BC per plan version (${plans.length} plan(s)); configured: ${fleet.satellites.map((s) =>
      `${s.name} ${fmt(s.bc_low_kg_m2, 1)}/${fmt(s.bc_high_kg_m2, 1)}`).join(', ')} kg/m^2 (low/high).`,
  }));
  main.append(el('div', { class: 'grid' }, panels));
  return running ? 3000 : 30000;
}
