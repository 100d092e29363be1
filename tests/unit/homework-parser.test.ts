// Reading a student's UpdateModelMat output (`t m0 … m15` per line): what is accepted, and every refusal's code and line.
import { describe, expect, it } from 'vitest';
import { HOMEWORK_PARSE_ERROR_CODES, HomeworkParseError, MAX_OUTPUT_LINES, type HomeworkParseErrorCode } from '../../web/homework/homeworkTypes';
import { isStringId, translate } from '../../web/ui/strings';
import { looksLikeHomeworkOutput, parseHomeworkOutput } from '../../web/homework/outputParser';

/** One sample line: time t, an identity rotation, translation (t, 2t, 0). */
function line(t: number, sep = ' '): string {
  const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, t, 2 * t, 0, 1];
  return [t, ...m].join(sep);
}

function refusal(text: string): { code: HomeworkParseErrorCode; line: number } {
  try {
    parseHomeworkOutput(text);
  } catch (e) {
    expect(e).toBeInstanceOf(HomeworkParseError);
    const err = e as HomeworkParseError;
    return { code: err.code, line: err.line };
  }
  throw new Error('the text was accepted');
}

describe('parseHomeworkOutput accepts', () => {
  it('spaces, tabs and commas, CRLF, blank lines, comment lines and comments at the end of a line', () => {
    const text = [
      '# t m0 ... m15, written by my UpdateModelMat',
      line(1),
      '',
      `${line(1.1, '\t')}\t# tab separated`,
      `  ${line(1.2, ', ')}  `,
      line(1.3, ','),
      '   ',
      `${line(1.4, ' \t, ')} #`,
    ].join('\r\n') + '\r\n';
    const out = parseHomeworkOutput(text);
    expect(out.lines).toBe(5);
    expect([...out.times]).toEqual([1, 1.1, 1.2, 1.3, 1.4]);
    expect([...out.sourceLines]).toEqual([2, 4, 5, 6, 8]);
    expect(out.matrices.length).toBe(80);
    expect(out.matrices[16 + 12]).toBe(1.1);
    expect(out.matrices[16 * 4 + 13]).toBe(2.8);
  });

  it('printf number forms: exponents, signs, leading dots, a trailing comma, a byte-order mark, LF and lone CR', () => {
    const nums = '+1.5 -0.000000e+00 .5 5. 1E-3 -2e2 0 0 0 0 1 0 3 4 5 1';
    const text = `\uFEFF1.000000, ${nums.split(' ').join(', ')},\n2 ${nums}\r3 ${nums}`;
    const out = parseHomeworkOutput(text);
    expect([...out.times]).toEqual([1, 2, 3]);
    expect([...out.matrices.subarray(0, 6)]).toEqual([1.5, -0, 0.5, 5, 0.001, -200]);
    expect([...out.sourceLines]).toEqual([1, 2, 3]);
  });

  // Not timed (the machine may be loaded); one pass over the text, well inside the test's time-out.
  it('reads every decimal exactly as Number() does', () => {
    const fields = ['0.1', '-0.000000', '123456789012345', '1234567890123456', '0.30000000000000004', '9007199254740993',
      '-.5', '5.', '+12.5e-3', '1E21', '0.999950', '3.14159265358979', '000001.500', '-999999.999999'];
    for (let k = 0; k < 2000; k++) fields.push((Math.random() * 2000 - 1000).toFixed(k % 10), String(Math.random() * 10 ** (k % 30 - 15)));
    const rows = fields.map((f, k) => `${k} ${f} 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1`);
    const out = parseHomeworkOutput(rows.join('\n'));
    fields.forEach((f, k) => expect(Object.is(out.matrices[16 * k], Number(f)), f).toBe(true));
  });

  it(`${MAX_OUTPUT_LINES.toLocaleString('en')} lines`, () => {
    const rows: string[] = [];
    for (let k = 0; k < MAX_OUTPUT_LINES; k++) {
      const t = (1 + k * 1e-4).toFixed(6);
      rows.push(`${t} 0.999950 0.000000 -0.010000 0.000000 0.000000 1.000000 0.000000 0.000000 0.010000 0.000000 0.999950 0.000000 ${t} 1.250000 -3.500000 1.000000`);
    }
    const text = rows.join('\n');
    const start = performance.now();
    const out = parseHomeworkOutput(text);
    const ms = performance.now() - start;
    expect(out.lines).toBe(MAX_OUTPUT_LINES);
    expect(out.times[MAX_OUTPUT_LINES - 1]).toBeCloseTo(1 + (MAX_OUTPUT_LINES - 1) * 1e-4, 9);
    console.log(`parsed ${MAX_OUTPUT_LINES} lines (${(text.length / 1e6).toFixed(1)} M characters) in ${ms.toFixed(0)} ms`);
  });
});

