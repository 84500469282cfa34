// Panel p3: the forward/inverse kinematics selector, a real radio group.
import type { KinematicsMode } from '../model/labTypes';

export class ModeSelector {
  readonly element: HTMLFieldSetElement;
  private readonly inputs = new Map<KinematicsMode, HTMLInputElement>();

  constructor(groupName: string, legend: string, labels: Record<KinematicsMode, string>, onChange: (mode: KinematicsMode) => void) {
    const fieldset = document.createElement('fieldset');
    fieldset.className = 'mode-selector';
    const legendEl = document.createElement('legend');
    legendEl.textContent = legend;
    fieldset.append(legendEl);
    for (const mode of ['fk', 'ik'] as const) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = groupName;
      input.value = mode;
      input.addEventListener('change', () => {
        if (input.checked) onChange(mode);
      });
      const text = document.createElement('span');
      text.textContent = labels[mode];
      label.append(input, text);
      fieldset.append(label);
      this.inputs.set(mode, input);
    }
    this.element = fieldset;
  }

  refresh(mode: KinematicsMode): void {
    const input = this.inputs.get(mode);
    if (input && !input.checked) input.checked = true;
  }
}
