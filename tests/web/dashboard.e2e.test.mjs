// End to end: the dashboard served by a real dragfleetd (ephemeral port, temporary database, real runners) in
// headless Chromium. A demo fleet is built over the API: four satellites with OD from the CLI's propagator (two days
// at 30 min), a fifth without OD, a real phasing cycle, a stale-OD cycle that is refused; a real 2-orbit maneuver
// (planner3d) and one that fails. Checked: sign-in with a viewer token, load time, one theta series per satellite
// and the slot lines, the command timeline against GET /commands, its contact strips against GET /contacts and the
// operations panel against GET /close-approaches, the polar, authority, BC and freshness charts, the
// maneuver charts, the predicted phasing time with its interval, status and history (and an lqr fleet whose plan has
// no interval), and the messages for missing data (no OD, job running, job failed, stale OD). Screenshots go to
// DRAGFLEET_E2E_ARTIFACTS.
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { api, chart, checkEnvironment, demoOd, env, expectStatus, launchBrowser, screenshot, startDaemon, stateVectorsDoc,
  waitJob } from './support.mjs';

let daemon;
let browser;
let page;
const timings = {};
const pageErrors = [];
const SATS = [
  { satellite: 'sat-1', offset_deg: 0.0, area_m2: 0.0379 },
  { satellite: 'sat-2', offset_deg: 1.0, area_m2: 0.0379 },
  { satellite: 'sat-3', offset_deg: 2.5, area_m2: 0.0400 },
  { satellite: 'sat-4', offset_deg: 4.0, area_m2: 0.0360 },
];
let lastOdEpoch;

before(async () => {
  checkEnvironment();
  daemon = await startDaemon();
  browser = await launchBrowser();
  page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  page.on('pageerror', (e) => pageErrors.push(e.message));
});

after(async () => {
  assert.deepEqual(pageErrors, [], 'errors in the page');
  writeFileSync(join(env.artifacts, 'dashboard-timings.json'), `${JSON.stringify(timings, null, 2)}\n`);
  if (browser) await browser.close();
  if (daemon) await daemon.stop();
});

/// Signs in with the viewer token if the page asks for one (so that each test can run on its own).
async function signedIn() {
  await page.waitForSelector('form#login, header.top');
  if (await page.$('form#login')) {
    await page.fill('#token', daemon.viewer);
    await page.click('form#login button[type="submit"]');
    await page.waitForSelector('header.top');
  }
}

async function openFleet(name) {
  const target = `${daemon.url}/#/fleet/${name}`;
  if (page.url() === target) await page.reload();
  else await page.goto(target);
  await signedIn();
  await page.waitForSelector(`main[data-view="fleet"][data-fleet="${name}"]`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.waitForFunction(() => Object.values(window.dragfleet.charts || {}).every((c) => !c.node.isConnected || c.instance));
}

test('the page loads in under a second and asks for a token; a wrong one is refused, a viewer token signs in', async () => {
  // The first load of a fresh browser also starts its renderer; recorded, not held to the limit. The figure that
  // counts: loads of the page with the browser cache disabled (every byte from the daemon, as on a first visit),
  // the median of five; return visits (cache on: the content-addressed assets come from the cache) are recorded too.
  let t0 = Date.now();
  await page.goto(`${daemon.url}/`);
  await page.waitForSelector('form#login input#token');
  timings.cold_browser_login_form_ms = Date.now() - t0;
  const cdp = await page.context().newCDPSession(page);
  const measure = async () => {
    t0 = Date.now();
    await page.reload();
    await page.waitForSelector('form#login input#token');
    const visible = Date.now() - t0;
    const nav = await page.evaluate(() => {
      const e = performance.getEntriesByType('navigation')[0];
      const js = performance.getEntriesByType('resource').find((r) => r.name.endsWith('.js'));
      return { dom_content_loaded_ms: e.domContentLoadedEventEnd, load_ms: e.loadEventEnd,
        bundle_bytes: js ? js.decodedBodySize : null, bundle_transfer_bytes: js ? js.transferSize : null,
        bundle_received_ms: js ? js.responseEnd : null };
    });
    return { ...nav, login_form_visible_ms: visible };
  };
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  const loads = [];
  for (let k = 0; k < 5; ++k) loads.push(await measure());
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: false });
  await measure();
  const returns = [];
  for (let k = 0; k < 3; ++k) returns.push(await measure());
  timings.page_loads_uncached = loads;
  timings.page_loads_cached = returns;
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  timings.median_load_ms = median(loads.map((l) => l.load_ms));
  timings.median_login_form_visible_ms = median(loads.map((l) => l.login_form_visible_ms));
  timings.median_cached_load_ms = median(returns.map((l) => l.load_ms));
  assert.ok(loads.every((l) => l.bundle_transfer_bytes > 100000), 'the bundle came from the daemon, not the cache');
  assert.ok(timings.median_load_ms < 1000, `median page load ${timings.median_load_ms} ms`);
  assert.ok(timings.median_login_form_visible_ms < 1000, `median time to the sign-in form ${timings.median_login_form_visible_ms} ms`);
  await page.fill('#token', 'dft_0000000000000000000000000000000000000000000000000000000000000000');
  await page.click('form#login button[type="submit"]');
  await page.waitForSelector('.login-error:has-text("Unknown or revoked token")');
  await page.fill('#token', daemon.viewer);
  await page.click('form#login button[type="submit"]');
  await page.waitForSelector('header.top .who:has-text("viewer")');
  assert.equal(await page.evaluate(() => sessionStorage.getItem('dragfleet.token')), daemon.viewer);
});

