// The run's tables as the page holds them: { columns, rows, values (rows × columns, row by row) }.

/// The values of one column; an Error naming it when the table has none such.
export function column(table, name) {
  const c = table.columns.indexOf(name);
  if (c < 0) throw new Error(`${name}: no such column`);
  const width = table.columns.length;
  const values = new Array(table.rows);
  for (let r = 0; r < table.rows; ++r) values[r] = table.values[r * width + c];
  return values;
}

export function hasColumn(table, name) {
  return table !== undefined && table.columns.includes(name);
}

/// The unit a column's name ends with, as a person writes it ("left.j0.tau_Nm" → "N·m").
export function unitOf(name) {
  const units = [['_m_per_s', 'm/s'], ['_rad_per_s', 'rad/s'], ['_Nm', 'N·m'], ['_N', 'N'], ['_rad', 'rad'],
    ['_m', 'm'], ['_J', 'J'], ['_W', 'W'], ['_s', 's']];
  for (const [suffix, unit] of units) if (name.endsWith(suffix)) return unit;
  return '';
}
