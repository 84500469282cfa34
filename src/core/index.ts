// Public API of the kinematics core (DESIGN.md §2): re-exports only.
export * from './vec';
export * from './validate';
export * from './circleIntersection';
export * from './annulusBoundary';
export * from './fiveBar';
