// Option checks shared by the public constructors: each names the option and its allowed range,
// so bad input fails at construction with a message a user can act on, never as a NaN frame.
import type { ColorRepresentation } from 'three';
import { Color, Vector2, Vector3 } from 'three';

export interface NumberRange {
  min?: number;
  max?: number;
  /** Exclude min itself (for "positive"). */
  minExclusive?: boolean;
  integer?: boolean;
}

function describe(range: NumberRange): string {
  const lo = range.min === undefined ? '(-∞' : `${range.minExclusive ? '(' : '['}${range.min}`;
  const hi = range.max === undefined ? '∞)' : `${range.max}]`;
  return `${range.integer ? 'an integer' : 'a finite number'} in ${lo}, ${hi}`;
}

export function checkNumber(owner: string, name: string, value: unknown, range: NumberRange = {}): number {
  if (typeof value !== 'number') throw new TypeError(`${owner}: ${name} must be ${describe(range)}, got ${typeof value} ${String(value)}`);
  const ok =
    Number.isFinite(value) &&
    (!range.integer || Number.isInteger(value)) &&
    (range.min === undefined || (range.minExclusive ? value > range.min : value >= range.min)) &&
    (range.max === undefined || value <= range.max);
  if (!ok) throw new RangeError(`${owner}: ${name} must be ${describe(range)}, got ${String(value)}`);
  return value;
}

export function checkChoice<T extends string>(owner: string, name: string, value: unknown, choices: readonly T[]): T {
  if (typeof value !== 'string' || !(choices as readonly string[]).includes(value)) {
    const kind = typeof value === 'string' ? RangeError : TypeError;
    throw new kind(`${owner}: ${name} must be one of ${choices.map((c) => `'${c}'`).join(', ')}, got ${JSON.stringify(value)}`);
  }
  return value as T;
}

export function checkBoolean(owner: string, name: string, value: unknown): boolean {
  if (typeof value !== 'boolean') throw new TypeError(`${owner}: ${name} must be a boolean, got ${typeof value} ${String(value)}`);
  return value;
}

export function checkVector2(owner: string, name: string, value: unknown, range: NumberRange = {}): Vector2 {
  const parts = value instanceof Vector2 ? [value.x, value.y] : Array.isArray(value) && value.length === 2 ? value : null;
  if (!parts) throw new TypeError(`${owner}: ${name} must be a [x, y] pair or a THREE.Vector2, got ${JSON.stringify(value)}`);
  return new Vector2(checkNumber(owner, `${name}[0]`, parts[0], range), checkNumber(owner, `${name}[1]`, parts[1], range));
}

export function checkDirection(owner: string, name: string, value: unknown): Vector3 {
  const parts = value instanceof Vector3 ? [value.x, value.y, value.z] : Array.isArray(value) && value.length === 3 ? value : null;
  if (!parts) throw new TypeError(`${owner}: ${name} must be a [x, y, z] direction or a THREE.Vector3, got ${JSON.stringify(value)}`);
  const v = new Vector3(...parts.map((p, i) => checkNumber(owner, `${name}[${i}]`, p)));
  if (v.lengthSq() === 0) throw new RangeError(`${owner}: ${name} must be a non-zero direction, got [0, 0, 0]`);
  return v.normalize();
}

export function checkColor(owner: string, name: string, value: unknown): Color {
  if (value instanceof Color) return value.clone();
  if (typeof value === 'number') {
    if (!Number.isInteger(value) || value < 0 || value > 0xffffff) throw new RangeError(`${owner}: ${name} must be a colour (0x000000–0xffffff, a CSS string or a THREE.Color), got ${value}`);
    return new Color(value);
  }
  if (typeof value === 'string') {
    const known = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.test(value) || /^(rgb|hsl)a?\(/i.test(value) || Object.prototype.hasOwnProperty.call(Color.NAMES, value.toLowerCase());
    if (!known) throw new RangeError(`${owner}: ${name} must be a CSS colour ('#rrggbb', 'rgb(…)', 'hsl(…)' or a colour name), got '${value}'`);
    return new Color(value);
  }
  throw new TypeError(`${owner}: ${name} must be a colour (a number, CSS string or THREE.Color), got ${typeof value}`);
}

/** Rejects option names that are not known, so a typo does not silently fall back to a default. */
export function checkKnownKeys(owner: string, options: object, known: readonly string[]): void {
  for (const key of Object.keys(options)) {
    if (!known.includes(key)) throw new TypeError(`${owner}: unknown option '${key}' (known: ${known.join(', ')})`);
  }
}

export function checkOptionsObject(owner: string, options: unknown): Record<string, unknown> {
  if (options === undefined) return {};
  if (typeof options !== 'object' || options === null || Array.isArray(options)) {
    throw new TypeError(`${owner}: options must be an object, got ${options === null ? 'null' : typeof options}`);
  }
  return options as Record<string, unknown>;
}

export type { ColorRepresentation };
