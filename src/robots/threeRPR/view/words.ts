// The 3-RPR lab's own words, English and Spanish (issue 22): they travel with its lazy part, not in the page's first load.
import type { Catalogue } from '../../../i18n/en';

export const threeRPRWordsEn = {
  name: '3-RPR',
  presetDefault: 'Default',
  presetLiterature: 'Zein, Wenger & Chablat 2008: six real assemblies',
  presetCusp: 'Next to a cusp (literature design)',
  hintDragLeg: 'Drag along the leg to slide it (its length ρ); arrow keys step 0.01, Shift 0.001.',
  hintLegFollows: 'The leg slides with the platform (drag the leg in forward kinematics).',
  hintDragB1: 'Drag to move the platform by B1; arrow keys move it, Shift for fine steps.',
  hintRotate: 'Drag to turn the platform about B1; arrow keys turn it 1°, Shift 0.1°.',
  hintInactiveInFk: 'Moves with the platform (drag it in inverse kinematics).',
  strokeStop: 'Leg {leg} is at the {end} of its stroke (ρ{leg} = {value}): it slides no further.',
  strokeShort: 'short end',
  strokeLong: 'long end',
  noWorkingModes: 'no working modes (one inverse solution)',
  fkComplex: 'Complex solution: the chosen assembly met another one at a singularity. Still following it, drawn broken from its real parts; slide the legs back to make it real.',
  fkComplexChosen: 'Complex solution: this root is not a real assembly, so the robot is drawn broken from its real parts. Tap a real root to see a real posture.',
  fkNoReal: 'No real assembly for these leg lengths: all six solutions are complex. The robot is drawn broken from the real parts of the chosen one; slide the legs to find a real posture.',
  fkDegenerate: 'This design has a continuum of assemblies for these lengths; showing the last pose.',
  ikFromLastReal: 'Inverse mode starts from the last real posture: the root shown in forward mode was not a real assembly.',
  fkOutsideStroke: '{legs} past the stroke {min}…{max}: drawn broken. Change the stroke or the leg lengths.',
  ikOutsideStroke: 'Outside the workspace for this orientation: {legs} past the stroke {min}…{max}.',
  strokeCause: 'Past the stroke {min}…{max}: {legs}.',
  leg: 'Leg {n}',
  legs: 'Legs {list}',
  announce: 'ρ1 {r1}, ρ2 {r2}, ρ3 {r3}, platform B1 at ({x}, {y}), φ {phi}°, root {root}.',
  announceInverse: 'ρ1 {r1}, ρ2 {r2}, ρ3 {r3}, platform B1 at ({x}, {y}), φ {phi}°.',
  legendLeg: 'leg: the sleeve stays at its base joint, the rod slides out of it (length ρ)',
  legendStroke: 'the stroke: dotted on to where the leg would be at rmax, a cross-tick at rmin and at rmax',
  rootLine: 'Solution: root {n} of 6, {kind} ({count} real)',
  rootKindReal: 'real',
  rootKindComplex: 'complex',
  tabComplexPlane: 'φ plane',
  complexPanel: 'Complex plane of φ: the six forward solutions',
  reAxis: 'Re φ',
  imAxis: 'Im φ',
  rootReal: 'root {n}: φ = {re}°, real',
  rootComplex: 'root {n}: φ = {re}° {sign} {im}°i, complex',
  hintTapRoot: 'Tap to show this solution.',
  showSlice: 'Slice ρ1ρ2',
  showComplexPlane: 'φ plane',
  listAnd: '{first} and {second}',
  legendTaskCurvesShow: 'show singular curves',
} as const;

export type ThreeRPRWords = Record<keyof typeof threeRPRWordsEn, string>;

