// Path CSV (issue 13 §4): the header, locale-free 12-digit numbers, export → import to 1e-10, and bad files refused with their line and column.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  angleDiff,
  fiveBarForwardSolver,
  fiveBarInversePath,
  tablePathFunction,
  threeRRRForwardPath,
  threeRRRInverseBranch,
  trackedPath,
  type TrackedPath,
} from '../../src/core';
import { formatCsvNumber, parsePathCsv as parseWith, pathCsv as csvWith, pathCsvColumns as columnsWith, pathCsvRows } from '../../src/model/pathCsv';
import { FIVE_BAR_PATH_SPEC } from '../../src/robots/fiveBar/tools/pathTools';
import { THREE_RRR_PATH_SPEC } from '../../src/robots/threeRRR/tools/pathTools';



// The shared path code is handed each robot's spec (issue 21); the cases name the robot by its id.
const SPECS = { 'five-bar': FIVE_BAR_PATH_SPEC, '3rrr': THREE_RRR_PATH_SPEC } as const;
type PathRobot = keyof typeof SPECS;
const pathCsv = (robot: PathRobot, path: TrackedPath): string => csvWith(SPECS[robot], path);
const parsePathCsv = (text: string, robot: PathRobot): ReturnType<typeof parseWith> => parseWith(text, SPECS[robot]);
const pathCsvColumns = (robot: PathRobot): string[] => columnsWith(SPECS[robot]);

const fiveBar = { b: 1, L1: 1, L2: 1.2, L3: 1.2, L4: 1 };
const threeRRR = { Qx: 2, Rx: 1, Ry: 1.75, h: 0.7, a1: 0.8, b1: 0.8, a2: 0.8, b2: 0.8, a3: 0.8, b3: 0.8 };
const start = threeRRRInverseBranch(threeRRR, { x: 1, y: 0.6, phi: 0.17 }, [1, 1, 1]) ?? [0, 0, 0];

const paths: [PathRobot, string, TrackedPath][] = [
  ['five-bar', 'inverse segment leaving the workspace', fiveBarInversePath(fiveBar, { shape: { kind: 'segment', from: { x: -1, y: 1 }, to: { x: 2.5, y: 1.2 } } }, [1, -1], 300)],
  ['3rrr', 'forward joint segment', threeRRRForwardPath(threeRRR, { from: start, to: [start[0] + 1.2, start[1] - 0.9, start[2] + 0.5] }, 0.17, 300)],
];

const DECIMAL = /^-?(\d+)(\.\d+)?(e[+-]\d+)?$/;

describe('export', () => {
  test.each(paths)('%s (%s): the header names every column with its unit, and every row has one cell per column', (robot, _name, path) => {
    const lines = pathCsv(robot, path).trimEnd().split('\n');
    expect(lines[0]).toBe(pathCsvColumns(robot).join(','));
    expect(lines[0]).toContain(robot === 'five-bar' ? 's,x,y,theta1_deg,theta2_deg' : 's,x,y,phi_deg,theta1_deg,theta2_deg,theta3_deg');
    expect(lines.length - 1).toBe(path.samples.length + path.events.length);
    for (const line of lines.slice(1)) expect(line.split(',')).toHaveLength(pathCsvColumns(robot).length);
  });

  test('numbers: 12 significant digits, "." decimals, no locale, 0 for -0', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e12, max: 1e12 }), (v) => {
        const text = formatCsvNumber(v);
        expect(text).toMatch(DECIMAL);
        const digits = (text.split('e')[0] ?? '').replace(/^-/, '').replace('.', '').replace(/^0+/, '');
        expect(digits.length).toBeLessThanOrEqual(12);
        expect(Math.abs(Number(text) - v)).toBeLessThanOrEqual(5e-12 * Math.abs(v));
      }),
      { seed: 1314, numRuns: 500 },
    );
    expect(formatCsvNumber(-0)).toBe('0');
    expect(formatCsvNumber(Math.PI)).toBe('3.14159265359');
    // The exporter never calls toLocaleString: a language with decimal commas changes nothing.
    expect(formatCsvNumber(1234.5)).toBe((1234.5).toPrecision(12).replace(/0+$/, ''));
  });

  test('events are rows of their own, marked singular only for type-1 and type-2', () => {
    const [robot, , path] = paths[0] as [PathRobot, string, TrackedPath];
    const lines = pathCsv(robot, path).trimEnd().split('\n').slice(1);
    const singular = pathCsvColumns(robot).indexOf('singular');
    const marked = lines.filter((l) => l.split(',')[singular] === '1').length;
    expect(marked).toBe(path.events.filter((e) => e.kind === 'type1' || e.kind === 'type2').length);
    expect(path.events.length).toBeGreaterThan(0);
  });
});

