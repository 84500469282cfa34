// The one query mechanism: a robot declares its link keys once, and every robot's link is read with the same notices and written with the same rounding.
import type { Sign } from '../core';
import { DEXTERITY_KEYS } from './dexterityQuery';
import type { KinematicsMode } from './labTypes';
import { LENGTH_RANGE, OFFSET_RANGE, POSITION_RANGE } from './limits';
import { notice, type Notice } from './notice';
import type { ParameterKind } from './typedValue';
import { degrees, formatQueryNumber, formatSigns, givenValues, parseChoice, parseNumber, parseSigns, radians, readValue, type Parsed, type Range } from './queryValues';

export const ANGLE_RANGE = { min: -360, max: 360 } as const;

/** What a number stands for: an angle is written in degrees (radians in the state), the others in model units. */
export type NumberKind = ParameterKind | 'offset';
const KIND_RANGE: Readonly<Record<NumberKind, Range>> = { angle: ANGLE_RANGE, position: POSITION_RANGE, length: LENGTH_RANGE, offset: OFFSET_RANGE };

/** A design key: a bar length, or an offset that may be zero or negative. */
export type GeometryKey = { readonly kind: 'length' | 'offset'; readonly range?: Range };
export const LENGTH = { kind: 'length' } as const;
export const OFFSET = { kind: 'offset' } as const;

export type NumberKey = {
  readonly kind: NumberKind;
  /** A range other than its kind's. */
  readonly range?: Range;
  /** The mode this key is an input of: the posture of that mode closes from the given ones. */
  readonly input?: KinematicsMode;
  /**
   * In this mode, when the link gives the mode's input, the key is only what the lab wrote of the drawn posture and is
   * not read (the 3RRR's x and y of a complex root, drawn from its real parts, may lie beyond a typed position's range).
   */
  readonly derivedIn?: KinematicsMode;
  /** Written only when the robot gives a value. */
  readonly optional?: true;
};
/** What only a number key has, absent from the others (so any key may be asked for it). */
type NotNumber = { readonly kind?: never; readonly input?: never; readonly derivedIn?: never };
/** Branch signs such as `+-`, `signs` of them. */
export type SignKey = NotNumber & { readonly signs: number };
/** A value of the robot's own format (the 3RRR's roots' numbers): it parses it, and writes it as text. */
export type OwnKey<T> = NotNumber & { readonly parse: (key: string, raw: string) => Parsed<T>; readonly optional?: true };
export type PostureKey = NumberKey | SignKey | OwnKey<unknown>;

/** The usual inputs: joint angles of the forward mode, the position and angle of the inverse mode's task pose. */
export const FK_ANGLE = { kind: 'angle', input: 'fk' } as const;
export const IK_POSITION = { kind: 'position', input: 'ik' } as const;
export const IK_ANGLE = { kind: 'angle', input: 'ik' } as const;

/**
 * A robot's link keys, each object's keys in link order (never integer-like, which objects would list first); declare
 * one `as const satisfies RobotQuerySchema`, so the values it reads and writes are typed by key.
 */
export type RobotQuerySchema = {
  /** The `robot=` value. */
  readonly robot: string;
  /** The design keys. */
  readonly geometry: Readonly<Record<string, GeometryKey>>;
  /**
   * The posture keys, as they are written. They are read, and refused, in today's order of notices: the signs first,
   * then the numbers, then the robot's own values.
   */
  readonly posture: Readonly<Record<string, PostureKey>>;
  /** Keys the robot's lab reads itself (the 3RRR's p2 view). */
  readonly labKeys?: readonly string[];
};

/** `N` signs (parseSigns gives exactly the declared count). */
type Signs<N extends number, T extends Sign[] = []> = number extends N ? Sign[] : T['length'] extends N ? T : Signs<N, [...T, Sign]>;
type ReadOf<K> = K extends { readonly signs: infer N extends number } ? Signs<N> : K extends OwnKey<infer T> ? T : number;
type WrittenOf<K> = K extends SignKey ? readonly Sign[] : K extends NumberKey ? number : string;
type Posture<S extends RobotQuerySchema> = S['posture'];
type Optional<S extends RobotQuerySchema, K extends keyof Posture<S>> = Posture<S>[K] extends { readonly optional: true } ? K : never;

export type GeometryOf<S extends RobotQuerySchema> = Record<keyof S['geometry'] & string, number>;
/** What a link gave for each posture key, in state units (radians for angles): absent when not given or refused. */
export type PostureValues<S extends RobotQuerySchema> = { readonly [K in keyof Posture<S>]?: ReadOf<Posture<S>[K]> };
/** What the robot writes for each posture key, in state units; the optional ones may be left out. */
export type PostureEntries<S extends RobotQuerySchema> = {
  readonly [K in keyof Posture<S> as K extends Optional<S, K> ? never : K]: WrittenOf<Posture<S>[K]>;
} & { readonly [K in keyof Posture<S> as Optional<S, K>]?: WrittenOf<Posture<S>[K]> | undefined };

export type QueryResult<T> = { state: T; notices: Notice[] };

/** How the robot takes one mode's input (fk: the joints, ik: the task pose). */
export type InputRule = {
  /**
   * Closes the robot from this input into the state; `own`: it is the mode's input, else the other mode's, used only
   * because the mode's own is absent. False, the state untouched, when it cannot close.
   */
  readonly close: (own: boolean) => boolean;
  /**
   * Takes the mode's own input although the robot cannot close with it: the lab draws it broken, as after a drag, so a
   * link restores what was on screen. Without it such an input is refused with a notice.
   */
  readonly keep?: () => void;
};

