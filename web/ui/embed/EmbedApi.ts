import * as v from 'valibot';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES } from '../../core/types';
import type { EulerOrder, OrientationMethod, PositionMethod, TangentMode } from '../../core/types';

/**
 * The embedded player's postMessage API (documented in README.md, "Embedding"). A host page sends
 * `{ type: 'keyframe-studio', action, … }`; the player answers the sender with a 'state' event, and
 * announces 'ready' (once) and 'state' (when playback starts or stops by itself) to its parent.
 * Any origin may control a player: it only plays a public document given in its own address, and
 * a command can change nothing but playback and the methods in memory (no storage, no network).
 * A message of any other shape is ignored without an answer.
 */

export const MESSAGE_TYPE = 'keyframe-studio';
export const API_VERSION = 1;

const id = v.optional(v.union([v.pipe(v.string(), v.maxLength(100)), v.pipe(v.number(), v.finite())]));
const type = v.literal(MESSAGE_TYPE);
const methods = {
  position: v.optional(v.picklist(POSITION_METHODS)),
  orientation: v.optional(v.picklist(ORIENTATION_METHODS)),
  tangents: v.optional(v.picklist(TANGENT_MODES)),
  eulerOrder: v.optional(v.picklist(EULER_ORDERS)),
};

/** Every command, field by field; strict: an unknown field makes the message unknown. */
const commandSchema = v.variant('action', [
  v.strictObject({ type, action: v.literal('play'), id }),
  v.strictObject({ type, action: v.literal('pause'), id }),
  v.strictObject({ type, action: v.literal('getState'), id }),
  v.strictObject({ type, action: v.literal('seek'), time: v.pipe(v.number(), v.finite()), id }),
  v.pipe(
    v.strictObject({ type, action: v.literal('setMethods'), ...methods, id }),
    v.check((m) => m.position !== undefined || m.orientation !== undefined || m.tangents !== undefined || m.eulerOrder !== undefined),
  ),
]);

export type EmbedCommand = v.InferOutput<typeof commandSchema>;

export interface MethodChoice {
  readonly position?: PositionMethod;
  readonly orientation?: OrientationMethod;
  readonly tangents?: TangentMode;
  readonly eulerOrder?: EulerOrder;
}

/** What every event reports. */
export interface PlayerState {
  /** The playhead, in seconds. */
  readonly time: number;
  readonly playing: boolean;
  /** The animated span: first and last key times. */
  readonly start: number;
  readonly end: number;
  readonly loop: boolean;
  readonly position: PositionMethod;
  readonly orientation: OrientationMethod;
  readonly tangents: TangentMode;
  readonly eulerOrder: EulerOrder;
}

export type PlayerEvent = PlayerState & {
  readonly type: typeof MESSAGE_TYPE;
  readonly event: 'ready' | 'state';
  readonly version: typeof API_VERSION;
  /** The command's `id`, when it had one. */
  readonly id?: string | number;
  /** On 'ready' when the document in the address could not be loaded: the validator's reason code. */
  readonly error?: string;
};

/** What the API drives. */
export interface EmbedControls {
  play(): void;
  pause(): void;
  /** Puts the playhead at `time`, within the animated span. */
  seek(time: number): void;
  setMethods(choice: MethodChoice): void;
  state(): PlayerState;
}

/** The command in a message's data, or null for anything else. Never throws. */
export function parseCommand(data: unknown): EmbedCommand | null {
  try {
    const result = v.safeParse(commandSchema, data);
    return result.success ? result.output : null;
  } catch {
    return null;
  }
}

/** The window a message came from, when it can be answered (not this one, not a port or a worker). */
function replyTarget(event: MessageEvent): Window | null {
  const source = event.source as Window | null;
  return source && source !== window && typeof source.postMessage === 'function' && 'window' in source ? source : null;
}

/** Listens for commands on `window` and reports to the host page. */
export class EmbedApi {
  /** True while a command runs, so that its own playing change is answered, not announced too. */
  private answering = false;

  constructor(private readonly controls: EmbedControls, private readonly error?: string) {
    window.addEventListener('message', (e) => this.onMessage(e));
  }

  /** Tells the parent page that the player is ready. */
  announceReady(): void {
    this.post(window.parent, this.event('ready'), '*');
  }

  /** Tells the parent page that playback started or stopped without a command (a click, the end). */
  announceState(): void {
    if (!this.answering) this.post(window.parent, this.event('state'), '*');
  }

  private onMessage(e: MessageEvent): void {
    const target = replyTarget(e);
    const command = target && parseCommand(e.data);
    if (!target || !command) return;
    this.answering = true;
    try {
      this.run(command);
    } finally {
      this.answering = false;
    }
    // Only the sender hears the answer; a page without an origin ('null', e.g. a file) is answered with '*'.
    this.post(target, this.event('state', command.id), e.origin === 'null' ? '*' : e.origin);
  }

  private run(command: EmbedCommand): void {
    switch (command.action) {
      case 'play':
        return this.controls.play();
      case 'pause':
        return this.controls.pause();
      case 'seek':
        return this.controls.seek(command.time);
      case 'setMethods': {
        const { position, orientation, tangents, eulerOrder } = command;
        return this.controls.setMethods({ position, orientation, tangents, eulerOrder });
      }
      case 'getState':
        return;
    }
  }

  private event(event: PlayerEvent['event'], commandId?: string | number): PlayerEvent {
    return {
      type: MESSAGE_TYPE, event, version: API_VERSION, ...this.controls.state(),
      ...(commandId !== undefined && { id: commandId }),
      ...(event === 'ready' && this.error !== undefined && { error: this.error }),
    };
  }

  private post(target: Window, message: PlayerEvent, origin: string): void {
    if (target === window) return; // not embedded: nobody to tell
    try {
      target.postMessage(message, { targetOrigin: origin });
    } catch {
      // The host went away or navigated: nothing to tell.
    }
  }
}
