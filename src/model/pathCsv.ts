// CSV of a tracked path (issue 13 §4): export with a header naming each column and unit, '.' decimals and ',' separators in every language, 12 significant digits; import of poses or joint angles, also as comma-decimal spreadsheets write them (';' separators, ',' decimals; issue 20 §5), refused with the line and column.
import type { PathEvent, PathSample, Sign, TrackedPath } from '../core';
import { MAX_PATH_SAMPLES } from '../core';
import { notice, type Notice } from './notice';
import { pathJointColumns, pathPoseColumns, type PathRobotSpec } from './pathRobot';
import { formatSigns } from './queryValues';

const DEG = 180 / Math.PI;

/** Every exported column, in order: s, the pose, the joint variables, branch labels, reachable, singular and 1/κ (the importer reads the pose and joint columns). */
export function pathCsvColumns(robot: PathRobotSpec): string[] {
  return ['s', ...pathPoseColumns(robot), ...pathJointColumns(robot), ...robot.labels, 'reachable', 'singular', 'inverse_kappa'];
}

/** 12 significant digits, '.' decimals whatever the locale (toPrecision never localises), no trailing zeros, 0 for −0. */
export function formatCsvNumber(v: number): string {
  if (v === 0) return '0';
  const [mantissa = '', exponent] = v.toPrecision(12).split('e');
  const trimmed = mantissa.includes('.') ? mantissa.replace(/0+$/, '').replace(/\.$/, '') : mantissa;
  return exponent === undefined ? trimmed : `${trimmed}e${exponent}`;
}

/** One row per sample, and one per event at its own s (after the sample there): `singular` is 1 on type-1 and type-2 events. */
export type PathCsvRow = { sample: PathSample; event: PathEvent | null };

/** The rows of the exported file: samples and events merged by s. */
export function pathCsvRows(path: TrackedPath): PathCsvRow[] {
  const rows: PathCsvRow[] = path.samples.map((sample) => ({ sample, event: null }));
  for (const event of path.events) rows.push({ sample: event.sample, event });
  // Stable sort: at an equal s the sample comes before its event.
  return rows.sort((a, b) => a.sample.s - b.sample.s);
}

const signCell = (signs: readonly Sign[] | null): string => (signs ? formatSigns(signs) : '');

function rowCells(robot: PathRobotSpec, { sample, event }: PathCsvRow): string[] {
  const p = sample.pose;
  const pose = robot.orientation ? [p.x, p.y, (p.phi ?? 0) * DEG] : [p.x, p.y];
  const labels = robot.labels.map((l) => (l === 'assembly_mode' ? (sample.assemblyMode === null ? '' : signCell([sample.assemblyMode])) : signCell(sample.workingModes)));
  const singular = event !== null && (event.kind === 'type1' || event.kind === 'type2');
  return [
    formatCsvNumber(sample.s),
    ...pose.map(formatCsvNumber),
    ...sample.theta.map((t, i) => formatCsvNumber(robot.joints[i]?.unit === 'length' ? t : t * DEG)),
    ...labels,
    sample.reachable ? '1' : '0',
    singular ? '1' : '0',
    sample.measures ? formatCsvNumber(sample.measures.inverseKappa) : '',
  ];
}

/** The whole file: header, then pathCsvRows, '\n' line ends, ',' separators; no cell ever needs quoting. */
export function pathCsv(robot: PathRobotSpec, path: TrackedPath): string {
  const lines = [pathCsvColumns(robot).join(',')];
  for (const row of pathCsvRows(path)) lines.push(rowCells(robot, row).join(','));
  return `${lines.join('\n')}\n`;
}

/** What a file holds: s (its column, or even spacing), and poses (radians) and/or joint values (angles in radians, lengths as they are) when their columns are there. */
export type PathCsvTable = { s: number[]; poses: { x: number; y: number; phi: number }[] | null; angles: number[][] | null };

