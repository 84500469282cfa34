// Public API of the kinematics core (DESIGN.md §2): re-exports only.
export * from './vec';
export * from './validate';
export * from './circleIntersection';
export * from './annulusBoundary';
export * from './fiveBar';
export * from './fiveBarJacobian';
export * from './fiveBarWorkspace';
export * from './fiveBarSingularLoops';
export * from './fiveBarSingularCurves';
export * from './polynomialRoots';
export * from './threeRRR';
export * from './threeRRRForward';
export * from './threeRRRJacobian';
export * from './threeRRRWorkspace';
