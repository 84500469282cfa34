// Public API of the 3-RPR kinematics (DESIGN.md §1–2, issue 22): re-exports only.
export * from './threeRPR';
export * from './threeRPRForward';
export * from './threeRPRJacobian';
export * from './threeRPRWorkspace';
export * from './threeRPRTaskSingular';
export * from './threeRPRSlice';
export * from './threeRPRCuspLoop';
export * from './presets';
export * from './threeRPRPaths';
export * from './threeRPRDexterityMap';
