// Public API of the 3RRR kinematics (DESIGN.md §1–2): re-exports only.
export * from './threeRRR';
export * from './threeRRRForward';
export * from './threeRRRJacobian';
export * from './threeRRRWorkspace';
export * from './threeRRRConditioning';
export * from './threeRRRStatics';
export * from './threeRRRDexterityMap';
export * from './threeRRRSliceProblem';
export * from './threeRRRClosure';
export * from './threeRRRRealCount';
export * from './threeRRRJointSingular';
export * from './threeRRRCusps';
export * from './threeRRRJointSliceTask';
export * from './threeRRRTaskSingular';
export * from './threeRRRRootFollow';
export * from './threeRRRCuspLoop';
export * from './threeRRRPaths';
