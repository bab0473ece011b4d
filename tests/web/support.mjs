// Helpers of the end-to-end tests of the web views: the real dragfleetd on an ephemeral loopback port with a database
// in a temporary directory (as tests/services/daemon_process.hpp does for the C++ integration tests), tokens, the
// JSON API, demo OD from the CLI's own propagator, and headless Chromium driven by playwright-core.
import { execFile, spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';

const run = promisify(execFile);

export const env = {
  dragfleetd: process.env.DRAGFLEETD,
  dragfleet: process.env.DRAGFLEET_CLI,
  chromium: process.env.DRAGFLEET_CHROMIUM || '/usr/bin/chromium',
  nodeModules: process.env.DRAGFLEET_WEB_NODE_MODULES,
  artifacts: process.env.DRAGFLEET_E2E_ARTIFACTS || join(tmpdir(), 'dragfleet-e2e-artifacts'),
  testData: process.env.DRAGFLEET_WEB_TEST_DATA,
};

export function checkEnvironment() {
  for (const [k, v] of Object.entries({ DRAGFLEETD: env.dragfleetd, DRAGFLEET_CLI: env.dragfleet, DRAGFLEET_WEB_NODE_MODULES: env.nodeModules })) {
    if (!v || !existsSync(v)) throw new Error(`${k} is not set or does not exist (${v}); run the test through ctest`);
  }
  if (!existsSync(env.chromium)) {
    throw new Error(`no Chromium at ${env.chromium}: install Debian's chromium package (deploy/install-deps.sh) or set DRAGFLEET_CHROMIUM`);
  }
  mkdirSync(env.artifacts, { recursive: true });
}

export function tempDir(prefix) {
  return mkdtempSync(join(tmpdir(), prefix));
}

export async function createToken(db, role) {
  const { stdout } = await run(env.dragfleetd, ['token', 'create', '--db', db, '--role', role, '--name', `e2e-${role}`]);
  return stdout.trim();
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Starts dragfleetd; returns {url, db, dir, stop()}.
export async function startDaemon({ extraArgs = [] } = {}) {
  const dir = tempDir('dragfleet-e2e-');
  const db = join(dir, 'e2e.db');
  const portFile = join(dir, 'port');
  const operator = await createToken(db, 'operator');
  const viewer = await createToken(db, 'viewer');
  const log = join(dir, 'daemon.log');
  const child = spawn(env.dragfleetd, ['--db', db, '--listen', '127.0.0.1:0', '--port-file', portFile, '--log-level', 'warn', ...extraArgs],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  const logChunks = [];
  child.stderr.on('data', (d) => logChunks.push(d));
  let exited = null;
  child.on('exit', (code, signal) => { exited = { code, signal }; });
  const deadline = Date.now() + 20000;
  let port = 0;
  while (Date.now() < deadline) {
    if (exited) throw new Error(`dragfleetd exited during start-up: ${Buffer.concat(logChunks).toString()}`);
    if (existsSync(portFile)) {
      port = Number(readFileSync(portFile, 'utf8').trim());
      if (port > 0) break;
    }
    await sleep(10);
  }
  if (!port) throw new Error('dragfleetd did not write its port file within 20 s');
  const url = `http://127.0.0.1:${port}`;
  return {
    url, db, dir, operator, viewer,
    async stop() {
      if (!exited) {
        child.kill('SIGTERM');
        for (let k = 0; k < 500 && !exited; ++k) await sleep(10);
        if (!exited) child.kill('SIGKILL');
      }
      writeFileSync(log, Buffer.concat(logChunks));
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

export async function api(daemon, token, method, path, body) {
  const headers = { Authorization: `Bearer ${token}` };
  let payload;
  if (body !== undefined) {
    headers['Content-Type'] = 'application/json';
    payload = JSON.stringify(body);
  }
  const r = await fetch(`${daemon.url}${path}`, { method, headers, body: payload });
  const text = await r.text();
  let json = null;
  try {
    json = JSON.parse(text);
  } catch (e) { /* not JSON */ }
  return { status: r.status, json, text };
}

export async function expectStatus(promise, status) {
  const r = await promise;
  if (r.status !== status) throw new Error(`expected HTTP ${status}, got ${r.status}: ${r.text}`);
  return r.json;
}

export async function waitJob(daemon, token, id, { timeoutMs = 90000, until = (j) => j.status !== 'queued' && j.status !== 'running' } = {}) {
  const deadline = Date.now() + timeoutMs;
  while (Date.now() < deadline) {
    const j = (await api(daemon, token, 'GET', `/api/v1/jobs/${id}`)).json;
    if (until(j)) return j;
    await sleep(100);
  }
  throw new Error(`job ${id} did not finish within ${timeoutMs} ms`);
}

// ---- demo OD: circular 400 km orbits, 97 deg, the satellites spread along-track, each propagated by the CLI's own
// propagator (EGM96 10x10, NRLMSISE-00 with its ballistic coefficient) so that theta evolves as it would ----
const MU = 3.986004418e14;

function rotate(v, n, phi) {
  // Rodrigues for v perpendicular to the unit vector n: v cos(phi) + (n x v) sin(phi).
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const x = [n[1] * v[2] - n[2] * v[1], n[2] * v[0] - n[0] * v[2], n[0] * v[1] - n[1] * v[0]];
  return v.map((vi, k) => vi * c + x[k] * s);
}

/// [{satellite, offset_deg, area_m2}] -> states {satellite: [{epoch, r_eci_m, v_eci_m_s}]}
export async function demoOd({ satellites, start, durationS, stepS }) {
  const r = 6378137 + 400e3;
  const v = Math.sqrt(MU / r);
  const inc = 97 * Math.PI / 180;
  const r0 = [r, 0, 0];
  const v0 = [0, v * Math.cos(inc), v * Math.sin(inc)];
  const n = [0, -Math.sin(inc), Math.cos(inc)];
  const results = await Promise.all(satellites.map(async (s) => {
    const phi = s.offset_deg * Math.PI / 180;
    const rr = rotate(r0, n, phi);
    const vv = rotate(v0, n, phi);
    const { stdout } = await run(env.dragfleet, ['propagate', '--epoch', start, '--r-eci-m', rr.join(','), '--v-eci-m-s', vv.join(','),
      '--duration-s', String(durationS), '--gravity', 'egm96:10x10', '--step-output-s', String(stepS),
      '--atmosphere', 'nrlmsise00', '--mass-kg', '5', '--cd', '2.2', '--area-m2', String(s.area_m2)], { maxBuffer: 64 << 20 });
    return [s.satellite, JSON.parse(stdout).samples];
  }));
  return Object.fromEntries(results);
}

export function stateVectorsDoc(fleet, states) {
  const list = [];
  for (const [satellite, samples] of Object.entries(states)) {
    for (const s of samples) list.push({ satellite, epoch: s.epoch, r_m: s.r_eci_m, v_m_s: s.v_eci_m_s });
  }
  return { fleet, frame: 'GCRF', states: list };
}

// ---- Chromium ----
export async function launchBrowser() {
  const require = createRequire(join(env.nodeModules, 'noop.js'));
  const { chromium } = require('playwright-core');
  return chromium.launch({
    executablePath: env.chromium,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-dev-shm-usage'],
  });
}

export async function screenshot(page, name) {
  const file = join(env.artifacts, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}

/// What the chart `id` holds, read back from ECharts (window.dragfleet.chartSummary).
export async function chart(page, id) {
  return page.evaluate((cid) => {
    const s = window.dragfleet.chartSummary(cid);
    if (!s) return null;
    // Data arrays can be large: keep counts and the first/last items only, except for the command timeline.
    return { ...s, series: s.series.map((x) => ({ ...x, data: cid === 'commands' ? x.data.map((d) => d.value) : undefined })) };
  }, id);
}
