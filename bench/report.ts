// Markdown tables for the benchmark's output (pasteable into README.md).

/** A table of rows under `header`, columns padded for reading in a terminal. */
export function markdownTable(header: readonly string[], rows: readonly (readonly string[])[]): string {
  const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => r[c].length)));
  const line = (cells: readonly string[]) => `| ${cells.map((cell, c) => cell.padEnd(widths[c])).join(' | ')} |`;
  return [line(header), `| ${widths.map((w) => '-'.repeat(w)).join(' | ')} |`, ...rows.map(line)].join('\n');
}

/** Milliseconds with three significant digits. */
export const formatMs = (ms: number) => (ms >= 100 ? ms.toFixed(0) : ms >= 10 ? ms.toFixed(1) : ms >= 1 ? ms.toFixed(2) : ms.toFixed(3));

/** A ratio such as 23.4×. */
export const formatRatio = (r: number) => `${r >= 100 ? r.toFixed(0) : r.toFixed(1)}×`;

/** Bytes as KiB with one decimal. */
export const formatKiB = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;
