// CSV of a tracked path (issue 13 §4): export with a header naming each column and unit, '.' decimals and ',' separators in every language, 12 significant digits; import of poses or joint angles, refused with the line and column.
import type { PathEvent, PathSample, Sign, TrackedPath } from '../core';
import { MAX_PATH_SAMPLES } from '../core';
import { notice, type Notice } from './notice';
import { formatSigns } from './queryValues';

export type PathRobot = 'five-bar' | '3rrr';

const DEG = 180 / Math.PI;

/** Pose and angle columns of each robot (the importer reads these; the exporter writes these and more). */
export const PATH_CSV_POSE_COLUMNS: Readonly<Record<PathRobot, readonly string[]>> = { 'five-bar': ['x', 'y'], '3rrr': ['x', 'y', 'phi_deg'] };
export const PATH_CSV_ANGLE_COLUMNS: Readonly<Record<PathRobot, readonly string[]>> = {
  'five-bar': ['theta1_deg', 'theta2_deg'],
  '3rrr': ['theta1_deg', 'theta2_deg', 'theta3_deg'],
};

/** Every exported column, in order: s, the pose, the angles, branch labels, reachable, singular and 1/κ. */
export function pathCsvColumns(robot: PathRobot): string[] {
  const labels = robot === 'five-bar' ? ['assembly_mode', 'working_modes'] : ['working_modes'];
  return ['s', ...PATH_CSV_POSE_COLUMNS[robot], ...PATH_CSV_ANGLE_COLUMNS[robot], ...labels, 'reachable', 'singular', 'inverse_kappa'];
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

function rowCells(robot: PathRobot, { sample, event }: PathCsvRow): string[] {
  const p = sample.pose;
  const pose = robot === 'five-bar' ? [p.x, p.y] : [p.x, p.y, (p.phi ?? 0) * DEG];
  const labels = robot === 'five-bar' ? [sample.assemblyMode === null ? '' : signCell([sample.assemblyMode]), signCell(sample.workingModes)] : [signCell(sample.workingModes)];
  const singular = event !== null && (event.kind === 'type1' || event.kind === 'type2');
  return [
    formatCsvNumber(sample.s),
    ...pose.map(formatCsvNumber),
    ...sample.theta.map((t) => formatCsvNumber(t * DEG)),
    ...labels,
    sample.reachable ? '1' : '0',
    singular ? '1' : '0',
    sample.measures ? formatCsvNumber(sample.measures.inverseKappa) : '',
  ];
}

/** The whole file: header, then pathCsvRows, '\n' line ends, ',' separators; no cell ever needs quoting. */
export function pathCsv(robot: PathRobot, path: TrackedPath): string {
  const lines = [pathCsvColumns(robot).join(',')];
  for (const row of pathCsvRows(path)) lines.push(rowCells(robot, row).join(','));
  return `${lines.join('\n')}\n`;
}

/** What a file holds: s (its column, or even spacing), and poses (radians) and/or crank angles (radians) when their columns are there. */
export type PathCsvTable = { s: number[]; poses: { x: number; y: number; phi: number }[] | null; angles: number[][] | null };

/** The table, or why the file was refused: the first bad line (1 = header) and column. Never throws. */
export type PathCsvResult = { ok: true; table: PathCsvTable } | { ok: false; notice: Notice; line: number; column: string | null };

/** A plain decimal such as 1.5, -.25 or 2e-3 (as queryValues reads numbers). */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const NON_FINITE = /^[+-]?(nan|inf|infinity)$/i;

const refuse = (line: number, column: string | null, n: Notice): PathCsvResult => ({ ok: false, notice: n, line, column });

/** Parses an exported (or hand-made) file of `robot`: the header names the columns, in any order; other columns are ignored. */
export function parsePathCsv(text: string, robot: PathRobot): PathCsvResult {
  const lines = text.replace(/^\uFEFF/, '').split(/\r?\n/);
  const header = (lines[0] ?? '').split(',').map((c) => c.trim());
  // Blank lines (a final newline, say) are skipped; every other line is a row, numbered as an editor numbers it.
  const rows: { line: number; cells: string[] }[] = [];
  for (let i = 1; i < lines.length; i++) {
    const raw = lines[i] as string;
    if (raw.trim() === '') continue;
    if (rows.length === MAX_PATH_SAMPLES) return refuse(i + 1, null, notice('noticeCsvTooManyRows', { line: String(i + 1), max: String(MAX_PATH_SAMPLES) }));
    rows.push({ line: i + 1, cells: raw.split(',').map((c) => c.trim()) });
  }
  if (rows.length === 0) return refuse(1, null, notice('noticeCsvEmpty'));
  const at = (name: string): number => header.indexOf(name);
  const poseColumns = PATH_CSV_POSE_COLUMNS[robot], angleColumns = PATH_CSV_ANGLE_COLUMNS[robot];
  const hasPose = poseColumns.every((c) => at(c) >= 0), hasAngles = angleColumns.every((c) => at(c) >= 0);
  if (!hasPose && !hasAngles) {
    // Name the first missing column of the set the header began (x → poses), else of the joint angles.
    const wanted = poseColumns.some((c) => at(c) >= 0) ? poseColumns : angleColumns;
    const missing = wanted.find((c) => at(c) < 0) ?? '';
    return refuse(1, missing, notice('noticeCsvMissingHeader', { column: missing, pose: poseColumns.join(', '), angles: angleColumns.join(', ') }));
  }
  const used = ['s', ...(hasPose ? poseColumns : []), ...(hasAngles ? angleColumns : [])].filter((c) => at(c) >= 0);
  const values: number[][] = [];
  for (const { line, cells } of rows) {
    if (cells.length > header.length) {
      return refuse(line, null, notice('noticeCsvExtraValue', { line: String(line), count: String(cells.length), columns: String(header.length) }));
    }
    const row: number[] = [];
    for (const name of used) {
      const index = at(name);
      const cell = cells[index];
      if (cell === undefined || cell === '') return refuse(line, name, notice('noticeCsvMissingValue', { line: String(line), column: name, index: String(index + 1) }));
      if (NON_FINITE.test(cell)) return refuse(line, name, notice('noticeCsvNotFinite', { line: String(line), column: name, raw: cell }));
      const v = DECIMAL.test(cell) ? Number(cell) : Number.NaN;
      if (!Number.isFinite(v)) return refuse(line, name, notice(DECIMAL.test(cell) ? 'noticeCsvNotFinite' : 'noticeCsvNotNumber', { line: String(line), column: name, raw: cell }));
      row.push(v);
    }
    values.push(row);
  }
  const column = (name: string): number[] => values.map((r) => r[used.indexOf(name)] as number);
  let s: number[];
  if (at('s') >= 0) {
    s = column('s');
    for (let k = 1; k < s.length; k++) {
      if ((s[k] as number) < (s[k - 1] as number)) return refuse((rows[k] as { line: number }).line, 's', notice('noticeCsvDecreasingS', { line: String((rows[k] as { line: number }).line), raw: (rows[k] as { cells: string[] }).cells[at('s')] ?? '' }));
    }
  } else s = values.map((_, k) => (values.length === 1 ? 0 : k / (values.length - 1)));
  const xs = hasPose ? column('x') : [], ys = hasPose ? column('y') : [];
  const phis = hasPose && robot === '3rrr' ? column('phi_deg') : [];
  const angleValues = hasAngles ? angleColumns.map(column) : [];
  return {
    ok: true,
    table: {
      s,
      poses: hasPose ? xs.map((x, k) => ({ x, y: ys[k] as number, phi: (phis[k] ?? 0) / DEG })) : null,
      angles: hasAngles ? values.map((_, k) => angleValues.map((c) => (c[k] as number) / DEG)) : null,
    },
  };
}
