// Reads a student's UpdateModelMat output: one sample `t m0 … m15` per line, in one pass over the text.
import {
  HomeworkParseError, MAX_OUTPUT_CHARS, MAX_OUTPUT_LINES, OUTPUT_COLUMNS,
  type HomeworkOutput, type HomeworkParseErrorCode,
} from './homeworkTypes';

const TAB = 9, LF = 10, VT = 11, FF = 12, CR = 13, SPACE = 32, HASH = 35, COMMA = 44;
const BOM = 0xfeff, REPLACEMENT = 0xfffd;
/** How much of a text the sniff reads. */
const SNIFF_CHARS = 4096;
/** printf's words for NaN and infinity (glibc, MSVC after its "1.#"). */
const NOT_FINITE_WORD = /^[+-]?(nan(\(.*\))?|inf(inity)?)$/i;
const MSVC_NOT_FINITE = /^#(inf|ind|qnan|snan)/i;

/** One line's fields as the scanner found them. */
interface LineScan {
  /** Fields on the line (counted past 17, not parsed). */
  count: number;
  /** Where the next line starts (past this one's line break). */
  next: number;
  /** The first refusal on the line, if any. */
  error: HomeworkParseErrorCode | null;
  detail: string;
}

/** Digits, the point, the exponent's e and the signs: what Number() is given (so no hex, no "Infinity"). */
const isNumberChar = (c: number): boolean => (c >= 48 && c <= 57) || c === 46 || c === 101 || c === 69 || c === 43 || c === 45;
const isSeparator = (c: number): boolean => c === SPACE || c === TAB || c === COMMA || c === VT || c === FF;
/** Control characters (C0 but the line's own, C1) and the replacement of bytes that were not UTF-8. */
const isBinary = (c: number): boolean =>
  (c < SPACE && c !== TAB && c !== LF && c !== CR && c !== VT && c !== FF) || (c >= 0x7f && c <= 0x9f) || c === REPLACEMENT;

/**
 * Scans the line starting at `start` of `text` (up to `end`), parsing its first 17 fields into `values`.
 * A field is a run of characters between separators (spaces, tabs, commas); `#` starts a comment.
 */
function scanLine(text: string, start: number, end: number, values: Float64Array, scan: LineScan): LineScan {
  scan.count = 0;
  scan.error = null;
  scan.detail = '';
  let i = start;
  let inComment = false;
  while (i < end) {
    const c = text.charCodeAt(i);
    if (c === LF || c === CR) break;
    if (isBinary(c)) return fail(scan, 'binary', '', skipLine(text, i, end));
    if (inComment || isSeparator(c)) { i++; continue; }
    if (c === HASH) { inComment = true; i++; continue; }
    let j = i;
    let numeric = true;
    while (j < end) {
      const d = text.charCodeAt(j);
      if (d === LF || d === CR || d === HASH || isSeparator(d) || isBinary(d)) break;
      numeric &&= isNumberChar(d);
      j++;
    }
    if (j < end && text.charCodeAt(j) === HASH && MSVC_NOT_FINITE.test(text.slice(j, j + 5))) {
      return fail(scan, 'notFinite', text.slice(i, j + 5), skipLine(text, j, end));
    }
    if (scan.error === null && scan.count < OUTPUT_COLUMNS) {
      const value = numeric ? decimalValue(text, i, j) : Number.NaN;
      if (Number.isFinite(value)) values[scan.count] = value;
      else {
        const field = text.slice(i, j);
        scan.error = Number.isNaN(value) && !NOT_FINITE_WORD.test(field) ? 'notANumber' : 'notFinite';
        scan.detail = field;
      }
    }
    scan.count++;
    i = j;
  }
  scan.next = lineEnd(text, i, end);
  return scan;
}

const POWERS_OF_TEN = [1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];

/**
 * The number text[start, end) (digits, point, e, signs only) spells, as Number() reads it. A plain decimal of at
 * most 15 digits, what printf's %f writes, is its digits over a power of ten: both exact, so the one division
 * rounds correctly; anything else goes to Number().
 */
