// Input checks shared by every solver: non-finite numbers and non-positive lengths throw a RangeError naming the field.

export function assertFinite(value: number, field: string): void {
  if (!Number.isFinite(value)) throw new RangeError(`${field} must be a finite number (got ${String(value)})`);
}

export function assertPositiveLength(value: number, field: string): void {
  assertFinite(value, field);
  if (!(value > 0)) throw new RangeError(`${field} must be a length > 0 (got ${String(value)})`);
}

/** Checks every listed field of a record; lengths must also be > 0. */
export function assertGeometry<T extends Record<string, number>>(
  geometry: T,
  lengths: readonly (keyof T & string)[],
  others: readonly (keyof T & string)[] = [],
): void {
  for (const field of others) assertFinite(geometry[field] as number, field);
  for (const field of lengths) assertPositiveLength(geometry[field] as number, field);
}
