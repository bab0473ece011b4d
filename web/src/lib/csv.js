// The CSV files the CLI writes (RFC 4180 quoting, a header line): rows as objects, numeric fields as numbers.
export function parseCsv(text) {
  if (!text) return [];
  const rows = [];
  let field = '';
  let row = [];
  let quoted = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (quoted) {
      if (c === '"') {
        if (text[i + 1] === '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c === '"') {
      quoted = true;
    } else if (c === ',') {
      row.push(field);
      field = '';
    } else if (c === '\n' || c === '\r') {
      if (c === '\r' && text[i + 1] === '\n') ++i;
      row.push(field);
      rows.push(row);
      row = [];
      field = '';
    } else {
      field += c;
    }
  }
  if (field !== '' || row.length > 0) {
    row.push(field);
    rows.push(row);
  }
  if (rows.length === 0) return [];
  const header = rows[0];
  const out = [];
  for (let r = 1; r < rows.length; ++r) {
    if (rows[r].length === 1 && rows[r][0] === '') continue;
    const obj = {};
    header.forEach((name, k) => {
      const v = rows[r][k];
      const n = v === undefined || v === '' ? NaN : Number(v);
      obj[name] = v !== undefined && v !== '' && Number.isFinite(n) && /^[-+0-9.eE]+$/.test(v) ? n : v;
    });
    out.push(obj);
  }
  return out;
}