describe('parseHomeworkOutput refuses, with a code and the line', () => {
  const good = `${line(1)}\n${line(2)}\n`;
  const cases: [string, string, HomeworkParseErrorCode, number][] = [
    ['an empty file', '', 'empty', 0],
    ['only comments and blank lines', '# nothing yet\r\n\r\n   \n#\n', 'empty', 0],
    ['text', 'This is my report.\nI could not finish it.\n', 'notANumber', 1],
    ['16 numbers', `${good}3 1 0 0 0 0 1 0 0 0 0 1 0 3 6 0\n`, 'columns', 3],
    ['18 numbers', `${line(1)} 7\n`, 'columns', 1],
    ['a million columns', `${good}${'1 '.repeat(1_000_000)}\n`, 'columns', 3],
    ['a word among the numbers', `${good}\n3 1 0 0 0 0 1 0 0 x 0 1 0 3 6 0 1\n`, 'notANumber', 4],
    ['a hex number', `${line(1)}\n0x2 1 0 0 0 0 1 0 0 0 0 1 0 3 6 0 1\n`, 'notANumber', 2],
    ['two dots', `1.2.3 1 0 0 0 0 1 0 0 0 0 1 0 3 6 0 1\n`, 'notANumber', 1],
    ['NaN from printf', `${good}3 1 0 0 0 0 1 0 0 0 0 1 0 -nan 6 0 1\n`, 'notFinite', 3],
    ['NaN from MSVC', `${good}3 1 0 0 0 0 1 0 0 0 0 1 0 -1.#IND00 6 0 1\n`, 'notFinite', 3],
    ['inf', `${good}3 1 0 0 0 0 1 0 0 0 0 1 0 inf 6 0 1\n`, 'notFinite', 3],
    ['an overflowing number', `${good}3 1 0 0 0 0 1 0 0 0 0 1 0 1e999 6 0 1\n`, 'notFinite', 3],
    ['a repeated time', `${good}${line(2)}\n`, 'timesNotIncreasing', 3],
    ['a time going back', `${line(1)}\r\n# c\r\n${line(3)}\r\n${line(2.5)}\r\n`, 'timesNotIncreasing', 4],
    ['binary (NUL)', `${line(1)}\n\u0000\u0001\u0002PNG\n`, 'binary', 2],
    ['binary (a PNG read as Latin-1)', `\u0089PNG\r\n\u001a\n\u0000\u0000`, 'binary', 1],
    ['bytes that were not UTF-8', `${line(1)}\n${line(2)}\n\uFFFD\uFFFD\n`, 'binary', 3],
  ];
  for (const [name, text, code, lineNo] of cases) {
    it(`${name}: ${code} at line ${lineNo}`, () => {
      expect(refusal(text)).toEqual({ code, line: lineNo });
    });
  }

  it(`more than ${MAX_OUTPUT_LINES.toLocaleString('en')} samples: tooManyLines at the first line too many`, () => {
    const rows = Array.from({ length: MAX_OUTPUT_LINES + 1 }, (_, k) => `${k} 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1`);
    expect(refusal(`# header\n${rows.join('\n')}`)).toEqual({ code: 'tooManyLines', line: MAX_OUTPUT_LINES + 2 });
  });

  it('the detail names what was found (column count, the field)', () => {
    const err = (text: string): HomeworkParseError => {
      try { parseHomeworkOutput(text); } catch (e) { return e as HomeworkParseError; }
      throw new Error('accepted');
    };
    expect(err(`${line(1)} 1 2\n`).detail).toBe('19');
    expect(err('1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 abc\n').detail).toBe('abc');
  });
});

it('every refusal has its words in Japanese and English, with the line', () => {
  for (const code of HOMEWORK_PARSE_ERROR_CODES) {
    const id = `homework.parse.${code}`;
    expect(isStringId(id), id).toBe(true);
    if (!isStringId(id)) continue;
    const ja = translate('ja', id, { line: 12, detail: 'x' });
    expect(ja).toMatch(/[ぁ-ん]/);
    if (code !== 'empty' && code !== 'tooLarge') expect(ja).toContain('12 行目');
    expect(translate('en', id, { line: 12, detail: 'x' })).toMatch(/^[A-Z]/);
  }
});

describe('looksLikeHomeworkOutput', () => {
  it('recognises outputs (comments first, CSV, CRLF) and nothing else', () => {
    expect(looksLikeHomeworkOutput(`# my output\r\n\r\n${line(1, ',')}\r\n${line(2, ',')}`)).toBe(true);
    expect(looksLikeHomeworkOutput(`${line(1, '\t')}`)).toBe(true);
    expect(looksLikeHomeworkOutput('# Blender OBJ\nv 1 2 3\nv 4 5 6\nf 1 2 3\n')).toBe(false);
    expect(looksLikeHomeworkOutput('{"format":"keyframe-studio","version":1}')).toBe(false);
    expect(looksLikeHomeworkOutput('newmtl body\nKd 1 0 0\n')).toBe(false);
    expect(looksLikeHomeworkOutput('1 2 3\n')).toBe(false);
    expect(looksLikeHomeworkOutput('')).toBe(false);
    expect(looksLikeHomeworkOutput('\u0000\u0001binary')).toBe(false);
  });

  it('reads only the start of a text: a first sample after 4 KB of comments is not seen', () => {
    expect(looksLikeHomeworkOutput(`${'#'.repeat(3000)}\n${line(1)}\n`)).toBe(true);
    expect(looksLikeHomeworkOutput(`${'#'.repeat(5000)}\n${line(1)}\n`)).toBe(false);
    expect(looksLikeHomeworkOutput(`${line(1)}\n${'x'.repeat(1_000_000)}`)).toBe(true);
  });
});
