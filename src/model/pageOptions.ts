// Page-level URL options an instructor sets for embedding: embed, hint, lock, modes, panels, parent, lang, preset; refused values become notices.
import type { KinematicsMode } from './labTypes';
import { notice, type Notice } from './notice';
import { listItems, parseChoice, readValue } from './queryValues';

export type PanelId = 'p1' | 'p2' | 'p3' | 'p4';
export const PANEL_IDS: readonly PanelId[] = ['p1', 'p2', 'p3', 'p4'];
export type Language = 'en' | 'es';
export const LANGUAGES: readonly Language[] = ['en', 'es'];

export type PageOptions = {
  /** The lab alone, without the page chrome, fitting its frame. */
  embed: boolean;
  /** An embedded lab shows the first-visit hint too (hint=1; a page of its own always does, issue 20 §4). */
  hint: boolean;
  /** Geometry (magenta) handles are off. */
  lockGeometry: boolean;
  /** A fixed kinematics mode (the selector is hidden), or null for both. */
  fixedMode: KinematicsMode | null;
  /** Panels shown; p1 (the robot) is always shown. */
  panels: ReadonlySet<PanelId>;
  /** Origins trusted to send "set state" messages. */
  parents: readonly string[];
  /** Explicit language, or null to follow the browser. */
  lang: Language | null;
  /** Named preset to start from, or null. */
  preset: string | null;
};

export const DEFAULT_PAGE_OPTIONS: PageOptions = {
  embed: false,
  hint: false,
  lockGeometry: false,
  fixedMode: null,
  panels: new Set(PANEL_IDS),
  parents: [],
  lang: null,
  preset: null,
};

/** A web origin such as https://course.example.edu (scheme, host, optional port; nothing else). */
export function isOrigin(text: string): boolean {
  try {
    const url = new URL(text);
    return (url.protocol === 'https:' || url.protocol === 'http:') && url.origin === text;
  } catch {
    return false;
  }
}

export function parsePageOptions(params: URLSearchParams): { options: PageOptions; notices: Notice[] } {
  const notices: Notice[] = [];
  const options: PageOptions = { ...DEFAULT_PAGE_OPTIONS };
  for (const key of ['embed', 'hint'] as const) {
    const value = readValue(params, key, (raw) => parseChoice(key, raw, ['1', '0']), notices);
    if (value !== undefined) options[key] = value === '1';
  }
  const lock = params.get('lock');
  if (lock !== null) {
    if (lock === 'geometry' || lock === '') options.lockGeometry = lock === 'geometry';
    else notices.push(notice('noticeChoice', { key: 'lock', raw: lock, choices: 'geometry' }));
  }
  // "fk,ik" is both modes too.
  const modes = readValue(params, 'modes', (raw) => parseChoice('modes', raw === 'fk,ik' ? 'both' : raw, ['fk', 'ik', 'both'] as const), notices);
  if (modes !== undefined && modes !== 'both') options.fixedMode = modes;
  const panels = params.get('panels');
  if (panels !== null) {
    const list = listItems(panels);
    const bad = list.filter((p) => !(PANEL_IDS as readonly string[]).includes(p));
    if (bad.length > 0 || list.length === 0) notices.push(notice('noticeChoice', { key: 'panels', raw: panels, choices: 'p1, p2, p3, p4' }));
    else options.panels = new Set(['p1', ...list] as PanelId[]);
  }
  const parent = params.get('parent');
  if (parent !== null) {
    const list = listItems(parent);
    const bad = list.filter((p) => !isOrigin(p));
    if (bad.length > 0) notices.push(notice('noticeNotOrigin', { raw: bad.join(',') }));
    options.parents = list.filter(isOrigin);
  }
  options.lang = readValue(params, 'lang', (raw) => parseChoice('lang', raw, LANGUAGES), notices) ?? null;
  options.preset = params.get('preset');
  return { options, notices };
}

/** The page options as query entries, only where they differ from the defaults (for shared links). */
export function pageOptionEntries(o: PageOptions): [string, string][] {
  const out: [string, string][] = [];
  if (o.embed) out.push(['embed', '1']);
  if (o.hint) out.push(['hint', '1']);
  if (o.lockGeometry) out.push(['lock', 'geometry']);
  if (o.fixedMode) out.push(['modes', o.fixedMode]);
  if (o.panels.size < PANEL_IDS.length) out.push(['panels', PANEL_IDS.filter((p) => o.panels.has(p)).join(',')]);
  if (o.parents.length > 0) out.push(['parent', o.parents.join(',')]);
  if (o.lang) out.push(['lang', o.lang]);
  return out;
}