test('a fleet without OD or plan shows messages instead of empty charts', async () => {
  await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets', { name: 'new-fleet', method: 'phasing' }), 201);
  for (const s of ['a', 'b']) {
    await expectStatus(api(daemon, daemon.operator, 'PUT', `/api/v1/fleets/new-fleet/satellites/${s}`,
      { mass_kg: 5, bc_low_kg_m2: 60, bc_high_kg_m2: 20 }), 201);
  }
  await openFleet('new-fleet');
  for (const p of ['theta', 'polar', 'commands', 'authority', 'bc', 'phasing']) {
    assert.ok(await page.$(`[data-panel="${p}"] [data-message]`), `panel ${p} has no message`);
    assert.equal(await page.$(`[data-panel="${p}"] [data-chart]`), null, `panel ${p} draws an empty chart`);
  }
  assert.match(await page.textContent('[data-panel="od"]'), /No OD received for any satellite/);
  assert.match(await page.textContent('[data-panel="status"]'), /No cycle has run yet/);
  assert.match(await page.textContent('[data-panel="phasing"]'), /No prediction: no plan yet: run a cycle/);
  await screenshot(page, 'fleet-without-od');
});

test('demo fleet: real OD, a real phasing cycle', async () => {
  const t0 = Date.now();
  await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets', { name: 'demo', method: 'phasing', reference_satellite: 'sat-1',
    settings: { horizon_days: 60, annealing_iterations: 50000 } }), 201);
  for (const s of [...SATS.map((x) => x.satellite), 'sat-5']) {
    await expectStatus(api(daemon, daemon.operator, 'PUT', `/api/v1/fleets/demo/satellites/${s}`, { mass_kg: 5, bc_low_kg_m2: 60, bc_high_kg_m2: 20 }), 201);
  }
  await expectStatus(api(daemon, daemon.operator, 'PUT', '/api/v1/fleets/demo/slots', { kind: 'fixed', spacing_deg: 5 }), 201);
  const hour = 3600000;
  const start = new Date(Math.floor(Date.now() / hour) * hour - 48 * hour).toISOString();
  const states = await demoOd({ satellites: SATS, start, durationS: 46 * 3600, stepS: 1800 });
  timings.od_generation_ms = Date.now() - t0;
  const posted = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/ephemerides', stateVectorsDoc('demo', states)), 201);
  assert.equal(posted.accepted, 4 * 93);
  lastOdEpoch = states['sat-1'][states['sat-1'].length - 1].epoch;
  const t1 = Date.now();
  const job = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets/demo/cycles', { cycle_epoch: lastOdEpoch }), 202);
  const done = await waitJob(daemon, daemon.operator, job.job_id);
  timings.real_cycle_ms = Date.now() - t1;
  assert.equal(done.status, 'succeeded', JSON.stringify(done));
});

