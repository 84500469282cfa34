// Lazy part: the Spanish catalogue, loaded before the lab is built when the page is in Spanish (English is built in).
export { es } from '../i18n/es';
