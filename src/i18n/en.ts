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
} as const;

export type MessageKey = keyof typeof en;
export type Catalogue = Record<MessageKey, string>;

/** Fills `{name}` placeholders. */
export function fill(template: string, values: Record<string, string>): string {
  return template.replace(/\{(\w+)\}/g, (_, key: string) => values[key] ?? `{${key}}`);
}
