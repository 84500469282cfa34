// English message catalogue: every visible and spoken string of the labs.

export const en = {
  /** The catalogue's language: a robot's lazy part picks its own words by it. */
  lang: 'en',
  appTitle: 'm-PaRoLa',
  /** The language's decimal mark: the lab's own numbers in notices and the Values sheet are written with it. */
  decimalMark: '.',
  appSubtitle: 'Planar parallel robot lab',
  robotSwitcher: 'Robot',
  fiveBar: 'Five-bar',
  threeRRR: '3RRR',
  threeRPR: '3-RPR',
  kinematics: 'Kinematics',
  forward: 'Forward kinematics',
  inverse: 'Inverse kinematics',
  resetView: 'Fit the view',
  robotPanel: 'Robot in the XY plane',
  pathTool: 'Path',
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
  // A design with no red curve in the θ1θ2 plane closes for no angles at all (the curves bound where it closes).
  fkNoSolutionAnywhere: 'No real solution: with these angles the bars B1P and B2P cannot meet, and with this design they meet for no angles. Change the design.',
  // {chains}: the sentence saying which chains cannot reach (reachOneP or reachNoneP).
  ikOutside: 'Outside the workspace: no real solution. {chains}',
  reachOneP: '{chain} cannot reach P.',
  reachNoneP: 'Neither chain can reach P.',
  chain1: 'Chain 1',
  chain2: 'Chain 2',
  hintDragAngle: 'Drag to turn the crank; arrow keys step 1°, Shift 0.1°.',
  hintFlipWorkingMode: 'Tap to flip this chain’s working mode.',
  hintFlipAssembly: 'Tap to flip the assembly mode.',
  hintDragP: 'Drag to move the gripper; arrow keys move it, Shift for fine steps.',
  hintDragGeometry: 'Drag to stretch the robot like rubber.',
  hintDragBoth: 'Drag to set both angles at once.',
  hintShowsSolution: 'Shows the current solution.',
  hintNoSolution: 'No solution to show: P is outside the workspace.',
  hintNoAssemblyToFlip: 'The loop is open: there is no assembly mode to flip. Turn a crank back first.',
  urlIgnored: 'Ignored from the link: {list}.',
  dismiss: 'Dismiss',
  toolbar: 'Lab tools',
  copyLink: 'Copy link',
  linkCopied: 'Link copied to the clipboard.',
  linkCopyFailed: 'Copy this link:',
  reset: 'Reset',
  resetDone: 'Back to the default design.',
  tabJointPlane: 'θ1θ2 plane',
  tabControls: 'Mode and values',
  undo: 'Undo',
  redo: 'Redo',
  undone: 'Undone.',
  redone: 'Redone.',
  preset: 'Design',
  presetChoose: 'Design…',
  presetApplied: 'Design “{name}” loaded.',
  presetDefault: 'Default',
  presetWideWorkspace: 'Wide workspace (small b)',
  presetAsymmetric: 'Asymmetric',
  language: 'Language',
  share: 'Share',
  shareLink: 'Link',
  close: 'Close',
  announceFiveBar: 'θ1 {t1}°, θ2 {t2}°, gripper at ({x}, {y}), assembly mode {asm}, working modes {wm}.',
  announceFiveBarBroken: '{reason}',
  modeFixed: 'This lab is set to {mode}.',
  openSheet: 'Values',
  sheetTitle: 'Exact values',
  sheetSet: 'Set',
  sheetLoading: 'Loading the expression parser…',
  sheetLoadFailed: 'The expression parser could not be loaded here; plain numbers (and “30 deg”) still work.',
  sheetImpossible: 'Impossible: with {key} = {value} the robot cannot close in this posture. Nothing changed.',
  sheetImpossibleCause: 'Impossible: with {key} = {value} the robot cannot close in this posture. {cause} Nothing changed.',
  sheetDone: '{key} set to {value}.',
  sheetRefused: 'Not applied: {reason}. Nothing changed.',
  // Accessibility (issue 4 §5): legend, handle kinds, keyboard pan and zoom.
  legendTitle: 'Legend',
  legendBroken: 'broken bar: the loop cannot close',
  legendAid: 'singularity aid: lines DA, EB, FC',
  roleDraggable: 'draggable point',
  roleToggle: 'toggle',
  roleMarker: 'marker',
  panelKeys: 'Arrow keys pan, plus and minus zoom, 0 resets the view.',
  noticeNotNumber: '{key}={raw} is not a number',
  noticeOutOfRange: '{key}={raw} is outside {min}…{max}{unit}',
  noticeRootOrder: '{key}={raw} must list the root numbers 1 to 6, each once (such as 123456)',
  noticeSign: '{key}={raw} must be + or -',
  noticeSigns: '{key}={raw} must be {count} signs, each + or - (such as {example})',
  noticeChoice: '{key}={raw} must be one of: {choices}',
  noticeNoRealPosture: 'the angles {angles} give no real posture for this design; kept the previous posture',
  noticeOutsideWorkspace: 'the position {position} is outside the workspace; kept the previous posture',
  noticeModeFixed: 'mode={raw} is not available here (modes={mode})',
  noticeUnknownRobot: 'robot={raw} is not a robot of this lab ({choices})',
  noticeRobotUnavailable: 'robot={raw} could not be loaded: the page is offline and has not loaded that robot before',
  noticeUnknownPreset: 'preset={raw} is not a design of this robot ({choices})',
  noticeUnknownKey: '{key} is not a key of robot={robot}',
  noticeRepeatedKey: '{key} is given {count} times; the first ({raw}) was used',
  noticePageOptionByMessage: '{key} is a page option: only a link sets it',
  noticeLoad: 'load={raw} must be {form} within {min}…{max}, or off',
  noticeNotOrigin: 'parent={raw} is not an origin such as https://example.org',
  noticeTypeSomething: 'Type a number or an expression, such as 1.2, pi/4, sqrt(2)/2 or 30 deg.',
  noticeNotExpression: '“{expression}” is not an expression the lab understands.',
  noticeTooLong: '“{expression}” has {length} characters; a value may have at most {max} characters.',
  noticeComplex: '“{expression}” gives a complex number, not a real number.',
  noticeWithUnit: '“{expression}” gives a quantity with a unit; lengths are plain model units.',
  noticeNotReal: '“{expression}” is not a real number.',
  noticeAngleForLength: '“{expression}” is an angle; this value is a length in model units.',
  noticeNotFinite: '“{expression}” is not a finite number.',
  noticePath: '{key}={raw} is not a path (such as {example})',
} as const;

