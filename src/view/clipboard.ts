// Copies text to the clipboard where the page may (the async API, then the legacy command); reports failure instead of throwing.

export async function copyText(text: string): Promise<boolean> {
  try {
    // navigator.clipboard is missing in insecure contexts although the DOM types say otherwise.
    if (typeof (navigator.clipboard as Clipboard | undefined)?.writeText === 'function') {
      await navigator.clipboard.writeText(text);
      return true;
    }
  } catch {
    // Permission refused, or a sandboxed frame: fall through to the legacy path.
  }
  try {
    const area = document.createElement('textarea');
    area.value = text;
    area.setAttribute('readonly', '');
    area.style.position = 'fixed';
    area.style.opacity = '0';
    document.body.append(area);
    area.select();
    // execCommand is deprecated but is the only path left in frames without clipboard permission.
    // eslint-disable-next-line @typescript-eslint/no-deprecated
    const ok = document.execCommand('copy');
    area.remove();
    return ok;
  } catch {
    return false;
  }
}