function decimalValue(text: string, start: number, end: number): number {
  let k = start;
  const first = text.charCodeAt(k);
  const negative = first === 45;
  if (negative || first === 43) k++;
  let digits = 0;
  let mantissa = 0;
  let decimals = -1;
  for (; k < end; k++) {
    const c = text.charCodeAt(k);
    if (c >= 48 && c <= 57) {
      mantissa = mantissa * 10 + (c - 48);
      digits++;
      if (decimals >= 0) decimals++;
    } else if (c === 46 && decimals < 0) decimals = 0;
    else return Number(text.slice(start, end));
  }
  if (digits === 0 || digits > 15) return Number(text.slice(start, end));
  const value = decimals > 0 ? mantissa / POWERS_OF_TEN[decimals] : mantissa;
  return negative ? -value : value;
}

function fail(scan: LineScan, code: HomeworkParseErrorCode, detail: string, next: number): LineScan {
  scan.error = code;
  scan.detail = detail;
  scan.next = next;
  return scan;
}

/** The start of the line after the one holding `i` (binary lines are skipped as a whole). */
function skipLine(text: string, i: number, end: number): number {
  while (i < end && text.charCodeAt(i) !== LF && text.charCodeAt(i) !== CR) i++;
  return lineEnd(text, i, end);
}

/** Past the line break at `i` (LF, CRLF or a lone CR). */
function lineEnd(text: string, i: number, end: number): number {
  const c = i < end ? text.charCodeAt(i) : -1;
  if (c === LF) return i + 1;
  if (c === CR) return i + 1 < end && text.charCodeAt(i + 1) === LF ? i + 2 : i + 1;
  return i;
}

/** A field that is not a number tells more than the count; a line of numbers only can be of the wrong length. */
function lineError(scan: LineScan): HomeworkParseErrorCode | null {
  if (scan.error !== null) return scan.error;
  return scan.count > 0 && scan.count !== OUTPUT_COLUMNS ? 'columns' : null;
}

/** Reads an output; throws HomeworkParseError (code, 1-based line) for the first line that is not a sample. */
export function parseHomeworkOutput(text: string): HomeworkOutput {
  if (text.length > MAX_OUTPUT_CHARS) throw new HomeworkParseError('tooLarge', 0, String(text.length));
  const times = new Float64Array(MAX_OUTPUT_LINES);
  const matrices = new Float64Array(MAX_OUTPUT_LINES * 16);
  const sourceLines = new Int32Array(MAX_OUTPUT_LINES);
  const values = new Float64Array(OUTPUT_COLUMNS);
  const scan: LineScan = { count: 0, next: 0, error: null, detail: '' };
  let lines = 0;
  let lineNo = 0;
  let i = text.charCodeAt(0) === BOM ? 1 : 0;
  while (i < text.length) {
    lineNo++;
    scanLine(text, i, text.length, values, scan);
    i = scan.next;
    const error = lineError(scan);
    if (error !== null) throw new HomeworkParseError(error, lineNo, error === 'columns' ? String(scan.count) : scan.detail || undefined);
    if (scan.count === 0) continue;
    if (lines === MAX_OUTPUT_LINES) throw new HomeworkParseError('tooManyLines', lineNo, String(MAX_OUTPUT_LINES));
    if (lines > 0 && !(values[0] > times[lines - 1])) throw new HomeworkParseError('timesNotIncreasing', lineNo, String(values[0]));
    times[lines] = values[0];
    matrices.set(values.subarray(1), lines * 16);
    sourceLines[lines] = lineNo;
    lines++;
  }
  if (lines === 0) throw new HomeworkParseError('empty', 0);
  return {
    lines,
    times: times.slice(0, lines),
    matrices: matrices.slice(0, lines * 16),
    sourceLines: sourceLines.slice(0, lines),
  };
}

/** True when the text's first sample line (after comments and blank lines, within its first few KB) is 17 finite numbers. */
export function looksLikeHomeworkOutput(text: string): boolean {
  const end = Math.min(text.length, SNIFF_CHARS);
  const values = new Float64Array(OUTPUT_COLUMNS);
  const scan: LineScan = { count: 0, next: 0, error: null, detail: '' };
  let i = text.charCodeAt(0) === BOM ? 1 : 0;
  while (i < end) {
    scanLine(text, i, end, values, scan);
    if (scan.count > 0 || scan.error !== null) return scan.next <= end && lineError(scan) === null && (scan.next < end || end === text.length);
    i = scan.next;
  }
  return false;
}
