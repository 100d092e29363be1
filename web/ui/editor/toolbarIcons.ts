// The toolbar's line icons (web/ui/icons.ts draws them), in the editor's chunk rather than every page's first load.
import { addIcons } from '../icons';

addIcons({
  add: 'M12 5v14M5 12h14',
  duplicate: 'M9 9h10v10H9zM5 15V5h10',
  delete: 'M5 7h14M10 7V4.5h4V7M7 7l1 12.5h8L17 7',
  move: 'M12 3v18M3 12h18M12 3l-3 3M12 3l3 3M12 21l-3-3M12 21l3-3M3 12l3-3M3 12l3 3M21 12l-3-3M21 12l-3 3',
  rotate: 'M19 12a7 7 0 1 1-2.05-4.95M19 4.5V8h-3.5',
  axes: 'M6 18V5M6 18h13M6 18l8-6M6 5l-2 2.5M6 5l2 2.5M19 18l-2.5-2M19 18l-2.5 2',
  snap: 'M4 4h4v4H4zM10 4h4v4h-4zM16 4h4v4h-4zM4 10h4v4H4zM10 10h4v4h-4zM16 10h4v4h-4zM4 16h4v4H4zM10 16h4v4h-4zM16 16h4v4h-4z',
  upload: 'M12 15V4M8 8l4-4 4 4M5 14v5h14v-5',
  help: 'M9.5 9a2.5 2.5 0 1 1 3.5 2.3c-.6.3-1 .9-1 1.6V14M12 17.5v.5M12 21a9 9 0 1 1 0-18 9 9 0 0 1 0 18z',
  undo: 'M9 14L4 9l5-5M4 9h10.5a5.5 5.5 0 0 1 0 11H11',
  redo: 'M15 14l5-5-5-5M20 9H9.5a5.5 5.5 0 0 0 0 11H13',
  save: 'M12 4v11M8 11l4 4 4-4M5 19h14',
  open: 'M3 7V5.5A1.5 1.5 0 0 1 4.5 4H9l2 2.5h8.5A1.5 1.5 0 0 1 21 8v10.5a1.5 1.5 0 0 1-1.5 1.5h-15A1.5 1.5 0 0 1 3 18.5z',
  share: 'M10 14a4.5 4.5 0 0 0 6.4 0l3-3a4.5 4.5 0 0 0-6.4-6.4l-1 1M14 10a4.5 4.5 0 0 0-6.4 0l-3 3a4.5 4.5 0 0 0 6.4 6.4l1-1',
  embed: 'M8 7l-5 5 5 5M16 7l5 5-5 5M13.5 5l-3 14',
  frame: 'M4 9V4h5M15 4h5v5M20 15v5h-5M9 20H4v-5M9 12h6M12 9v6',
  examples: 'M5 4h10l4 4v12H5zM15 4v4h4M8 12h8M8 16h6',
  present: 'M3 4h18v11H3zM12 15v5M8 20h8M7 11l3-3 2 2 4-4',
  more: 'M5 12h.01M12 12h.01M19 12h.01',
});