/**
 * The file as a spreadsheet in a comma-decimal locale (LibreOffice or Excel in Spanish) saves it: ';' between cells,
 * ',' decimals, text cells quoted, CRLF line ends and a byte-order mark. Built here from the lab's own file, cell by cell.
 */
function asSpreadsheetWrites(csv: string): string {
  const lines = csv.trimEnd().split('\n').map((line) =>
    line
      .split(',')
      .map((cell) => (cell === '' ? '' : DECIMAL.test(cell) ? cell.replace('.', ',') : `"${cell}"`))
      .join(';'),
  );
  return `\uFEFF${lines.join('\r\n')}\r\n`;
}

describe('export → import', () => {
  const forms = paths.flatMap(([robot, name, path]) => [
    [robot, name, 'as the lab writes it', path, pathCsv(robot, path)] as const,
    [robot, name, 'as a comma-decimal spreadsheet saves it', path, asSpreadsheetWrites(pathCsv(robot, path))] as const,
  ]);
  test.each(forms)('%s (%s), %s: the same samples to 1e-10', (robot, _name, _form, path, text) => {
    const parsed = parsePathCsv(text, robot);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    const rows = pathCsvRows(path);
    const { s, poses, angles } = parsed.table;
    expect(s).toHaveLength(rows.length);
    rows.forEach(({ sample }, k) => {
      expect(Math.abs((s[k] as number) - sample.s)).toBeLessThan(1e-10);
      const pose = poses?.[k], theta = angles?.[k];
      expect(Math.abs((pose?.x ?? NaN) - sample.pose.x)).toBeLessThan(1e-10);
      expect(Math.abs((pose?.y ?? NaN) - sample.pose.y)).toBeLessThan(1e-10);
      if (robot === '3rrr') expect(Math.abs(angleDiff(pose?.phi ?? NaN, sample.pose.phi ?? 0))).toBeLessThan(1e-10);
      sample.theta.forEach((t, i) => {
        expect(Math.abs(angleDiff(theta?.[i] ?? NaN, t))).toBeLessThan(1e-10);
      });
    });
  });

  test('the spreadsheet form really is the other separator: no "," between cells, a "," in every decimal', () => {
    const text = asSpreadsheetWrites(pathCsv('five-bar', paths[0]?.[2] as TrackedPath));
    const second = text.split('\r\n')[1] ?? '';
    expect(second.split(';').length).toBe(pathCsvColumns('five-bar').length);
    expect(second).toMatch(/;-?\d+,\d+;/);
    expect(second).not.toContain('.');
    expect(text.split('\r\n')[0]).toBe(`\uFEFF${pathCsvColumns('five-bar').map((c) => `"${c}"`).join(';')}`);
  });

  test('a joint-angle file played back with the forward solver gives the exported postures', () => {
    const path = trackedPath(fiveBarForwardSolver(fiveBar, (s) => [1 - 2 * s, 2 - 1.5 * s], 1), [0, 0.25, 0.5, 0.75, 1]);
    const parsed = parsePathCsv(pathCsv('five-bar', path), 'five-bar');
    if (!parsed.ok) throw new Error('refused');
    const angles = parsed.table.angles ?? [];
    const replay = trackedPath(fiveBarForwardSolver(fiveBar, tablePathFunction(parsed.table.s, angles), 1), parsed.table.s);
    replay.samples.forEach((p, k) => {
      const q = pathCsvRows(path)[k]?.sample;
      expect(p.reachable).toBe(q?.reachable);
      expect(Math.hypot(p.pose.x - (q?.pose.x ?? NaN), p.pose.y - (q?.pose.y ?? NaN))).toBeLessThan(1e-9);
    });
  });
});

