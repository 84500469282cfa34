// Lazy part: the complex φ plane's plot (box, grid, axes, ticks that follow the zoom), loaded with the 3RRR lab (the slice part has its own copy of the ticks).
export { complexPlanePlot } from '../view/plotTicks';
