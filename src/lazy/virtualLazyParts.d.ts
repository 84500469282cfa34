// Types of the build's map from lazy part name to the hash in its classic script's name, lazy/<name>-<hash>.js (scripts/classicChunksPlugin.ts).
declare module 'virtual:lazy-parts' {
  const files: Readonly<Record<string, string>>;
  export default files;
  /** In dev, each part's source by its name (vite.config.ts's list); null in a build. */
  export const sources: Readonly<Record<string, () => Promise<unknown>>> | null;
}