/**
 * The robot's posture rule: given what the link gave and the state read so far (the base with the link's mode and
 * design), it sets what the link's signs change and says how each mode's input goes into the state.
 */
export type PostureRule<S extends RobotQuerySchema, B> = (given: PostureValues<S>, state: B) => { readonly fk: InputRule; readonly ik: InputRule };

const inputKeys = (s: RobotQuerySchema, mode: KinematicsMode): string[] =>
  Object.entries(s.posture).flatMap(([key, k]) => (k.input === mode ? [key] : []));
/** A posture key's value, in state units. */
function parseKey(key: string, raw: string, k: PostureKey | GeometryKey): Parsed<unknown> {
  if ('signs' in k) return parseSigns(key, raw, k.signs);
  if ('parse' in k) return k.parse(key, raw);
  const angle = k.kind === 'angle';
  const parsed = parseNumber(key, raw, k.range ?? KIND_RANGE[k.kind], angle ? '°' : '');
  return parsed.ok && angle ? { ok: true, value: radians(parsed.value) } : parsed;
}

/**
 * Applies the link on top of `base`: every refused value leaves the base's and adds a notice. The mode's own input
 * wins; the other one is used only when the mode's input is absent, and must close. A mode's own input that cannot
 * close is kept (InputRule.keep) or refused: noticeNoRealPosture (fk), noticeOutsideWorkspace (ik).
 */
export function readRobotQuery<S extends RobotQuerySchema, B extends { readonly mode: KinematicsMode; readonly geometry: Readonly<GeometryOf<S>> }>(
  schema: S,
  params: URLSearchParams,
  base: B,
  rule: PostureRule<S, B>,
): QueryResult<B> & { given: PostureValues<S> } {
  const notices: Notice[] = [];
  const values: Record<string, unknown> = {};
  const read = (key: string, parse: (raw: string) => Parsed<unknown>, into = values): void => {
    const v = readValue(params, key, parse, notices);
    if (v !== undefined) into[key] = v;
  };
  const geometry: Record<string, number> = { ...base.geometry };
  for (const [key, k] of Object.entries(schema.geometry)) read(key, (raw) => parseKey(key, raw, k), geometry);
  const mode = readValue(params, 'mode', (raw) => parseChoice('mode', raw, ['fk', 'ik'] as const), notices) ?? base.mode;
  const derived = inputKeys(schema, mode).some((key) => params.has(key));
  for (const kind of ['signs', 'kind', 'parse']) {
    for (const [key, k] of Object.entries(schema.posture)) {
      if (kind in k && !(k.derivedIn === mode && derived)) read(key, (raw) => parseKey(key, raw, k));
    }
  }

  const state = { ...base, mode, geometry };
  // The cast names what the loops above built: every declared key, parsed by its kind.
  const inputRules = rule(values as PostureValues<S>, state);
  const has = (m: KinematicsMode): boolean => inputKeys(schema, m).some((key) => key in values);
  // The mode's own input wins; the other one is used only when the mode's own is absent.
  const input = has(mode) ? mode : mode === 'fk' ? 'ik' : 'fk';
  const inputRule = inputRules[input];
  if (has(input) && !inputRule.close(input === mode)) {
    if (input === mode && inputRule.keep) inputRule.keep();
    else {
      const text = givenValues(params, inputKeys(schema, input));
      notices.push(input === 'fk' ? notice('noticeNoRealPosture', { angles: text }) : notice('noticeOutsideWorkspace', { position: text }));
    }
  }
  return { state, notices, given: values as PostureValues<S> };
}

/** The link entries of a state: robot, mode, the design, then the posture keys in declared order (numbers rounded by formatQueryNumber). */
export function writeRobotQuery<S extends RobotQuerySchema>(
  schema: S,
  mode: KinematicsMode,
  geometry: Readonly<GeometryOf<S>>,
  posture: PostureEntries<S>,
): [string, string][] {
  // Read by key: every declared key has its value (the optional ones may be undefined).
  const given = { ...geometry, ...posture } as Readonly<Record<string, number | string | readonly Sign[] | undefined>>;
  const entries: [string, string][] = [['robot', schema.robot], ['mode', mode]];
  for (const [key, k] of Object.entries<PostureKey>({ ...schema.geometry, ...schema.posture })) {
    const v = given[key];
    if (v !== undefined) entries.push([key, typeof v === 'number' ? formatQueryNumber(k.kind === 'angle' ? degrees(v) : v) : typeof v === 'object' ? formatSigns(v) : v]);
  }
  return entries;
}

/** Every key the robot's lab reads from a link (page options aside), in link order. */
export const robotQueryKeys = (s: RobotQuerySchema): string[] => [
  'mode',
  ...Object.keys({ ...s.geometry, ...s.posture }),
  ...(s.labKeys ?? []),
  ...DEXTERITY_KEYS,
  'path',
  'at',
];

/** True when every key of `params` is one of `keys` (and there is at least one): a query that changes only those. */
export function onlyKeys(params: URLSearchParams, keys: ReadonlySet<string>): boolean {
  let any = false;
  for (const key of params.keys()) {
    if (!keys.has(key)) return false;
    any = true;
  }
  return any;
}
