// English message catalogue: every visible and spoken string of the labs.

export const en = {
  appTitle: 'm-PaRoLa',
  appSubtitle: 'Planar parallel robot lab',
  robotSwitcher: 'Robot',
  fiveBar: 'Five-bar',
  threeRRR: '3RRR',
  kinematics: 'Kinematics',
  forward: 'Forward kinematics',
  inverse: 'Inverse kinematics',
  resetView: 'Reset view',
  robotPanel: 'Robot in the XY plane',
  jointPanel: 'Joint space (θ1, θ2)',
  readout: 'Values',
  assemblyMode: 'Assembly mode',
  workingModes: 'Working modes',
  lengthsNote: 'lengths in model units, angles in degrees',
  legendWorkspace: 'workspace boundary',
  legendSingular: 'singular curve',
  legendInput: 'input (drag or tap)',
  legendGeometry: 'geometry (drag to stretch)',
  fkNoSolution: 'No real solution: with these angles the bars B1P and B2P cannot meet. The point in the θ1θ2 plane is beyond a red singular curve.',
  ikOutside: 'Outside the workspace: no real solution. {chains} cannot reach P.',
  chain1: 'Chain 1',
  chain2: 'Chain 2',
  bothChains: 'Neither chain',
  hintDragAngle: 'Drag to turn the crank; arrow keys step 1°, Shift 0.1°.',
  hintFlipWorkingMode: 'Tap to flip this chain’s working mode.',
  hintFlipAssembly: 'Tap to flip the assembly mode.',
  hintDragP: 'Drag to move the gripper; arrow keys move it, Shift for fine steps.',
  hintDragGeometry: 'Drag to stretch the robot like rubber.',
  hintDragBoth: 'Drag to set both angles at once.',
  hintShowsSolution: 'Shows the current solution.',
  urlIgnored: 'Ignored from the link: {list}.',
  dismiss: 'Dismiss',
  // 3RRR lab (issue 3 §2).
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
  fkComplex: 'The chosen solution is complex: it met another solution at a singularity and both left the real plane. The lab keeps following it (drawn broken, real parts only); turn the cranks back to make it real again.',
  fkDegenerate: 'This design has a continuum of assemblies for these angles; showing the last pose.',
  ikOutside3: 'Outside the workspace for this orientation: no real solution. {chains} cannot reach the platform.',
  chain3: 'Chain 3',
  chainsAnd: '{first} and {second}',
  allChains: 'None of the chains',
  singularAid: 'Close to a singularity: the dashed lines DA, EB, FC nearly meet at one point (ringed); at the singularity they meet exactly.',
  threeRRRPresetDefault: 'Default',
  announceThreeRRR: 'θ1 {t1}°, θ2 {t2}°, θ3 {t3}°, platform at ({x}, {y}), φ {phi}°, root {root}, working modes {wm}.',
} as const;

export type MessageKey = keyof typeof en;
export type Catalogue = Record<MessageKey, string>;

/** Fills `{name}` placeholders. */
export function fill(template: string, values: Record<string, string>): string {
  return template.replace(/\{(\w+)\}/g, (_, key: string) => values[key] ?? `{${key}}`);
}
