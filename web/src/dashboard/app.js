// The dashboard shell: sign-in, header (fleet selector, maneuvers, UTC clock, who is signed in), hash routes
// (#/fleet/<name>, #/maneuvers, #/maneuver/<id>) and the refresh loop.
import { disposeDetached, initPending } from '../charts/echarts.js';
import { el, notice, table } from '../lib/dom.js';
import { formatUtc } from '../lib/time.js';
import { api, ApiError, forgetToken, setUnauthorizedHandler, storedToken, storeToken } from './api.js';
import { renderFleet } from './fleet_view.js';
import { renderManeuver, renderManeuverList } from './maneuver_view.js';

const state = { timer: null, clock: null, who: null, fleets: [], rendering: false };

function root() {
  return document.getElementById('app');
}

function signIn(message) {
  clearTimeout(state.timer);
  const input = el('input', { type: 'password', id: 'token', name: 'token', autocomplete: 'off', required: true, size: 48,
    placeholder: 'dft_...', 'aria-describedby': 'token-help' });
  const error = el('p', { class: 'login-error', role: 'alert' }, message || '');
  const form = el('form', { class: 'login', id: 'login' },
    el('h1', {}, 'dragfleet'),
    el('label', { for: 'token' }, 'API token (a viewer token is enough)'),
    input,
    el('p', { id: 'token-help', class: 'note' },
      'Create one on the daemon host with: dragfleetd token create --db <database> --role viewer. ',
      'It is kept in this browser tab only (sessionStorage) and sent as a bearer header to this daemon.'),
    el('button', { type: 'submit' }, 'Sign in'), error);
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const token = input.value.trim();
    try {
      state.who = await api('/api/v1/whoami', token);
      storeToken(token);
      start();
    } catch (e) {
      error.textContent = e instanceof ApiError && e.status === 401 ? 'Unknown or revoked token.' : `Sign-in failed: ${e.message}`;
    }
  });
  root().replaceChildren(form);
  input.focus();
}

function header() {
  const select = el('select', { id: 'fleet-select', 'aria-label': 'fleet' },
    el('option', { value: '' }, 'fleet...'),
    state.fleets.map((f) => el('option', { value: f.name }, `${f.name} (${f.method})`)));
  const current = decodeURIComponent((location.hash.match(/^#\/fleet\/([^/]+)/) || [])[1] || '');
  select.value = current;
  select.addEventListener('change', () => {
    if (select.value) location.hash = `#/fleet/${encodeURIComponent(select.value)}`;
  });
  const clock = el('span', { class: 'clock', id: 'utc-clock' }, formatUtc(Date.now()));
  clearInterval(state.clock);
  state.clock = setInterval(() => { clock.textContent = formatUtc(Date.now()); }, 1000);
  return el('header', { class: 'top' },
    el('a', { class: 'brand', href: '#/' }, 'dragfleet'),
    select,
    el('a', { href: '#/maneuvers' }, 'Maneuvers'),
    el('span', { class: 'spacer' }),
    el('span', { class: 'updated', id: 'updated' }, ''),
    el('button', { type: 'button', id: 'refresh', onclick: () => route() }, 'Refresh'),
    clock,
    el('span', { class: 'who' }, state.who ? `${state.who.name} (${state.who.role})` : ''),
    el('button', { type: 'button', id: 'sign-out', onclick: () => { forgetToken(); signIn('Signed out.'); } }, 'Sign out'));
}

async function overview(main) {
  if (state.fleets.length === 1) {
    location.replace(`#/fleet/${encodeURIComponent(state.fleets[0].name)}`);
    return 30000;
  }
  main.append(el('h1', {}, 'Fleets'));
  if (!state.fleets.length) {
    main.append(notice('no-data', 'No fleet is configured yet.', 'Create one with POST /api/v1/fleets (dragfleet fleet create).'));
    return 30000;
  }
  main.append(table(['fleet', 'method', 'reference', 'daily cycle (UTC)', 'OD age limit'], state.fleets.map((f) => [
    el('a', { href: `#/fleet/${encodeURIComponent(f.name)}` }, f.name), f.method, f.reference_satellite || '(first satellite)',
    f.cycle_utc, `${(f.od_max_age_s / 86400).toFixed(2)} d`])));
  return 30000;
}

async function route() {
  if (state.rendering) return;
  state.rendering = true;
  clearTimeout(state.timer);
  let next = 30000;
  const main = el('main', { id: 'view' });
  try {
    state.fleets = (await api('/api/v1/fleets')).fleets;
    const hash = location.hash || '#/';
    const fleet = hash.match(/^#\/fleet\/([^/]+)/);
    const maneuver = hash.match(/^#\/maneuver\/(\d+)/);
    root().replaceChildren(header(), main);
    if (fleet) next = await renderFleet(main, decodeURIComponent(fleet[1]));
    else if (maneuver) next = await renderManeuver(main, Number(maneuver[1]));
    else if (hash.startsWith('#/maneuvers')) next = await renderManeuverList(main);
    else next = await overview(main);
    document.getElementById('updated').textContent = `data as of ${formatUtc(Date.now())}`;
  } catch (e) {
    if (e instanceof ApiError && e.status === 401) return;
    if (!main.isConnected) root().replaceChildren(main);
    main.replaceChildren(notice('failed', 'The dashboard could not load its data:', e.message));
  } finally {
    state.rendering = false;
  }
  initPending();
  disposeDetached();
  document.body.dataset.ready = 'true';
  state.timer = setTimeout(route, next);
}

async function start() {
  if (!state.who) {
    try {
      state.who = await api('/api/v1/whoami');
    } catch (e) {
      if (!(e instanceof ApiError && e.status === 401)) signIn(`Sign-in failed: ${e.message}`);
      return;
    }
  }
  route();
}

export function startDashboard() {
  setUnauthorizedHandler(() => {
    forgetToken();
    state.who = null;
    signIn('The token was not accepted (unknown or revoked): sign in again.');
  });
  window.addEventListener('hashchange', () => {
    state.rendering = false;
    route();
  });
  if (!storedToken()) signIn('');
  else start();
}
