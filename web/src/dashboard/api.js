// The dashboard reads the same JSON API as every other client, with a bearer token (a viewer token is enough). The
// token is typed into the sign-in form once and kept in sessionStorage: it lives as long as the browser tab, is
// never put into a URL or a cookie, and is sent only as "Authorization: Bearer" to the daemon that served the page.
const KEY = 'dragfleet.token';

export function storedToken() {
  try {
    return sessionStorage.getItem(KEY);
  } catch (e) {
    return null;
  }
}

export function storeToken(token) {
  sessionStorage.setItem(KEY, token);
}

export function forgetToken() {
  sessionStorage.removeItem(KEY);
}

export class ApiError extends Error {
  constructor(status, code, message, details) {
    super(message);
    this.status = status;
    this.code = code;
    this.details = details;
  }
}

let onUnauthorized = () => {};
export function setUnauthorizedHandler(f) {
  onUnauthorized = f;
}

/// GET path with the stored token, or with `token` (a candidate of the sign-in form: its 401 is the form's to report).
export async function api(path, token = null) {
  const bearer = token === null ? storedToken() : token;
  let response;
  try {
    response = await fetch(path, { headers: { Authorization: `Bearer ${bearer}`, Accept: 'application/json' }, cache: 'no-store' });
  } catch (e) {
    throw new ApiError(0, 'unreachable', `the daemon did not answer (${e.message})`, {});
  }
  const body = await response.json().catch(() => null);
  if (!response.ok) {
    const err = body && body.error ? body.error : {};
    const e = new ApiError(response.status, err.code || `http_${response.status}`, err.message || response.statusText, err.details || {});
    if (response.status === 401 && token === null) onUnauthorized(e);
    throw e;
  }
  return body;
}

/// Several requests at once; each answer is {ok, data} or {ok: false, error} (a missing plan is not a failure of the
/// page).
export async function gather(paths) {
  const entries = Object.entries(paths);
  const results = await Promise.allSettled(entries.map(([, p]) => api(p)));
  const out = {};
  entries.forEach(([k], i) => {
    out[k] = results[i].status === 'fulfilled' ? { ok: true, data: results[i].value } : { ok: false, error: results[i].reason };
  });
  return out;
}

export function q(value) {
  return encodeURIComponent(value);
}