describe('bad files are refused with the line and column', () => {
  const header = 's,x,y,theta1_deg,theta2_deg';
  const good = (n: number): string[] => Array.from({ length: n }, (_, k) => `${k / Math.max(1, n - 1)},0.5,1.5,${10 + k},${120 - k}`);
  const file = (rows: string[], head = header): string => [head, ...rows].join('\n');
  test.each([
    ['text in a value', file([...good(3), '1,0.5,abc,10,20']), 5, 'y', 'noticeCsvNotNumber'],
    ['a missing column in a row', file([...good(2), '1,0.5,1.5,10']), 4, 'theta2_deg', 'noticeCsvMissingValue'],
    ['an empty value', file(['0,0.5,,10,20', ...good(2)]), 2, 'y', 'noticeCsvMissingValue'],
    ['NaN', file([...good(1), '0.5,NaN,1,10,20', '1,0,0,0,0']), 3, 'x', 'noticeCsvNotFinite'],
    ['Infinity', file([...good(4), '1,0,0,-Infinity,0']), 6, 'theta1_deg', 'noticeCsvNotFinite'],
    // Issue 20 §5: a semicolon file is read now (this case was refused for its header before); one row is not a path.
    ['one row (of a semicolon file)', 's;x;y;theta1_deg;theta2_deg\n0;0,5;1;2;3', 2, null, 'noticeCsvOneRow'],
    ['one row (of a comma file)', file(good(1)), 2, null, 'noticeCsvOneRow'],
    ['one row among blank lines', `${header}\n\n${good(1)[0] ?? ''}\n\n`, 3, null, 'noticeCsvOneRow'],
    ['a header with both separators', 's;x,y;theta1_deg;theta2_deg\n0;0,5;1;2;3\n1;1;1;1;1', 1, null, 'noticeCsvMixedSeparators'],
    ['a header without a separator (tabs)', 's\tx\ty\n0\t0.5\t1\n1\t0.5\t1', 1, null, 'noticeCsvNoSeparator'],
    ['a row with commas in a semicolon file', 's;x;y\n0;0,5;1,5\n1,0.5,1.5', 3, null, 'noticeCsvRowSeparator'],
    ['a row with semicolons in a comma file', `${header}\n${good(1)[0] ?? ''}\n1;0.5;1.5;10;20`, 3, null, 'noticeCsvRowSeparator'],
    ['a grouped thousand in a semicolon file', 's;x;y\n0;0,5;1,5\n1;1.000,5;1', 3, 'x', 'noticeCsvNotNumber'],
    ['decimal commas in a comma file (too many cells)', `${header}\n0,0,5,1,5,10,20`, 2, null, 'noticeCsvExtraValue'],
    ['an error after a sep= line, on its editor line', 'sep=;\ns;x;y\n0;0,5;1\n1;abc;1', 4, 'x', 'noticeCsvNotNumber'],
    ['a header without the angle or pose columns', file(good(2), 's,X,Y,theta1_deg,theta2_dg'), 1, 'theta2_deg', 'noticeCsvMissingHeader'],
    ['a header with x but no y', file(good(2), 's,x,why,t1,t2'), 1, 'y', 'noticeCsvMissingHeader'],
    ['s going back', file(['0,0,0,0,0', '0.5,0,0,0,0', '0.25,0,0,0,0']), 4, 's', 'noticeCsvDecreasingS'],
    ['more values than columns', file(['0,0,0,0,0,7']), 2, null, 'noticeCsvExtraValue'],
    ['no rows', `${header}\n\n`, 1, null, 'noticeCsvEmpty'],
  ] as const)('%s', (_name, text, line, column, id) => {
    const parsed = parsePathCsv(text, 'five-bar');
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(parsed.line).toBe(line);
    expect(parsed.column).toBe(column);
    expect(parsed.notice.id).toBe(id);
    if (parsed.notice.id !== 'noticeCsvEmpty') expect(parsed.notice.values.line).toBe(String(line));
  });

  test('too many rows: the first row past 100 000 is named', () => {
    const rows = Array.from({ length: 100_001 }, (_, k) => `${k},1,1,0,0`);
    const parsed = parsePathCsv(file(rows), 'five-bar');
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) {
      expect(parsed.notice.id).toBe('noticeCsvTooManyRows');
      expect(parsed.line).toBe(100_002);
    }
    // Exactly the limit is accepted.
    expect(parsePathCsv(file(rows.slice(0, 100_000)), 'five-bar').ok).toBe(true);
  });

  test('a 3RRR pose file needs phi_deg; the joint angles are then optional', () => {
    expect(parsePathCsv('x,y\n1,1', '3rrr')).toMatchObject({ ok: false, line: 1, column: 'phi_deg' });
    const parsed = parsePathCsv('x,y,phi_deg\n1,1,90\n2,1,180', '3rrr');
    expect(parsed).toMatchObject({ ok: true, table: { s: [0, 1], angles: null } });
    if (parsed.ok) expect(parsed.table.poses?.[1]?.phi).toBeCloseTo(Math.PI, 15);
  });

  test('any text gives a result record, never an exception', () => {
    fc.assert(
      fc.property(fc.string({ unit: fc.constantFrom('0', '1', '.', ',', '\n', 'x', 'y', 's', 'e', '-', 'theta1_deg', 'theta2_deg', 'NaN', ' ', '\r') , maxLength: 80 }), (text) => {
        const parsed = parsePathCsv(`s,x,y,theta1_deg,theta2_deg\n${text}`, 'five-bar');
        expect(typeof parsed.ok).toBe('boolean');
        if (!parsed.ok) expect(parsed.line).toBeGreaterThanOrEqual(1);
      }),
      { seed: 1315, numRuns: 500 },
    );
  });
});

