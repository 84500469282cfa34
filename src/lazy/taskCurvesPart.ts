// Lazy part: the 3RRR's type-2 singular curves at constant φ (issue 11 §1), loaded when inverse mode is first shown or the legend asks for them in forward mode.
export { threeRRRTaskSingularCurves } from '../core/threeRRRTaskSingular';
