// Styles of issue 13's path bar and plots, injected by the lazy part so they stay out of the first load.
export const PATH_STYLES = `
.path-bar { display: flex; flex-direction: column; gap: 4px; padding: 4px 6px; border-bottom: 1px solid var(--line); background: #fff; font-size: 0.8rem; }
.path-bar[hidden] { display: none; }
.lab.path-open .notice.notice-top { transform: translateY(var(--path-bar-h, 0px)); }
.path-row { display: flex; flex-wrap: wrap; align-items: center; gap: 4px; }
.path-bar button, .path-bar select, .path-bar input[type='number'] { min-height: 32px; padding: 0 8px; font: inherit; border: 1px solid #8a90a0; border-radius: 6px; background: #fff; color: inherit; }
.path-bar button[aria-pressed='true'] { background: #efe3f5; border-color: #7b1fa2; }
.path-bar button:disabled { opacity: 0.45; }
.path-bar .path-shape { width: 7rem; }
.path-bar .path-speed { width: 4.2rem; padding: 0 4px; }
.path-bar .path-play, .path-bar .path-step-back, .path-bar .path-step-forward { min-width: 36px; padding: 0 4px; }
.path-scrub { flex: 1 1 110px; min-width: 90px; min-height: 32px; margin: 0; accent-color: #7b1fa2; }
.path-end-phi { width: 4.5rem; }
.path-end-phi-label[hidden], .path-set-end[hidden] { display: none; }
.path-status { margin: 0; min-height: 1.2em; font-size: 0.75rem; line-height: 1.2; color: #2a2f3a; }
@media (pointer: coarse) { .path-bar button, .path-bar select, .path-bar input[type='number'] { min-height: 40px; } .path-scrub { min-height: 40px; } }
.path-plots { display: flex; flex-direction: column; gap: 4px; min-width: 0; }
.path-plots[hidden] { display: none; }
.path-plot-list { display: flex; flex-direction: column; gap: 4px; }
.path-plot { position: relative; height: 116px; border: 1px solid var(--line); border-radius: 6px; background: #fbfbf7; touch-action: none; cursor: crosshair; }
.path-plot canvas { position: absolute; inset: 0; width: 100%; height: 100%; }
.path-plot-cursor { position: absolute; top: 18px; bottom: 18px; left: 0; width: 3px; margin-left: -1.5px; background: #f5c400; box-shadow: 0 0 0 1px #4d3d00; pointer-events: none; }
.path-plot-choice { display: none; align-self: flex-start; min-height: 32px; }
.lab.path-plots-open .lab-side > .panel { display: none; }
.path-files { position: relative; }
.path-files > summary { list-style: none; min-height: 32px; display: flex; align-items: center; padding: 0 10px; border: 1px solid #8a90a0; border-radius: 6px; cursor: pointer; }
.path-files > summary::-webkit-details-marker { display: none; }
.path-files > summary::after { content: ' ▾'; white-space: pre; }
.path-files-menu { position: absolute; left: 0; top: calc(100% + 4px); z-index: 5; display: flex; flex-direction: column; gap: 4px; padding: 6px; background: #fff; border: 1px solid var(--line); border-radius: 6px; box-shadow: 0 4px 14px rgba(0, 0, 0, 0.18); width: max-content; max-width: calc(100vw - 16px); }
.path-files.path-files-end .path-files-menu { left: auto; right: 0; }
.path-files-menu button { text-align: start; }
@media (pointer: coarse) { .path-files > summary { min-height: 40px; } }
.lab-3rrr .path-plots { grid-column: 1 / -1; }
@media (max-width: 420px) { .path-bar .path-shape { width: 6.2rem; } }
@media (max-width: 599px) {
  .path-plot-choice { display: block; }
  .path-plot:not(.chosen) { display: none; }
  .path-plot { height: 140px; }
  .lab-3rrr .path-plot { height: 120px; }
}
/* On a phone the bar takes p1's room: p1 keeps at least ~270 px and the page scrolls to the rest while the tool is open. */
@media (max-width: 599px) and (min-height: 641px) {
  .lab.path-open .lab-main { min-height: 380px; }
}
.path-dialog { max-width: min(92vw, 640px); border: 1px solid var(--line); border-radius: 8px; }
.path-dialog h2 { font-size: 1rem; margin: 0 0 8px; }
.path-dialog textarea { width: 100%; box-sizing: border-box; font: 0.75rem ui-monospace, monospace; }
.path-dialog img { max-width: 100%; }
.path-dialog-buttons { display: flex; gap: 8px; justify-content: flex-end; margin-top: 8px; }
.path-dialog-buttons button { min-height: 36px; padding: 0 12px; }
`;
