// A named design a teacher can link to (preset=…): every robot's presets are a list of these.

export type Preset<T> = { id: string; state: T };
