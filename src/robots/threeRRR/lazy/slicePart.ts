// Lazy part "slice": the 3RRR's joint-space slice (θ1, θ2) at θ3 and Go around the cusp — the shared slice (src/lazy/slicePart.ts) on the 3RRR's adapter; this same file runs as the slice's classic worker.
import { slicePart } from '../../../lazy/legsTriangleSlice';
import { THREE_RRR_SLICE } from './threeRRRSliceRobot';

export const { createSlicePanel } = slicePart(THREE_RRR_SLICE);
