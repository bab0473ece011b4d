// Small DOM helpers: elements from a tag, attributes and children (text is always set as text, never as HTML).
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') node.className = v;
    else if (k === 'dataset') Object.assign(node.dataset, v);
    else if (k.startsWith('on') && typeof v === 'function') node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat(Infinity)) {
    if (c === null || c === undefined || c === false) continue;
    node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return node;
}

/// A notice in place of a chart: kind is "no-data", "running", "failed", "warning" or "info"; the element carries
/// data-message=<kind> so that tests and style sheets find it.
export function notice(kind, title, text) {
  return el('div', { class: `notice notice-${kind}`, role: kind === 'failed' || kind === 'warning' ? 'alert' : 'status',
    dataset: { message: kind } }, el('strong', {}, title), text ? el('span', {}, ` ${text}`) : null);
}

/// A panel: heading, optional note, body.
export function panel(id, title, ...body) {
  return el('section', { class: 'panel', dataset: { panel: id }, 'aria-labelledby': `h-${id}` },
    el('h2', { id: `h-${id}` }, title), ...body);
}

export function fmt(value, digits = 2, unit = '') {
  if (value === null || value === undefined || !Number.isFinite(Number(value))) return '-';
  return `${Number(value).toFixed(digits)}${unit ? ` ${unit}` : ''}`;
}

export function table(headers, rows, attrs = {}) {
  return el('table', attrs,
    el('thead', {}, el('tr', {}, headers.map((h) => el('th', { scope: 'col' }, h)))),
    el('tbody', {}, rows.map((r) => (r instanceof Node ? r : el('tr', {}, r.map((c) => el('td', {}, c)))))));
}
