// Lazy part "threeRPRSlice" (its file named for the part): the 3-RPR's joint-space slice (ρ1, ρ2) at ρ3 over the stroke and Go around the cusp (issue 22 §2) — the shared slice (src/lazy/slicePart.ts) on the 3-RPR's adapter; this same file runs as the slice's classic worker.
import { slicePart } from '../../../lazy/legsTriangleSlice';
import { THREE_RPR_SLICE } from './threeRPRSliceRobot';

export const { createSlicePanel } = slicePart(THREE_RPR_SLICE);