test('fleet view: one theta series per satellite, the slot lines, polar, freshness, authority and BC charts', async () => {
  const t0 = Date.now();
  await openFleet('demo');
  timings.fleet_view_render_ms = Date.now() - t0;
  const theta = await chart(page, 'theta');
  assert.ok(theta, 'no theta chart');
  const names = ['sat-1', 'sat-2', 'sat-3', 'sat-4'];
  assert.deepEqual([...new Set(theta.series.map((s) => s.name))].sort(), names);
  for (const n of names) {
    const od = theta.series.find((s) => s.id === `${n}/OD`);
    assert.ok(od && od.points >= 90, `${n}: OD series with ${od && od.points} points`);
    const predicted = theta.series.find((s) => s.id === `${n}/predicted`);
    assert.ok(predicted && predicted.points > 10, `${n}: predicted series`);
  }
  // The reference (sat-1) has no slot; each other satellite has its slot line.
  const slots = theta.series.filter((s) => s.id.endsWith('/slot'));
  assert.deepEqual(slots.map((s) => s.name).sort(), ['sat-2', 'sat-3', 'sat-4']);
  for (const s of slots) assert.ok(s.points >= 2);
  // sat-5 has no OD: named in a message, not drawn.
  assert.match(await page.textContent('[data-panel="theta"] [data-message="no-data"]'), /sat-5/);
  const polar = await chart(page, 'polar');
  assert.deepEqual([...new Set(polar.series.map((s) => s.name))].sort(), names);
  const fresh = await chart(page, 'od-freshness');
  assert.deepEqual(fresh.series[0].points, 4);
  assert.match(await page.textContent('[data-panel="od"] table'), /sat-5\s*none\s*no OD/);
  const authority = await chart(page, 'authority');
  assert.ok(authority.series.length >= 3 && authority.series.every((s) => s.points > 10));
  const bc = await chart(page, 'bc');
  assert.ok(bc.series.length >= 8 && bc.series.every((s) => s.points >= 1));
  assert.match(await page.textContent('[data-panel="status"]'), /succeeded/);
  await screenshot(page, 'fleet-view');
});

