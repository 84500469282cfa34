// DOM writes that run every frame of a drag but only write what changed (a same-value write still costs a mutation).

/** Sets `el.dataset[key]` only when it differs: the DOM queues a mutation for every attribute write, equal or not. */
export function setData(el: HTMLElement, key: string, value: string): void {
  if (el.dataset[key] !== value) el.dataset[key] = value;
}

/** Sets `el.hidden` only when it differs (the property reflects an attribute, so each write is a mutation too). */
export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}
