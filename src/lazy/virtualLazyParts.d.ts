// Types of the build's map from lazy part name to its classic script (scripts/classicChunksPlugin.ts).
declare module 'virtual:lazy-parts' {
  const files: Readonly<Record<string, string>>;
  export default files;
  /** In dev: each part's source module (a dynamic import of its entry); null in a build. */
  export const sources: Readonly<Record<string, () => Promise<unknown>>> | null;
}