// Issue 21: the predicted phasing time of the plan in force as P50 with its P10-P90 interval (days from the cycle
// epoch and UTC dates), its status in words, the re-entry warning when GET /phasing-time raises it, and the interval
// per cycle from GET /estimate-history.
test('fleet view: the predicted phasing time with its P10-P90 interval, its status and its history', async () => {
  await openFleet('demo');
  const api_ = (await expectStatus(api(daemon, daemon.viewer, 'GET', '/api/v1/fleets/demo/phasing-time'), 200));
  for (const k of ['phasing_time_p10_s', 'phasing_time_p50_s', 'phasing_time_p90_s']) {
    assert.ok(Number.isFinite(api_[k]) && api_[k] > 0, `${k} = ${api_[k]}`);
  }
  assert.ok(api_.phasing_time_p10_s <= api_.phasing_time_p50_s && api_.phasing_time_p50_s <= api_.phasing_time_p90_s);
  const text = (await page.textContent('[data-panel="phasing"]')).replace(/\s+/g, ' ');
  assert.doesNotMatch(text, /NaN|undefined|No interval/);
  const epoch = Date.parse(api_.cycle_epoch);
  const date = (s) => new Date(epoch + s * 1000).toISOString().slice(0, 10);
  const day = (s) => (s / 86400).toFixed(1);
  const p50 = api_.phasing_time_p50_s;
  const p10 = api_.phasing_time_p10_s;
  const p90 = api_.phasing_time_p90_s;
  assert.match(text, new RegExp(`completion \\(P50\\) ?day ${day(p50)} \\(${date(p50)}\\) after the cycle epoch`));
  assert.match(text, new RegExp(`interval \\(P10 - P90\\) ?day ${day(p10)} \\(${date(p10)}\\) to day ${day(p90)} \\(${date(p90)}\\)`));
  // The numbers are the API's, not only their rounding.
  const shown = await page.$$eval('[data-panel="phasing"] .quantile', (xs) => xs.map((x) => Number(x.dataset.seconds)));
  assert.deepEqual(shown, [p50, p10, p90]);
  const words = { converged: 'converged', beyond_horizon: 'beyond the planning horizon', unreachable: 'unreachable with the current authority' };
  assert.ok(words[api_.phasing_time_status], `status ${api_.phasing_time_status}`);
  assert.equal(await page.getAttribute('[data-panel="phasing"] .phasing-status', 'data-status'), api_.phasing_time_status);
  assert.match(text, new RegExp(`status ?${words[api_.phasing_time_status]}`));
  // The re-entry warning is there exactly when the API raises it, naming the satellite and its day.
  const warning = await page.$('[data-panel="phasing"] [data-message="reentry-before-phasing"]');
  if (api_.reentry_before_phasing) {
    assert.ok(warning, 'no re-entry warning');
    const w = await warning.textContent();
    assert.match(w, new RegExp(`${api_.lifetime.earliest_reentry_satellite} re-enters on day ${day(api_.lifetime.earliest_reentry_s)}`));
  } else {
    assert.equal(warning, null, 'a re-entry warning the API does not raise');
  }
  // The phasing-time / altitude trade (the default law: switching feedback): one row per base duty, the API's P50
  // to the second, the duty in force marked.
  assert.ok(Array.isArray(api_.duty_trade) && api_.duty_trade.length >= 1, JSON.stringify(api_.duty_trade));
  const tradeP50 = await page.$$eval('[data-panel="phasing"] .duty-trade .trade-p50', (xs) => xs.map((x) => Number(x.dataset.seconds)));
  assert.deepEqual(tradeP50, api_.duty_trade.map((o) => o.p50_s));
  const inForce = await page.$$eval('[data-panel="phasing"] .duty-trade .trade-duty', (xs) => xs.map((x) => x.dataset.inForce === '1'));
  assert.deepEqual(inForce, api_.duty_trade.map((o) => o.in_force));
  assert.equal(inForce.filter(Boolean).length, 1);
  timings.demo_phasing_time = { p10_d: p10 / 86400, p50_d: p50 / 86400, p90_d: p90 / 86400, status: api_.phasing_time_status,
    reentry_before_phasing: api_.reentry_before_phasing, earliest_reentry_d: api_.lifetime && api_.lifetime.earliest_reentry_s / 86400 };
  // The history: P10/P50/P90 of every cycle plan with an interval, against its cycle epoch, as estimate-history gives them.
  const hist = (await expectStatus(api(daemon, daemon.viewer, 'GET', '/api/v1/fleets/demo/estimate-history'), 200)).plans
    .filter((p) => Number.isFinite(p.phasing_time_p50_s));
  assert.ok(hist.length >= 1);
  const last = hist[hist.length - 1];
  assert.equal(last.phasing_time_p50_s, p50);
  assert.equal(last.phasing_time_status, api_.phasing_time_status);
  const c = await page.evaluate(() => window.dragfleet.chartSummary('phasing-history'));
  assert.ok(c, 'no phasing-history chart');
  assert.deepEqual(c.series.map((x) => x.name), ['P90', 'P50', 'P10']);
  for (const [k, q] of [[0, 'p90'], [1, 'p50'], [2, 'p10']]) {
    assert.deepEqual(c.series[k].data.map(([t, v]) => [t, v]),
      hist.map((p) => [Date.parse(p.cycle_epoch), p[`phasing_time_${q}_s`] / 86400]), `${q} series`);
  }
  await page.locator('[data-panel="phasing"]').screenshot({ path: join(env.artifacts, 'phasing-panel.png') });
});

// A plan without an interval (the lqr runner gives none; so do plans older than issue 21): the panel says so, with
// no NaN, and draws no history chart. Two satellites 0.02 deg (2.4 km) apart, an hour of OD, one real LQR cycle.
test('a fleet whose plan carries no interval (lqr) says so', async () => {
  await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets', { name: 'duo', method: 'lqr', reference_satellite: 'target',
    settings: { lqr: { rho_chaser_kg_m3: 1.1e-12, rho_target_kg_m3: 1.1e-12 } } }), 201);
  for (const s of ['target', 'chaser']) {
    await expectStatus(api(daemon, daemon.operator, 'PUT', `/api/v1/fleets/duo/satellites/${s}`, { mass_kg: 5 }), 201);
  }
  const start = new Date(Date.parse(lastOdEpoch) - 3600000).toISOString();
  const states = await demoOd({ satellites: [{ satellite: 'target', offset_deg: 0, area_m2: 0.0379 },
    { satellite: 'chaser', offset_deg: 0.02, area_m2: 0.0379 }], start, durationS: 3600, stepS: 1800 });
  await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/ephemerides', stateVectorsDoc('duo', states)), 201);
  const job = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets/duo/cycles',
    { cycle_epoch: states.target[states.target.length - 1].epoch }), 202);
  const done = await waitJob(daemon, daemon.operator, job.job_id);
  assert.equal(done.status, 'succeeded', JSON.stringify(done));
  const p = await expectStatus(api(daemon, daemon.viewer, 'GET', '/api/v1/fleets/duo/phasing-time'), 200);
  assert.equal(p.phasing_time_p50_s, null);
  await openFleet('duo');
  const text = await page.textContent('[data-panel="phasing"]');
  assert.match(await page.textContent('[data-panel="phasing"] [data-message="no-interval"]'), /No interval for this plan/);
  assert.doesNotMatch(text, /NaN|undefined/);
  assert.equal(await page.$('[data-panel="phasing"] .quantile'), null);
  assert.equal(await page.$('[data-chart="phasing-history"]'), null);
  assert.match(text, /none of the 1 plan\(s\) listed carries an interval/);
  await page.locator('[data-panel="phasing"]').screenshot({ path: join(env.artifacts, 'phasing-panel-no-interval.png') });
});

