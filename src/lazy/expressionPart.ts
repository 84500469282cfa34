// Lazy part: the mathjs expression evaluator for typed values, loaded when the Values sheet first opens (it is large).
export { evaluateTyped } from '../model/mathEvaluator';