/** The table, or why the file was refused: the first bad line (1 = header) and column. Never throws. */
export type PathCsvResult = { ok: true; table: PathCsvTable } | { ok: false; notice: Notice; line: number; column: string | null };

/** A plain decimal such as 1.5, -.25 or 2e-3 (as queryValues reads numbers). */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const NON_FINITE = /^[+-]?(nan|inf|infinity)$/i;

/**
 * The column separators a file may use: ',' (with '.' decimals, as the lab writes it), and ';', which spreadsheets
 * write in comma-decimal locales (Spanish, French, German…), where a value may have ',' or '.' decimals.
 */
const SEPARATORS = [',', ';'] as const;
type Separator = (typeof SEPARATORS)[number];

/** Excel's first line naming the separator ("sep=;"), which it reads and writes. */
const SEP_LINE = /^sep=([,;])$/i;

/**
 * The cells of one line: split at `sep` outside double quotes (a spreadsheet quotes a cell it thinks needs it, "" for a
 * quote inside), each trimmed.
 */
export function csvCells(line: string, sep: Separator): string[] {
  if (!line.includes('"')) return line.split(sep).map((c) => c.trim());
  const cells: string[] = [];
  let cell = '';
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const c = line[i] as string;
    if (quoted) {
      if (c !== '"') cell += c;
      else if (line[i + 1] === '"') {
        cell += '"';
        i++;
      } else quoted = false;
    } else if (c === '"') quoted = true;
    else if (c === sep) {
      cells.push(cell.trim());
      cell = '';
    } else cell += c;
  }
  cells.push(cell.trim());
  return cells;
}

const refuse = (line: number, column: string | null, n: Notice): PathCsvResult => ({ ok: false, notice: n, line, column });

/**
 * Parses an exported (or hand-made, or spreadsheet-written) file of `robot`: the header names the columns, in any
 * order, other columns ignored; its separator (',' or ';') is the one the header line uses.
 */