test('the commands timeline shows exactly the windows of GET /commands', async () => {
  await openFleet('demo');
  const from = await page.getAttribute('[data-panel="commands"]', 'data-from');
  const to = await page.getAttribute('[data-panel="commands"]', 'data-to');
  const windows = (await expectStatus(api(daemon, daemon.viewer, 'GET',
    `/api/v1/fleets/demo/commands?from=${encodeURIComponent(from)}&to=${encodeURIComponent(to)}`), 200)).commands;
  assert.ok(windows.length > 0, 'the plan has windows in the range');
  const c = await chart(page, 'commands');
  const rows = await page.evaluate(() => window.dragfleet.charts.commands.instance.getOption().yAxis[0].data);
  const shown = c.series[0].data.map(([row, start, end]) => `${rows[row]} ${start} ${end}`).sort();
  const expected = windows.map((w) => `${w.satellite} ${Date.parse(w.start)} ${Date.parse(w.end)}`).sort();
  assert.deepEqual(shown, expected);
  await page.locator('[data-panel="commands"]').screenshot({ path: join(env.artifacts, 'commands-timeline.png') });
});

// Issue 24: the operations overlays. Every contact of GET /contacts over the next two days is a strip on the
// timeline (same satellite, rise and set), and the operations panel shows the plan in force's close-approach
// screening as GET /close-approaches gives it (the demo fleet's satellites are 0-4 deg apart: real encounters).
test('operations: the contacts of GET /contacts on the timeline, the plan screening in the operations panel', async () => {
  await openFleet('demo');
  const c = await chart(page, 'commands');
  const strips = c.series.find((x) => x.id === 'contacts');
  assert.ok(strips, 'the timeline has a contacts series');
  const rows = await page.evaluate(() => window.dragfleet.charts.commands.instance.getOption().yAxis[0].data);
  const shown = strips.data.map(([row, start, end]) => `${rows[row]} ${start} ${end}`).sort();
  assert.equal(c.meta.contacts, shown.length);
  // The same request as the page's (its span is in the chart's meta): the same contacts, satellite, rise and set.
  const contacts = (await expectStatus(api(daemon, daemon.viewer, 'GET', `/api/v1/fleets/demo/contacts?from=${
    encodeURIComponent(c.meta.contacts_from)}&to=${encodeURIComponent(c.meta.contacts_to)}`), 200)).contacts;
  assert.ok(shown.length > 4, `contacts on the timeline: ${shown.length}`);
  assert.deepEqual(shown, contacts.map((k) => `${k.satellite} ${Date.parse(k.rise)} ${Date.parse(k.set)}`).sort());
  for (const x of shown) assert.ok(rows.includes(x.split(' ')[0]));
  const screen = (await expectStatus(api(daemon, daemon.viewer, 'GET', '/api/v1/fleets/demo/close-approaches?limit=1'), 200)).plans;
  const text = await page.textContent('[data-panel="operations"]');
  if (screen.length) {
    assert.match(text, new RegExp(`Plan version ${screen[0].plan_version} screened`));
    const table = await page.$$('[data-panel="operations"] table.approaches tbody tr');
    assert.equal(table.length, screen[0].approaches.length);
  } else {
    assert.match(text, /No close-approach screening/);
  }
  await page.locator('[data-panel="operations"]').screenshot({ path: join(env.artifacts, 'operations-panel.png') });
});

