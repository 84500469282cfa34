// Words of the Share dialog (issue 10 §4), in both languages: only the lazy part "share" imports them, so they stay out of the first load.
export const shareWords = {
  en: {
    shareTitle: 'Share or embed this lab',
    shareEmbed: 'Embed code',
    shareLock: 'Lock the geometry (no magenta handles)',
    shareModes: 'Modes',
    shareModesBoth: 'Forward and inverse',
    shareModesFk: 'Forward only',
    shareModesIk: 'Inverse only',
    sharePanels: 'Panels',
    shareEmbedOnly: 'Lab alone (for an iframe)',
    shareParent: 'Trusted parent origins (for postMessage), comma-separated',
    shareParentDropped: 'Left out of the link, not an origin: {list}. An origin is a scheme and a host, such as https://course.example.edu (no path, no trailing slash).',
    panelP2: 'p2 (second plane)',
    panelP3: 'p3 (mode selector)',
    panelP4: 'p4 (values)',
  },
  es: {
    shareTitle: 'Compartir o insertar este laboratorio',
    shareEmbed: 'Código para insertar',
    shareLock: 'Bloquear la geometría (sin asas magenta)',
    shareModes: 'Modos',
    shareModesBoth: 'Directa e inversa',
    shareModesFk: 'Solo directa',
    shareModesIk: 'Solo inversa',
    sharePanels: 'Paneles',
    shareEmbedOnly: 'Solo el laboratorio (para un iframe)',
    shareParent: 'Orígenes de la página contenedora de confianza (para postMessage), separados por comas',
    shareParentDropped: 'Se dejó fuera del enlace, no es un origen: {list}. Un origen es un esquema y un host, como https://course.example.edu (sin ruta ni barra final).',
    panelP2: 'p2 (segundo plano)',
    panelP3: 'p3 (selector de modo)',
    panelP4: 'p4 (valores)',
  },
} as const;

export type ShareWords = { [K in keyof (typeof shareWords)['en']]: string };
