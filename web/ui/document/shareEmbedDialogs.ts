import 'virtual:strings/shareEmbed'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)

// The share and embed dialogs: one chunk, fetched when either first opens.
export { EmbedDialog } from './EmbedDialog';
export { ShareDialog } from './ShareDialog';
