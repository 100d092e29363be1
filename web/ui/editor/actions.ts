import type { OrientationMethod, PositionMethod } from '../../core/types';

/** Everything a key, a toolbar button or a help entry can trigger. */
export type ActionId =
  | `position:${PositionMethod}`
  | `orientation:${OrientationMethod}`
  | 'toggleTangents' | 'cycleEulerOrder'
  | 'playPause' | 'toStart' | 'toEnd' | 'stepBack' | 'stepForward'
  | 'addKey' | 'duplicateKey' | 'deleteKey' | 'previousKey' | 'nextKey' | 'escape'
  | 'translate' | 'rotate' | 'toggleSpace' | 'toggleSnap'
  | 'toggleTrajectory' | 'toggleKeys' | 'toggleLabels'
  | 'toggleCompare' | 'togglePlots' | 'toggleConstruction'
  | 'frameAll' | 'loadModel' | 'help';

/** What each action does (built once by the app). */
export type ActionTable = Readonly<Record<ActionId, () => void>>;