export type MessageKey = keyof typeof en;

/**
 * Issue 12's words (legend switches, colour scale, load handles): apart from the catalogue so that only the
 * dexterity lazy part, which uses them, carries them; es.ts has them as `dexterityEs`.
 */
export const dexterityEn = {
  dexMap: 'Dexterity map 1/κ',
  dexVelocity: 'Velocity ellipse',
  dexForce: 'Force ellipse',
  dexLoad: 'Load',
  dexScaleLabel: 'Colour scale of 1/κ: 0 singular (dark) to 1 isotropic (yellow); GCI {gci}',
  dexScales: 'ℓ = {l}; velocity: ‖δθ‖ = 0.25 rad; force: ‖τ‖ ≤ ℓ; 1 force unit = ℓ/2',
  dexScalesLegs: 'ℓ = {l} (the platform’s circumradius); velocity: ‖δρ‖ = 0.25; force: leg forces ‖f‖ ≤ ℓ, in the load’s unit; 1 force unit = ℓ/2',
  hintDragLoad: 'Drag to set the load on the gripper',
  hintDragMoment: 'Drag around the dial to set the moment',
} as const;
export type DexterityWords = Record<keyof typeof dexterityEn, string>;

/** The Share dialog's words: apart from the catalogue so that only its lazy part carries them; es.ts has them as `shareEs`. */
export const shareEn = {
  shareTitle: 'Share or embed this lab',
  shareEmbed: 'Embed code',
  shareLock: 'Lock the geometry (no magenta handles)',
  shareModes: 'Modes',
  shareModesBoth: 'Forward and inverse',
  shareModesFk: 'Forward only',
  shareModesIk: 'Inverse only',
  sharePanels: 'Panels',
  shareEmbedOnly: 'Lab alone (for an iframe)',
  shareParent: 'Trusted parent origins (for postMessage), comma-separated',
  shareParentDropped: 'Left out of the link, not an origin: {list}. An origin is a scheme and a host, such as https://course.example.edu (no path, no trailing slash).',
  copy: 'Copy',
  copied: 'Copied',
  panelP2: 'p2 (second plane)',
  panelP3: 'p3 (mode selector)',
  panelP4: 'p4 (values)',
  shareHint: 'First-visit hint in the frame too',
} as const;
export type ShareWords = Record<keyof typeof shareEn, string>;

/**
 * The Values sheet's hint on what it reads (issue 20 §5: plain numbers either way, '.' and ',' in an expression): the
 * expression lazy part carries it, and the sheet shows it once expressions work.
 */
export const sheetHintEn =
  'A number (1.2, or 1,2) or an expression: pi/4, sqrt(2)/2, 30 deg, atan2(1, 0.5); in an expression “.” is the decimal mark and “,” separates arguments. Angles are in degrees; in radians when the expression mentions pi or tau, calls asin, acos, atan or atan2, or says rad.';
export type Catalogue = Record<MessageKey, string>;

/** Fills `{name}` placeholders. */
export function fill(template: string, values: Record<string, string>): string {
  return template.replace(/\{(\w+)\}/g, (_, key: string) => values[key] ?? `{${key}}`);
}
