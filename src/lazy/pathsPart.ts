// Lazy part: issue 13's path tool (bar, handles, playback, plots, CSV/PNG/SVG files), loaded on first use or when a link holds a path (src/view/paths/).
export { createPathView } from '../view/paths/pathView';
