/**
 * JSON indented by two spaces, except that an array of numbers stays on one line
 * (`"position": [1, 2.5, 0]`), so that a saved file reads key by key. For JSON-safe plain data.
 */
export function prettyJson(value: unknown, indent = ''): string {
  if (Array.isArray(value) && value.every((x) => typeof x === 'number')) return JSON.stringify(value).replaceAll(',', ', ');
  if (value === null || typeof value !== 'object') return JSON.stringify(value);
  const inner = `${indent}  `;
  const isArray = Array.isArray(value);
  const lines = isArray
    ? value.map((item) => inner + prettyJson(item, inner))
    : Object.entries(value)
        .filter(([, item]) => item !== undefined)
        .map(([name, item]) => `${inner}${JSON.stringify(name)}: ${prettyJson(item, inner)}`);
  const [open, close] = isArray ? ['[', ']'] : ['{', '}'];
  return lines.length === 0 ? open + close : `${open}\n${lines.join(',\n')}\n${indent}${close}`;
}
