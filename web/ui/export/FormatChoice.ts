import { element } from '../dom';

/** The file formats an export offers, as radio buttons under a legend (the glTF and the video dialogs). */
export class FormatChoice<F extends string> {
  readonly root = element('fieldset', 'export-formats');
  private readonly legend = element('legend');
  private readonly choices: readonly { readonly format: F; readonly input: HTMLInputElement; readonly label: HTMLLabelElement }[];

  /** `name` groups the radios; `first` is checked at the start; `onChange` hears the user's choice. */
  constructor(formats: readonly F[], name: string, private readonly first: F, onChange?: () => void) {
    this.root.append(this.legend);
    this.choices = formats.map((format) => {
      const input = element('input');
      input.type = 'radio';
      input.name = name;
      input.value = format;
      input.checked = format === first;
      if (onChange) input.addEventListener('change', onChange);
      const label = element('label', 'export-format');
      label.append(input, document.createTextNode(''));
      this.root.append(label);
      return { format, input, label };
    });
  }

  get value(): F {
    return this.choices.find((c) => c.input.checked)?.format ?? this.first;
  }

  /** The radios, for switching them off while an export runs. */
  get inputs(): HTMLInputElement[] {
    return this.choices.map((c) => c.input);
  }

  relabel(legend: string, word: (format: F) => string): void {
    this.legend.textContent = legend;
    for (const { format, label } of this.choices) label.lastChild!.textContent = word(format);
  }
}