export function parsePathCsv(text: string, robot: PathRobotSpec): PathCsvResult {
  const lines = text.replace(/^\uFEFF/, '').split(/\r?\n/);
  const sepLine = SEP_LINE.exec((lines[0] ?? '').trim());
  // Lines are numbered as an editor numbers them: the header is line 1, or 2 after a "sep=" line.
  const headerLine = sepLine ? 2 : 1;
  const headerText = lines[headerLine - 1] ?? '';
  const found = SEPARATORS.filter((c) => headerText.includes(c));
  const sep: Separator | undefined = sepLine ? (sepLine[1] as Separator) : found.length === 1 ? found[0] : undefined;
  if (!sep) {
    const id = found.length === 0 ? 'noticeCsvNoSeparator' : 'noticeCsvMixedSeparators';
    return refuse(headerLine, null, notice(id, { line: String(headerLine), found: found.join(' ') }));
  }
  const header = csvCells(headerText, sep);
  // Blank lines (a final newline, or a spreadsheet's empty row of separators) are skipped; every other line is a row.
  const rows: { line: number; cells: string[] }[] = [];
  for (let i = headerLine; i < lines.length; i++) {
    const raw = lines[i] as string;
    if (raw.trim() === '') continue;
    const cells = csvCells(raw, sep);
    if (cells.every((c) => c === '')) continue;
    if (rows.length === MAX_PATH_SAMPLES) return refuse(i + 1, null, notice('noticeCsvTooManyRows', { line: String(i + 1), max: String(MAX_PATH_SAMPLES) }));
    // Empty cells past the header's columns are a spreadsheet's padding, not values.
    while (cells.length > header.length && cells[cells.length - 1] === '') cells.pop();
    rows.push({ line: i + 1, cells });
  }
  if (rows.length === 0) return refuse(headerLine, null, notice('noticeCsvEmpty'));
  const at = (name: string): number => header.indexOf(name);
  const poseColumns = pathPoseColumns(robot), angleColumns = pathJointColumns(robot);
  const hasPose = poseColumns.every((c) => at(c) >= 0), hasAngles = angleColumns.every((c) => at(c) >= 0);
  if (!hasPose && !hasAngles) {
    // Name the first missing column of the set the header began (x → poses), else of the joint angles.
    const wanted = poseColumns.some((c) => at(c) >= 0) ? poseColumns : angleColumns;
    const missing = wanted.find((c) => at(c) < 0) ?? '';
    return refuse(headerLine, missing, notice('noticeCsvMissingHeader', { line: String(headerLine), column: missing, pose: poseColumns.join(', '), angles: angleColumns.join(', ') }));
  }
  const used = ['s', ...(hasPose ? poseColumns : []), ...(hasAngles ? angleColumns : [])].filter((c) => at(c) >= 0);
  const values: number[][] = [];
  for (const { line, cells } of rows) {
    // A row split by another separator than the header's is one cell holding it: say so, not "no value in column x".
    const other = SEPARATORS.find((c) => c !== sep && cells.length === 1 && (cells[0] as string).includes(c));
    if (other !== undefined && header.length > 1) {
      return refuse(line, null, notice('noticeCsvRowSeparator', { line: String(line), found: other, expected: sep }));
    }
    if (cells.length > header.length) {
      return refuse(line, null, notice('noticeCsvExtraValue', { line: String(line), count: String(cells.length), columns: String(header.length) }));
    }
    const row: number[] = [];
    for (const name of used) {
      const index = at(name);
      const cell = cells[index];
      if (cell === undefined || cell === '') return refuse(line, name, notice('noticeCsvMissingValue', { line: String(line), column: name, index: String(index + 1) }));
      if (NON_FINITE.test(cell)) return refuse(line, name, notice('noticeCsvNotFinite', { line: String(line), column: name, raw: cell }));
      // Where ',' does not separate columns it is a decimal comma (0,5), as a comma-decimal spreadsheet writes it.
      const decimal = sep === ',' ? cell : cell.replace(',', '.');
      const v = DECIMAL.test(decimal) ? Number(decimal) : Number.NaN;
      if (!Number.isFinite(v)) return refuse(line, name, notice(DECIMAL.test(decimal) ? 'noticeCsvNotFinite' : 'noticeCsvNotNumber', { line: String(line), column: name, raw: cell }));
      row.push(v);
    }
    values.push(row);
  }
  // One posture is not a path: there is nothing to play between.
  if (values.length === 1) return refuse((rows[0] as { line: number }).line, null, notice('noticeCsvOneRow', { line: String((rows[0] as { line: number }).line) }));
  const column = (name: string): number[] => values.map((r) => r[used.indexOf(name)] as number);
  let s: number[];
  if (at('s') >= 0) {
    s = column('s');
    for (let k = 1; k < s.length; k++) {
      if ((s[k] as number) < (s[k - 1] as number)) return refuse((rows[k] as { line: number }).line, 's', notice('noticeCsvDecreasingS', { line: String((rows[k] as { line: number }).line), raw: (rows[k] as { cells: string[] }).cells[at('s')] ?? '' }));
    }
  } else s = values.map((_, k) => k / (values.length - 1));
  const xs = hasPose ? column('x') : [], ys = hasPose ? column('y') : [];
  const phis = hasPose && robot.orientation ? column('phi_deg') : [];
  const angleValues = hasAngles ? angleColumns.map(column) : [];
  return {
    ok: true,
    table: {
      s,
      poses: hasPose ? xs.map((x, k) => ({ x, y: ys[k] as number, phi: (phis[k] ?? 0) / DEG })) : null,
      angles: hasAngles ? values.map((_, k) => angleValues.map((c, i) => (robot.joints[i]?.unit === 'length' ? (c[k] as number) : (c[k] as number) / DEG))) : null,
    },
  };
}
