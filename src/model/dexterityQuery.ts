// The link keys of issue 12's views, shared by both robots: dex (what is shown: map, vel, force) and load (Fx,Fy, and M on the 3RRR); refused values become notices and leave the state as it was.
import { notice, type Notice } from './notice';
import { formatQueryNumber, listItems, parseNumber } from './queryValues';

/** What is shown and the load: force in force units, moment M in length × force (counter-clockwise positive). */
export type DexterityOptions = { map: boolean; velocity: boolean; force: boolean; load: boolean; Fx: number; Fy: number; M: number };

export const DEXTERITY_KEYS = ['dex', 'load'] as const;
export const DEXTERITY_DEFAULT: Readonly<DexterityOptions> = { map: false, velocity: false, force: false, load: false, Fx: 0, Fy: -1, M: 0 };
/** The largest force component or moment a link takes. */
export const LOAD_RANGE = { min: -100, max: 100 } as const;
const SHOWN = { map: 'map', vel: 'velocity', force: 'force' } as const;
type ShownWord = keyof typeof SHOWN;

/** Reads `dex` and `load` on top of `base`; `withMoment`: the robot takes a moment (the 3RRR). */
export function parseDexterityQuery(params: URLSearchParams, base: Readonly<DexterityOptions>, withMoment: boolean): { options: DexterityOptions; notices: Notice[] } {
  const options = { ...base };
  const notices: Notice[] = [];
  const dex = params.get('dex');
  if (dex !== null) {
    const words = listItems(dex).filter((w) => w !== 'none');
    if (words.every((w): w is ShownWord => w in SHOWN)) {
      for (const key of Object.values(SHOWN)) options[key] = false;
      for (const w of words) options[SHOWN[w]] = true;
    } else notices.push(notice('noticeChoice', { key: 'dex', raw: dex, choices: 'map, vel, force, none' }));
  }
  const load = params.get('load');
  if (load !== null) {
    if (load === 'off') options.load = false;
    else {
      const parts = load.split(',');
      const counts = withMoment ? [2, 3] : [2];
      const parsed = parts.map((p) => parseNumber('load', p, LOAD_RANGE));
      if (!counts.includes(parts.length) || parsed.some((p) => !p.ok)) {
        notices.push(notice('noticeLoad', { raw: load, form: withMoment ? 'Fx,Fy,M' : 'Fx,Fy', min: String(LOAD_RANGE.min), max: String(LOAD_RANGE.max) }));
      } else {
        const [fx, fy, m] = parsed.map((p) => (p.ok ? p.value : 0));
        options.load = true;
        options.Fx = fx ?? 0;
        options.Fy = fy ?? 0;
        options.M = withMoment ? (m ?? 0) : 0;
      }
    }
  }
  return { options, notices };
}

/** The link entries of `o`, only where something is on (a link without them shows none of these views). */
export function dexterityQueryEntries(o: Readonly<DexterityOptions>, withMoment: boolean): [string, string][] {
  const shown = (Object.keys(SHOWN) as ShownWord[]).filter((w) => o[SHOWN[w]]);
  const out: [string, string][] = [];
  if (shown.length > 0) out.push(['dex', shown.join(',')]);
  if (o.load) out.push(['load', [o.Fx, o.Fy, ...(withMoment ? [o.M] : [])].map(formatQueryNumber).join(',')]);
  return out;
}