describe('separators and quotes, as spreadsheets write them', () => {
  const table = (text: string, robot: PathRobot = 'five-bar') => {
    const parsed = parsePathCsv(text, robot);
    if (!parsed.ok) throw new Error(`refused: ${parsed.notice.id} ${JSON.stringify(parsed.notice.values)}`);
    return parsed.table;
  };

  test('the separator comes from the header: the same poses from a comma file and a semicolon file', () => {
    const comma = table('s,x,y\n0,0.5,1.5\n1,-0.25,2e-3\n');
    const semicolon = table('s;x;y\n0;0,5;1,5\n1;-0,25;2e-3\n');
    expect(semicolon).toEqual(comma);
    expect(comma.poses?.[1]).toEqual({ x: -0.25, y: 0.002, phi: 0 });
  });

  test('a semicolon file may have "." decimals, or both in different cells: neither is ambiguous there', () => {
    expect(table('x;y\n0.5;1,5\n0,75;1.25').poses).toEqual([{ x: 0.5, y: 1.5, phi: 0 }, { x: 0.75, y: 1.25, phi: 0 }]);
  });

  test('quoted cells: the quotes go, "" is a quote, a separator inside quotes does not split', () => {
    const t = table('"s";"x";"y";"note"\n"0";"0,5";"1,5";"a ""quoted"" word; and a semicolon"\n"1";"0,75";"1";""');
    expect(t.s).toEqual([0, 1]);
    expect(t.poses?.map((p) => p.x)).toEqual([0.5, 0.75]);
    const c = table('s,x,y,note\n0,"0.5",1.5,"1,2,3"\n1,0.75,1,x');
    expect(c.poses?.map((p) => p.x)).toEqual([0.5, 0.75]);
  });

  test("a spreadsheet's padding is not a row or a value: empty rows of separators and empty cells past the header", () => {
    const t = table('x;y;\n0,5;1;\n;;\n0,75;1;;;\n');
    expect(t.poses?.map((p) => p.x)).toEqual([0.5, 0.75]);
  });

  test('Excel\'s "sep=;" first line names the separator, and the header is the line after it', () => {
    const t = table('sep=;\r\ntheta1_deg;theta2_deg\r\n120;60\r\n130,5;50\r\n');
    const degrees = t.angles?.map((a) => (a[0] as number) * (180 / Math.PI)) ?? [];
    expect(degrees).toHaveLength(2);
    expect(degrees[0]).toBeCloseTo(120, 12);
    expect(degrees[1]).toBeCloseTo(130.5, 12);
  });

  test('a 3RRR file in a semicolon spreadsheet: poses with φ in degrees', () => {
    const t = table('x;y;phi_deg\n1;0,6;10\n1,1;0,6;-12,5', '3rrr');
    expect(t.poses?.[1]?.x).toBe(1.1);
    expect(t.poses?.[1]?.phi).toBeCloseTo((-12.5 * Math.PI) / 180, 15);
  });

  test('any text after a semicolon header gives a result record, never an exception', () => {
    fc.assert(
      fc.property(fc.string({ unit: fc.constantFrom('0', '1', '.', ',', ';', '"', '\n', 'x', 'e', '-', ' ', '\r'), maxLength: 80 }), (text) => {
        const parsed = parsePathCsv(`s;x;y\n${text}`, 'five-bar');
        expect(typeof parsed.ok).toBe('boolean');
        if (!parsed.ok) expect(parsed.line).toBeGreaterThanOrEqual(1);
        else expect(parsed.table.s.length).toBeGreaterThanOrEqual(2);
      }),
      { seed: 2005, numRuns: 500 },
    );
  });
});
