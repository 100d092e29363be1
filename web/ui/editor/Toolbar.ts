import { DEFAULT_EDITOR_FIELDS, type EditorFields } from '../../state/EditorState';
import type { ActionId, ActionTable } from './actions';
import { element, iconButton } from '../dom';
import type { IconName } from '../icons';
import { shortcutText } from './Shortcuts';
import type { Localizer, StringId } from '../strings';

interface ToolSpec {
  readonly action: ActionId;
  readonly icon: IconName;
  /** The label, given the editor state (for toggles that name their current state). */
  readonly label: (s: EditorFields) => StringId;
}

const GROUPS: readonly (readonly ToolSpec[])[] = [
  [
    { action: 'addKey', icon: 'add', label: () => 'tool.addKey' },
    { action: 'duplicateKey', icon: 'duplicate', label: () => 'tool.duplicate' },
    { action: 'deleteKey', icon: 'delete', label: () => 'tool.delete' },
  ],
  [
    { action: 'translate', icon: 'move', label: () => 'tool.translate' },
    { action: 'rotate', icon: 'rotate', label: () => 'tool.rotate' },
    { action: 'toggleSpace', icon: 'axes', label: (s) => (s.gizmoSpace === 'local' ? 'tool.local' : 'tool.world') },
    { action: 'toggleSnap', icon: 'snap', label: () => 'tool.snap' },
  ],
  [
    { action: 'loadModel', icon: 'upload', label: () => 'tool.loadModel' },
    { action: 'help', icon: 'help', label: () => 'tool.help' },
  ],
];

/** The tool buttons at the top left, each the twin of a keyboard shortcut (same action). */
export class Toolbar {
  readonly root = element('div', 'toolbar');
  private readonly title = element('div', 'app-title');
  private readonly subtitle = element('div', 'app-subtitle');
  private readonly buttons: { spec: ToolSpec; view: ReturnType<typeof iconButton> }[] = [];
  private state: EditorFields = DEFAULT_EDITOR_FIELDS;

  constructor(parent: HTMLElement, private readonly localizer: Localizer, actions: ActionTable) {
    const brand = element('div', 'brand');
    brand.append(this.title, this.subtitle);
    this.root.append(brand);
    for (const group of GROUPS) {
      const g = element('div', 'tool-group');
      for (const spec of group) {
        const view = iconButton(`tool tool-${spec.action}`, spec.icon, () => actions[spec.action]());
        this.buttons.push({ spec, view });
        g.append(view.button);
      }
      this.root.append(g);
    }
    parent.append(this.root);
    localizer.bind(() => this.relabel());
  }

  /** Reflects the editor state: active tool, axes, snapping, whether a key is selected. */
  setState(state: EditorFields, keyCount: number): void {
    this.state = state;
    for (const { spec, view } of this.buttons) {
      const b = view.button;
      const active =
        (spec.action === 'translate' && state.gizmoMode === 'translate') ||
        (spec.action === 'rotate' && state.gizmoMode === 'rotate') ||
        (spec.action === 'toggleSnap' && state.snap);
      b.classList.toggle('active', active);
      b.setAttribute('aria-pressed', String(active));
      if (spec.action === 'duplicateKey') b.disabled = state.selected === null;
      if (spec.action === 'deleteKey') b.disabled = state.selected === null || keyCount <= 1;
    }
    this.relabel();
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.title.textContent = t('app.title');
    this.subtitle.textContent = t('app.subtitle');
    for (const { spec, view } of this.buttons) {
      const label = t(spec.label(this.state));
      view.setLabel(label, t('tool.shortcut', { label, keys: shortcutText(spec.action) }));
    }
  }
}
