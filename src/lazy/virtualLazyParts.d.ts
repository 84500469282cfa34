// Types of the build's map from lazy part name to its classic script (scripts/classicChunksPlugin.ts).
declare module 'virtual:lazy-parts' {
  const files: Readonly<Record<string, string>>;
  export default files;
}
