// Public API of the five-bar kinematics (DESIGN.md §1–2): re-exports only.
export * from './fiveBar';
export * from './fiveBarJacobian';
export * from './fiveBarWorkspace';
export * from './fiveBarSingularLoops';
export * from './fiveBarSingularCurves';
export * from './fiveBarConditioning';
export * from './fiveBarStatics';
export * from './fiveBarDexterityMaps';
export * from './fiveBarPaths';
