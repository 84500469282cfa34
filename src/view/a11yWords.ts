// Words that shared view pieces (handles, panels) say to assistive technology; the shell sets them in the page's language.
import type { Catalogue } from '../i18n/en';

export const a11yWords = {
  /** aria-roledescription of a handle by its current role. */
  drag: 'draggable point',
  tap: 'toggle',
  inactive: 'marker',
  /** How to pan and zoom a zoomable panel from the keyboard (its accessible description). */
  panelKeys: 'Arrow keys pan, plus and minus zoom, 0 resets the view.',
};

/** Called once, before any lab is built, so every handle and panel speaks the page's language. */
export function setA11yWords(text: Catalogue): void {
  a11yWords.drag = text.roleDraggable;
  a11yWords.tap = text.roleToggle;
  a11yWords.inactive = text.roleMarker;
  a11yWords.panelKeys = text.panelKeys;
}
