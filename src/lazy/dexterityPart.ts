// Lazy part: the dexterity maps, ellipses and load of issue 12, loaded when the lab first needs them (src/view/dexterity/).
export { createDexterityView } from '../view/dexterity/dexterityView';
