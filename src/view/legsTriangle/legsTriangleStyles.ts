// Puts the legs-triangle labs' styles (legsTriangle.css) into the page once, after the page's own, for whichever of their robot parts loads first.
import styles from './legsTriangle.css?inline';

/** The style element's mark, so a second robot part of this kind does not add the sheet again. */
const MARK = 'legsTriangle';

export function injectLegsTriangleStyles(): void {
  if (document.head.querySelector(`style[data-sheet="${MARK}"]`)) return;
  // After the page's styles, so its rules read as they did in one sheet (each rule after the shared ones it refines).
  const sheet = document.createElement('style');
  sheet.dataset.sheet = MARK;
  sheet.textContent = styles;
  document.head.append(sheet);
}
