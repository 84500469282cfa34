// The 3RRR lab's own words (en and es): they travel with its lazy part, not in the page's first load.
import type { Catalogue } from '../../../i18n/en';
import { fill } from '../../../view/robotKit';

export const threeRRREn = {
  complexPanel: 'Complex plane of φ: the six forward solutions',
  reAxis: 'Re φ',
  imAxis: 'Im φ',
  rootReal: 'root {n}: φ = {re}°, real',
  rootComplex: 'root {n}: φ = {re}° {sign} {im}°i, complex',
  rootLine: 'Solution: root {n} of 6, {kind} ({count} real)',
  rootKindReal: 'real',
  rootKindComplex: 'complex',
  hintTapRoot: 'Tap to show this solution.',
  hintDragG: 'Drag to move the platform; arrow keys move it, Shift for fine steps.',
  hintDragB: 'Drag to turn the platform about G; arrow keys turn it 1°, Shift 0.1°.',
  hintInactiveInFk: 'Moves with the platform (drag it in inverse kinematics).',
  fkComplex: 'Complex solution: the chosen assembly met another one at a singularity. Still following it, drawn broken from its real parts; turn the cranks back to make it real.',
  fkComplexChosen: 'Complex solution: this root is not a real assembly, so the robot is drawn broken from its real parts. Tap a real root to see a real posture.',
  fkNoReal: 'No real assembly for these angles: all six solutions are complex. The robot is drawn broken from the real parts of the chosen one; turn the cranks to find a real posture.',
  fkDegenerate: 'This design has a continuum of assemblies for these angles; showing the last pose.',
  // {chains}: the sentence saying which chains cannot reach (reachSomePlatform or reachNonePlatform).
  ikOutside3: 'Outside the workspace for this orientation: no real solution. {chains}',
  singularAid: 'Close to a singularity: the dashed lines DA, EB, FC nearly meet at one point (ringed); at the singularity they meet exactly.',
  ikFromLastReal: 'Inverse mode starts from the last real posture: the root shown in forward mode was not a real assembly.',
  threeRRRPresetDefault: 'Default',
  announceThreeRRR: 'θ1 {t1}°, θ2 {t2}°, θ3 {t3}°, platform at ({x}, {y}), φ {phi}°, root {root}, working modes {wm}.',
  threeRRRPresetSixReal: 'Symmetric, six real solutions',
  showSlice: 'Slice θ1θ2',
  showComplexPlane: 'φ plane',
  threeRRRPresetCusp: 'Symmetric, next to a cusp',
  tabComplexPlane: 'φ plane',
  // The chains that cannot reach (threeRRRUnreachable).
  chain3: 'Chain 3',
  chainsAnd: '{first} and {second}',
  reachSomePlatform: '{chains} cannot reach the platform.',
  reachNonePlatform: 'None of the three chains can reach the platform.',
  legendTaskCurvesShow: 'show singular curves',
} as const;

export type ThreeRRRWords = Record<keyof typeof threeRRREn, string>;

export const threeRRREs: ThreeRRRWords = {
  complexPanel: 'Plano complejo de φ: las seis soluciones directas',
  reAxis: 'Re φ',
  imAxis: 'Im φ',
  rootReal: 'raíz {n}: φ = {re}°, real',
  rootComplex: 'raíz {n}: φ = {re}° {sign} {im}°i, compleja',
  rootLine: 'Solución: raíz {n} de 6, {kind} ({count} reales)',
  rootKindReal: 'real',
  rootKindComplex: 'compleja',
  hintTapRoot: 'Toque para mostrar esta solución.',
  hintDragG: 'Arrastre para mover la plataforma; las flechas la mueven, con Mayús en pasos finos.',
  hintDragB: 'Arrastre para girar la plataforma alrededor de G; las flechas la giran 1°, con Mayús 0,1°.',
  hintInactiveInFk: 'Se mueve con la plataforma (arrástrela en cinemática inversa).',
  fkComplex: 'Solución compleja: el modo de ensamblaje elegido se encontró con otro en una singularidad. Se sigue mostrando, dibujado roto a partir de sus partes reales; gire las manivelas de vuelta para que sea real.',
  fkComplexChosen: 'Solución compleja: esta raíz no es un ensamblaje real, así que el robot se dibuja roto a partir de sus partes reales. Toque una raíz real para ver una postura real.',
  fkNoReal: 'Ningún ensamblaje real para estos ángulos: las seis soluciones son complejas. El robot se dibuja roto a partir de las partes reales de la elegida; gire las manivelas para encontrar una postura real.',
  fkDegenerate: 'Este diseño tiene un continuo de ensamblajes para estos ángulos; se muestra la última postura.',
  ikOutside3: 'Fuera del espacio de trabajo para esta orientación: sin solución real. {chains}',
  singularAid: 'Cerca de una singularidad: las rectas discontinuas DA, EB, FC casi se cortan en un punto (marcado); en la singularidad se cortan exactamente.',
  ikFromLastReal: 'El modo inverso parte de la última postura real: la raíz mostrada en modo directo no era un ensamblaje real.',
  threeRRRPresetDefault: 'Por defecto',
  announceThreeRRR: 'θ1 {t1}°, θ2 {t2}°, θ3 {t3}°, plataforma en ({x}; {y}), φ {phi}°, raíz {root}, modos de trabajo {wm}.',
  threeRRRPresetSixReal: 'Simétrico, seis soluciones reales',
  showSlice: 'Corte θ1θ2',
  showComplexPlane: 'Plano φ',
  threeRRRPresetCusp: 'Simétrico, junto a una cúspide',
  tabComplexPlane: 'Plano φ',
  chain3: 'la cadena 3',
  chainsAnd: '{first} y {second}',
  reachSomePlatform: 'La plataforma queda fuera del alcance de {chains}.',
  reachNonePlatform: 'Ninguna de las tres cadenas alcanza la plataforma.',
  legendTaskCurvesShow: 'mostrar curvas singulares',
};

/** The page's words and the 3RRR's, in the page's language (English where a translation lacks one). */
export type ThreeRRRText = Catalogue & ThreeRRRWords;

const texts = new WeakMap<Catalogue, ThreeRRRText>();

/** The 3RRR's words added to the page's catalogue, by the catalogue's language (made once per catalogue). */
export function threeRRRText(text: Catalogue): ThreeRRRText {
  let t = texts.get(text);
  if (!t) {
    t = { ...text, ...threeRRREn, ...(text.lang === 'es' ? threeRRREs : {}) };
    texts.set(text, t);
    // Asked again with the words already in: the same object.
    texts.set(t, t);
  }
  return t;
}

/** The 3RRR's chains that cannot reach their platform vertex (inverse mode, outside the workspace), as one sentence. */
export function threeRRRUnreachable(text: ThreeRRRText, reaches: readonly [boolean, boolean, boolean]): string {
  const names = [text.chain1, text.chain2, text.chain3].filter((_, i) => !reaches[i]);
  if (names.length === 3) return text.reachNonePlatform;
  if (names.length === 0) return '';
  const chains = names.length === 2 ? fill(text.chainsAnd, { first: names[0] ?? '', second: names[1] ?? '' }) : (names[0] ?? '');
  return fill(text.reachSomePlatform, { chains });
}