export const threeRPRWordsEs: ThreeRPRWords = {
  name: '3-RPR',
  presetDefault: 'Predeterminado',
  presetLiterature: 'Zein, Wenger y Chablat 2008: seis ensamblajes reales',
  presetCusp: 'Junto a una cúspide (diseño de la literatura)',
  hintDragLeg: 'Arrastre a lo largo de la pata para deslizarla (su longitud ρ); las flechas avanzan 0,01, Mayús 0,001.',
  hintLegFollows: 'La pata se desliza con la plataforma (arrastre la pata en cinemática directa).',
  hintDragB1: 'Arrastre para mover la plataforma por B1; las flechas la mueven, Mayús en pasos finos.',
  hintRotate: 'Arrastre para girar la plataforma en torno a B1; las flechas la giran 1°, Mayús 0,1°.',
  hintInactiveInFk: 'Se mueve con la plataforma (arrástrelo en cinemática inversa).',
  strokeStop: 'La pata {leg} está en el {end} de su carrera (ρ{leg} = {value}): no se desliza más.',
  strokeShort: 'extremo corto',
  strokeLong: 'extremo largo',
  noWorkingModes: 'sin modos de trabajo (una sola solución inversa)',
  fkComplex: 'Solución compleja: el ensamblaje elegido se encontró con otro en una singularidad. Se sigue, dibujado roto desde sus partes reales; deslice las patas de vuelta para que sea real.',
  fkComplexChosen: 'Solución compleja: esta raíz no es un ensamblaje real, así que el robot se dibuja roto desde sus partes reales. Toque una raíz real para ver una postura real.',
  fkNoReal: 'Ningún ensamblaje real para estas longitudes: las seis soluciones son complejas. El robot se dibuja roto desde las partes reales de la elegida; deslice las patas para hallar una postura real.',
  fkDegenerate: 'Este diseño tiene un continuo de ensamblajes para estas longitudes; se muestra la última pose.',
  ikFromLastReal: 'El modo inverso parte de la última postura real: la raíz mostrada en modo directo no era un ensamblaje real.',
  fkOutsideStroke: '{legs} fuera de la carrera {min}…{max}: dibujado roto. Cambie la carrera o las longitudes.',
  ikOutsideStroke: 'Fuera del espacio de trabajo para esta orientación: {legs} fuera de la carrera {min}…{max}.',
  strokeCause: 'Fuera de la carrera {min}…{max}: {legs}.',
  leg: 'Pata {n}',
  legs: 'Patas {list}',
  announce: 'ρ1 {r1}, ρ2 {r2}, ρ3 {r3}, plataforma B1 en ({x}; {y}), φ {phi}°, raíz {root}.',
  announceInverse: 'ρ1 {r1}, ρ2 {r2}, ρ3 {r3}, plataforma B1 en ({x}; {y}), φ {phi}°.',
  legendLeg: 'pata: la camisa queda en su articulación de base, el vástago sale de ella (longitud ρ)',
  legendStroke: 'la carrera: punteada hasta donde llegaría la pata en rmax, una marca en rmin y en rmax',
  rootLine: 'Solución: raíz {n} de 6, {kind} ({count} reales)',
  rootKindReal: 'real',
  rootKindComplex: 'compleja',
  tabComplexPlane: 'plano φ',
  complexPanel: 'Plano complejo de φ: las seis soluciones directas',
  reAxis: 'Re φ',
  imAxis: 'Im φ',
  rootReal: 'raíz {n}: φ = {re}°, real',
  rootComplex: 'raíz {n}: φ = {re}° {sign} {im}°i, compleja',
  hintTapRoot: 'Toque para mostrar esta solución.',
  showSlice: 'Corte ρ1ρ2',
  showComplexPlane: 'Plano φ',
  listAnd: '{first} y {second}',
  legendTaskCurvesShow: 'mostrar curvas singulares',
};

/** The page's words and the 3-RPR's, in the page's language (one object per catalogue). */
export type ThreeRPRText = Catalogue & ThreeRPRWords;
const texts = new WeakMap<object, ThreeRPRText>();

export function threeRPRText(text: Catalogue): ThreeRPRText {
  let t = texts.get(text);
  if (!t) {
    t = { ...text, ...threeRPRWordsEn, ...(text.lang === 'es' ? threeRPRWordsEs : {}) };
    texts.set(text, t);
    texts.set(t, t);
  }
  return t;
}
