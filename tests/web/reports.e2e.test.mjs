// End to end: the report.html pages the CLI writes, opened from disk in headless Chromium with the network cut off
// (offline context; any request other than the file itself is aborted and fails the test). Reports of the smoke
// simulation (5 days), of an LQR run (Mazal case 1, 1 day), of the short 2-orbit maneuver (planner3d) and of a
// maneuver the planner cannot solve; each chart is checked to exist and carry data, the failed plan to say so.
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { after, before, test } from 'node:test';

import { chart, checkEnvironment, env, launchBrowser, tempDir } from './support.mjs';

const run = promisify(execFile);
let browser;
let dir;

before(async () => {
  checkEnvironment();
  dir = tempDir('dragfleet-reports-');
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/// Opens a report offline; returns {page, requests, errors, ms}.
async function openReport(file, name) {
  const context = await browser.newContext({ offline: true, viewport: { width: 1400, height: 900 } });
  const requests = [];
  const errors = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    requests.push(url);
    return url.startsWith('file:') ? route.continue() : route.abort();
  });
  const page = await context.newPage();
  page.on('pageerror', (e) => errors.push(e.message));
  const t0 = Date.now();
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  await page.waitForFunction(() => Object.values(window.dragfleet.charts || {}).every((c) => c.instance));
  const ms = Date.now() - t0;
  await page.screenshot({ path: join(env.artifacts, `report-${name}.png`), fullPage: true });
  return { page, context, requests, errors, ms };
}

function assertSelfContained(file, opened) {
  const html = readFileSync(file, 'utf8');
  assert.doesNotMatch(html, /<script[^>]+src=/i, 'a script is loaded from elsewhere');
  assert.doesNotMatch(html, /<link[^>]+href=/i, 'a style sheet is loaded from elsewhere');
  assert.deepEqual(opened.requests.filter((u) => !u.startsWith('file:')), [], 'requests left the page');
  assert.deepEqual(opened.errors, [], 'errors in the page');
}

async function assertCharts(page, ids) {
  for (const id of ids) {
    const c = await chart(page, id);
    assert.ok(c, `no chart ${id}`);
    assert.ok(c.series.some((s) => s.points > 0), `chart ${id} carries no data`);
  }
}

test('report.html of the smoke simulation (5 days) opens offline with its charts', async () => {
  const out = join(dir, 'smoke');
  await run(env.dragfleet, ['simulate', '--scenario', 'smoke', '--days', '5', '--out', out], { maxBuffer: 16 << 20 });
  const file = join(out, 'report.html');
  const opened = await openReport(file, 'smoke');
  assertSelfContained(file, opened);
  const { page } = opened;
  await assertCharts(page, ['theta', 'polar', 'commands', 'altitude', 'high-drag-fraction', 'bc']);
  const theta = await chart(page, 'theta');
  assert.deepEqual([...new Set(theta.series.map((s) => s.name))].sort(), ['sat-01', 'sat-02', 'sat-03', 'sat-04']);
  const daily = readFileSync(join(out, 'daily.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(',')[1]);
  for (const s of theta.series.filter((x) => x.id.endsWith('/OD'))) {
    assert.equal(s.points, daily.filter((n) => n === s.name).length, `${s.id}: one point per row of daily.csv`);
  }
  assert.equal(theta.series.filter((s) => s.id.endsWith('/slot')).length, 3, 'slot lines of the three non-reference satellites');
  const commands = await chart(page, 'commands');
  const csv = readFileSync(join(out, 'commands.csv'), 'utf8').trim().split('\n').length - 1;
  assert.ok(commands.series[0].points > 0 && commands.series[0].points <= csv);
  assert.match(await page.textContent('[data-panel="summary"]'), /smoke/);
  await opened.context.close();
});

test('report.html of an LQR run opens offline with its charts', async () => {
  const out = join(dir, 'lqr');
  await run(env.dragfleet, ['simulate', '--scenario', 'mazal-case-1', '--days', '1', '--out', out], { maxBuffer: 16 << 20 });
  const file = join(out, 'report.html');
  const opened = await openReport(file, 'lqr');
  assertSelfContained(file, opened);
  await assertCharts(opened.page, ['delta-theta', 'delta-a', 'pitch', 'distance']);
  await opened.context.close();
});

test('report.html of the short maneuver opens offline with trajectory, yaw, AoA, decay and solver progress', async () => {
  const out = join(dir, 'maneuver');
  await run(env.dragfleet, ['plan3d', '--request', join(env.testData, 'two_orbit_maneuver.json'), '--out', out, '--progress-every', '0'],
    { maxBuffer: 16 << 20 });
  const file = join(out, 'report.html');
  const opened = await openReport(file, 'maneuver');
  assertSelfContained(file, opened);
  const { page } = opened;
  await assertCharts(page, ['lvlh-along', 'lvlh-cross', 'yaw', 'aoa', 'decay', 'progress']);
  const rows = readFileSync(join(out, 'relative_trajectory.csv'), 'utf8').trim().split('\n').length - 1;
  const along = await chart(page, 'lvlh-along');
  assert.equal(along.series.find((s) => s.id === 'planned').points, rows);
  assert.ok(along.series.find((s) => s.id === 'truth').points > 10, 'the truth-model trajectory is drawn');
  assert.deepEqual((await chart(page, 'yaw')).series.map((s) => s.points), [rows, rows]);
  assert.match(await page.textContent('[data-panel="summary"]'), /optimal/);
  assert.match(await page.textContent('[data-panel="summary"]'), /2016-10-22 00:00:00 UTC/);
  await opened.context.close();
});

test('report.html of a maneuver the planner cannot solve says so instead of drawing empty charts', async () => {
  const request = JSON.parse(readFileSync(join(env.testData, 'two_orbit_maneuver.json'), 'utf8'));
  request.name = 'unreachable';
  request.initial_formation.d_m = 30000;  // 30 km in 2.5 orbits: beyond the differential-drag authority
  request.solver.max_mesh_iterations = 0;
  request.solver.max_iterations = 30;
  request.solver.verify_truth_model = false;
  const requestFile = join(dir, 'unreachable.json');
  const { writeFileSync } = await import('node:fs');
  writeFileSync(requestFile, JSON.stringify(request));
  const out = join(dir, 'unreachable');
  await assert.rejects(run(env.dragfleet, ['plan3d', '--request', requestFile, '--out', out, '--progress-every', '0']),
    (e) => e.code === 1);
  const file = join(out, 'report.html');
  const opened = await openReport(file, 'maneuver-failed');
  assertSelfContained(file, opened);
  assert.match(await opened.page.textContent('[data-message="failed"]'), /did not find a plan/);
  assert.equal(await opened.page.$('[data-chart="lvlh-along"]'), null);
  await opened.context.close();
});
