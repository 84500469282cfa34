// Entry point: wires the lab to the page.
const app = document.getElementById('app');
if (app) app.textContent = 'm-PaRoLa';
