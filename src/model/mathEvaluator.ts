// The mathjs expression evaluator: a lazy part (src/lazy/expressionPart.ts), loaded only when the parameter sheet first opens, so the first load stays small.
import { all, create, type MathNode } from 'mathjs';
import { MAX_PARSED_LENGTH } from './typedValue';

// `all` is typed as possibly undefined; it is always defined in the full mathjs build we import.
const math = create(all ?? {}, { number: 'number' });
const parseExpression = math.parse.bind(math);
const refuse = (): never => {
  throw new Error('not available in the lab');
};
// As mathjs's security notes advise: a typed value may compute, not redefine the evaluator (defence in depth: the
// whitelist below already keeps these names out of anything evaluated).
math.import({ import: refuse, createUnit: refuse, evaluate: refuse, parse: refuse, simplify: refuse, derivative: refuse, resolve: refuse, reviver: refuse, config: refuse }, { override: true });


/**
 * The scalar functions a typed value may call. A whitelist, not a blacklist: `config(...)` would change the shared
 * instance for every later value, and `zeros(1e4, 1e4)` or `1:1e8` would freeze the page before any type check.
 */
const FUNCTIONS = new Set([
  'sin', 'cos', 'tan', 'sec', 'csc', 'cot', 'asin', 'acos', 'atan', 'atan2', 'sinh', 'cosh', 'tanh', 'asinh', 'acosh', 'atanh',
  'sqrt', 'cbrt', 'nthRoot', 'exp', 'log', 'log10', 'log2', 'pow', 'abs', 'sign', 'round', 'floor', 'ceil', 'fix', 'min', 'max', 'hypot', 'mod',
]);
const CONSTANTS = new Set(['pi', 'PI', 'tau', 'e', 'E', 'Infinity']);
const OPERATORS = new Set(['add', 'subtract', 'multiply', 'divide', 'pow', 'unaryMinus', 'unaryPlus', 'mod', 'to']);

/** Values that parse but are not a single real number (a list, a range, a string, a comparison): refused as such. */
class NotAReal extends Error {}

/** Throws for anything outside the whitelist, before a single thing is evaluated. */
function check(root: MathNode): void {
  // The root's parent is null at run time, whatever the type says.
  root.traverse((node, path, parent: MathNode | null) => {
    switch (node.type) {
      case 'ParenthesisNode':
        return;
      case 'ConstantNode':
        if (typeof (node as unknown as { value: unknown }).value !== 'number') throw new NotAReal();
        return;
      case 'OperatorNode':
        if (!OPERATORS.has((node as unknown as { fn: string }).fn)) throw new NotAReal();
        return;
      case 'FunctionNode':
        // Its name is checked as the 'fn' child below; a computed callee (f(1)(2), a.b(1)) is not a function we know.
        if ((node as unknown as { fn: MathNode }).fn.type !== 'SymbolNode') throw new Error('unknown function');
        return;
      case 'SymbolNode': {
        const name = (node as unknown as { name: string }).name;
        if (parent?.type === 'FunctionNode' && path === 'fn') {
          if (!FUNCTIONS.has(name)) throw new Error(`unknown function ${name}`);
        } else if (!CONSTANTS.has(name) && !math.Unit.isValuelessUnit(name)) throw new Error(`unknown symbol ${name}`);
        return;
      }
      case 'ArrayNode':
      case 'RangeNode':
      case 'ObjectNode':
      case 'RelationalNode':
      case 'ConditionalNode':
        throw new NotAReal();
      default:
        // Assignments, blocks, property and index access: not a value.
        throw new Error(`not a value: ${node.type}`);
    }
  });
}

/** `other` says what came out instead, for the message: a complex number, a quantity with a non-angle unit, or anything else. */
export type Evaluated = { kind: 'number'; value: number } | { kind: 'angle'; degrees: number } | { kind: 'other'; type: 'complex' | 'unit' | 'other' };

/** Evaluates one typed expression into a plain number, an angle (a value with an angle unit), or something else; throws when it is not an expression the lab takes. */
export function evaluateTyped(expression: string): Evaluated {
  // readTypedValue refuses longer typed input with its own message; this guards any other caller.
  if (expression.length > MAX_PARSED_LENGTH) throw new Error('too long');
  const node = parseExpression(expression);
  try {
    check(node);
  } catch (e) {
    if (e instanceof NotAReal) return { kind: 'other', type: 'other' };
    throw e;
  }
  const result: unknown = node.compile().evaluate({});
  const type = math.typeOf(result);
  if (type === 'number') return { kind: 'number', value: result as number };
  if (type === 'Unit') {
    const unit = result as { equalBase: (u: unknown) => boolean; toNumber: (name: string) => number };
    if (unit.equalBase(math.unit('rad'))) return { kind: 'angle', degrees: unit.toNumber('deg') };
    return { kind: 'other', type: 'unit' };
  }
  return { kind: 'other', type: type === 'Complex' ? 'complex' : 'other' };
}
