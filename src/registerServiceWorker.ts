// Registers dist/sw.js (production builds only) so the lab works offline after one visit; silent wherever workers are unavailable.
/**
 * In a sandboxed or opaque-origin iframe, or with storage blocked, reading navigator.serviceWorker can throw and
 * register() can throw or reject. The lab works the same without a worker (it just needs the network), so every
 * failure is swallowed without a console message.
 */
export function registerServiceWorker(): void {
  if (!import.meta.env.PROD) return;
  try {
    if (!('serviceWorker' in navigator)) return;
    const container = navigator.serviceWorker as ServiceWorkerContainer | undefined;
    if (!container) return;
    // After the load event, so precaching does not compete with the first load for bandwidth. sw.js sits next to
    // index.html; resolving it against the page keeps this right on any static host and sub-path.
    const register = (): void => {
      try {
        container.register('./sw.js', { scope: './' }).catch(() => undefined);
      } catch {
        // register() itself may throw synchronously in some embedders.
      }
    };
    if (document.readyState === 'complete') register();
    else window.addEventListener('load', register, { once: true });
  } catch {
    // Access denied (SecurityError): no offline support in this context.
  }
}