test('a cycle refused for stale OD shows a clear warning', async () => {
  const epoch = new Date(Date.parse(lastOdEpoch) + 2.5 * 86400000).toISOString();
  const job = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/fleets/demo/cycles', { cycle_epoch: epoch }), 202);
  const done = await waitJob(daemon, daemon.operator, job.job_id);
  assert.equal(done.status, 'failed');
  await openFleet('demo');
  const alarm = await page.textContent('[data-panel="status"] [data-message="stale-od"]');
  assert.match(alarm, /REFUSED: stale OD/);
  assert.match(alarm, /stays in force/);
  // The plan in force is still drawn.
  assert.ok((await chart(page, 'theta')).series.length >= 4);
  await screenshot(page, 'fleet-stale-od');
});

test('maneuver view: progress while the job runs, then trajectory, yaw, AoA and decay', async () => {
  const m = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/maneuvers', {
    fleet: 'demo', chief: 'sat-1', deputy: 'sat-2', start: lastOdEpoch,
    // The 2-orbit case of tests/planner3d scaled to the demo fleet's 400 km (less density, so less authority than
    // at Traub's 300 km): 40 m along-track and 2 m cross-track closed in 1.5-2.5 orbits.
    initial: { rho_m: 0, alpha0_deg: 0, rho_z_m: 2, beta0_deg: 90, d_m: 40, v_d_m_s: 0 },
    final: { rho_m: 0, alpha0_deg: 0, rho_z_m: 0, beta0_deg: 0, d_m: 0, v_d_m_s: 0 },
    options: { bounds: { t_f_min_orbits: 1.5, t_f_max_orbits: 2.5, t_f_guess_orbits: 2.0 }, solver: { max_mesh_iterations: 4 } },
  }), 202);
  const t0 = Date.now();
  await page.goto(`${daemon.url}/#/maneuver/${m.maneuver_id}`);
  await signedIn();
  await page.waitForSelector('main[data-view="maneuver"]');
  const status = await page.getAttribute('main[data-view="maneuver"]', 'data-status');
  if (status === 'planning') {
    assert.match(await page.textContent('[data-panel="maneuver"] [data-message="running"]'), /Planning: job \d+ is (queued|running)/);
    assert.equal(await page.$('[data-chart="lvlh-along"]'), null);
    await screenshot(page, 'maneuver-running');
  }
  const final = await waitJob(daemon, daemon.operator, m.job_id, { timeoutMs: 90000 });
  const stored = (await api(daemon, daemon.viewer, 'GET', `/api/v1/maneuvers/${m.maneuver_id}`)).json;
  assert.equal(final.status, 'succeeded', `maneuver job: ${JSON.stringify(final)}; maneuver status ${stored.status}`);
  await page.waitForSelector('[data-chart="lvlh-along"][data-rendered="true"]', { timeout: 10000 });
  timings.maneuver_plan_ms = Date.now() - t0;
  for (const id of ['lvlh-along', 'lvlh-cross', 'yaw', 'aoa', 'decay']) {
    const c = await chart(page, id);
    assert.ok(c && c.series.length && c.series.some((s) => s.points > 50), `chart ${id} carries data`);
  }
  assert.deepEqual((await chart(page, 'yaw')).series.map((s) => s.name), ['sat-1 (chief)', 'sat-2 (deputy)']);
  await screenshot(page, 'maneuver-planned');
});

test('a failed maneuver job shows why, not charts', async () => {
  const m = await expectStatus(api(daemon, daemon.operator, 'POST', '/api/v1/maneuvers', {
    fleet: 'demo', chief: 'sat-1', deputy: 'sat-2', start: lastOdEpoch,
    initial: { rho_m: 0, alpha0_deg: 0, rho_z_m: 10, beta0_deg: 90, d_m: 300, v_d_m_s: 0 },
    final: { rho_m: 0, alpha0_deg: 0, rho_z_m: 0, beta0_deg: 0, d_m: 0, v_d_m_s: 0 },
    options: { solver: { no_such_option: 1 } },
  }), 202);
  await waitJob(daemon, daemon.operator, m.job_id);
  await page.goto(`${daemon.url}/#/maneuver/${m.maneuver_id}`);
  await signedIn();
  await page.waitForSelector('main[data-view="maneuver"][data-status="failed"]');
  assert.match(await page.textContent('[data-message="failed"]'), /Planning FAILED: .*invalid maneuver request/);
  assert.equal(await page.$('[data-chart]'), null);
  await screenshot(page, 'maneuver-failed');
  // The list shows both.
  await page.goto(`${daemon.url}/#/maneuvers`);
  await page.waitForSelector('table.maneuvers');
  assert.equal(await page.locator('table.maneuvers tbody tr').count(), 2);
});
