import { ACTION_IDS, actionOfKey, type ActionId, type KeyPress } from './actionTable';
import type { IconName } from '../icons';
import type { Localizer, StringId } from '../strings';

/**
 * Which focused fields keep an action's keys for themselves (web/ui/editor/KeyboardShortcuts.ts).
 * 'all': text fields every key, a drop-down every key but Esc, a slider or check box its arrows;
 * 'text': only text fields (their own Ctrl+Z undoes the typing);
 * 'none': no field (Ctrl+S and Ctrl+O save and open the document from anywhere).
 */
export type FieldsKeep = 'all' | 'text' | 'none';

/** One thing the user can do, however it is triggered: its keys are in BINDINGS (actionTable.ts). */
export interface Action {
  readonly perform: () => void;
  /** Its name on a toolbar button (a toggle may name its state: Local / World). */
  readonly label: (l: Localizer) => string;
  /** What it does, as the help lists it; the label when absent. */
  readonly description?: (l: Localizer) => string;
  /** Its name as an entry of the settings panel, where it has one. */
  readonly menuLabel?: StringId;
  /** Its toolbar icon, where it has a button. */
  readonly icon?: IconName;
  /** False greys its button out (its keys still run it: it then does nothing). */
  readonly enabled?: () => boolean;
  /** For a button that shows a state: pressed or not. */
  readonly active?: () => boolean;
  /** Its keys still work while the help is open (to close it). */
  readonly inHelp?: boolean;
  /** Default 'all'. */
  readonly fieldsKeep?: FieldsKeep;
}

/** A factory's actions, one per id (the type makes it name every id it owns). */
export type Actions<K extends ActionId> = { readonly [P in K]: Action };

/** The one table of what every action does: the keyboard, the toolbar, the menu and the help read it. */
export class ActionRegistry {
  private readonly actions = new Map<ActionId, Action>();

  /** Adds actions; an id may be registered once only. */
  register(actions: Partial<Record<ActionId, Action>>): void {
    for (const [id, action] of Object.entries(actions) as [ActionId, Action][]) {
      if (this.actions.has(id)) throw new Error(`action ${id} is registered twice`);
      this.actions.set(id, action);
    }
  }

  get(id: ActionId): Action {
    const action = this.actions.get(id);
    if (!action) throw new Error(`action ${id} is not registered`);
    return action;
  }

  perform(id: ActionId): void {
    this.get(id).perform();
  }

  /** The ids no factory registered (none once the app is wired). */
  missing(): ActionId[] {
    return ACTION_IDS.filter((id) => !this.actions.has(id));
  }

  /** The action a keydown runs, or null. */
  keyTest(e: KeyPress): Action | null {
    const id = actionOfKey(e);
    return id === null ? null : this.get(id);
  }
}
