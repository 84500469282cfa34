// The mathjs expression evaluator, kept in its own chunk: imported only when the parameter sheet first opens, so the first load stays small.
import { all, create } from 'mathjs';

// `all` is typed as possibly undefined; it is always defined in the full mathjs build we import.
const math = create(all ?? {}, { number: 'number' });
const evaluateExpression = math.evaluate.bind(math);
const refuse = (): never => {
  throw new Error('not available in the lab');
};
// As mathjs's security notes advise: a typed value may compute, not redefine the evaluator.
math.import({ import: refuse, createUnit: refuse, evaluate: refuse, parse: refuse, simplify: refuse, derivative: refuse, resolve: refuse, reviver: refuse }, { override: true });

/** `other` says what came out instead, for the message: a complex number, a quantity with a non-angle unit, or anything else. */
export type Evaluated = { kind: 'number'; value: number } | { kind: 'angle'; degrees: number } | { kind: 'other'; type: 'complex' | 'unit' | 'other' };

/** Evaluates one typed expression into a plain number, an angle (a value with an angle unit), or something else. */
export function evaluateTyped(expression: string): Evaluated {
  const result: unknown = evaluateExpression(expression);
  const type = math.typeOf(result);
  if (type === 'number') return { kind: 'number', value: result as number };
  if (type === 'Unit') {
    const unit = result as { equalBase: (u: unknown) => boolean; toNumber: (name: string) => number };
    if (unit.equalBase(math.unit('rad'))) return { kind: 'angle', degrees: unit.toNumber('deg') };
    return { kind: 'other', type: 'unit' };
  }
  return { kind: 'other', type: type === 'Complex' ? 'complex' : 'other' };
}
