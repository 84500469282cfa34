// Lazy part: the mathjs expression evaluator for typed values, loaded when the Values sheet first opens (it is large), and the sheet's hint on what it reads, shown once expressions work.
import { sheetHintEn } from '../i18n/en';
import { sheetHintEs } from '../i18n/es';

export { evaluateTyped } from '../model/mathEvaluator';

export const sheetHint = (language: string): string => (language === 'es' ? sheetHintEs : sheetHintEn);
