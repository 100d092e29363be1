import { Emitter } from '../state/Emitter';

/** Every word the UI shows, in Japanese and English. Placeholders look like {name}. */
const STRINGS = {
  'app.title': { ja: 'キーフレームスタジオ', en: 'Keyframe Studio' },
  'app.subtitle': { ja: 'キーフレームアニメーション', en: 'Keyframe animation' },

  'tool.addKey': { ja: 'キー追加', en: 'Add key' },
  'tool.duplicate': { ja: '複製', en: 'Duplicate' },
  'tool.delete': { ja: '削除', en: 'Delete' },
  'tool.translate': { ja: '移動', en: 'Move' },
  'tool.rotate': { ja: '回転', en: 'Rotate' },
  'tool.local': { ja: 'ローカル', en: 'Local' },
  'tool.world': { ja: 'ワールド', en: 'World' },
  'tool.snap': { ja: 'スナップ', en: 'Snap' },
  'tool.loadModel': { ja: 'OBJ読込', en: 'Load OBJ' },
  'tool.help': { ja: 'ヘルプ', en: 'Help' },
  'tool.shortcut': { ja: '{label}({keys})', en: '{label} ({keys})' },

  'menu.title': { ja: '設定', en: 'Settings' },
  'menu.interpolation': { ja: '補間方法', en: 'Interpolation' },
  'menu.positionMethod': { ja: '位置', en: 'Position' },
  'menu.tangents': { ja: 'Hermiteの接線', en: 'Hermite tangents' },
  'menu.orientationMethod': { ja: '向き', en: 'Orientation' },
  'menu.eulerOrder': { ja: 'オイラー角の順序', en: 'Euler order' },
  'menu.view': { ja: '表示', en: 'View' },
  'menu.showTrajectory': { ja: '軌道', en: 'Trajectory' },
  'menu.showKeys': { ja: 'キーフレーム', en: 'Keys' },
  'menu.showLabels': { ja: 'ラベル', en: 'Labels' },
  'menu.playback': { ja: '再生', en: 'Playback' },
  'menu.speed': { ja: '再生速度', en: 'Speed' },
  'menu.loop': { ja: 'ループ再生', en: 'Loop' },
  'menu.model': { ja: 'モデル', en: 'Model' },
  'menu.loadModel': { ja: 'OBJファイルを読み込む…', en: 'Load an OBJ file…' },
  'menu.defaultModel': { ja: '既定の飛行機に戻す', en: 'Back to the airplane' },
  'menu.language': { ja: '言語 / Language', en: 'Language / 言語' },

  'position.linear': { ja: '線形補間', en: 'Linear' },
  'position.hermite': { ja: 'Hermite曲線', en: 'Hermite' },
  'position.bezier': { ja: 'Bézier曲線', en: 'Bézier' },
  'position.bspline': { ja: 'B-Spline曲線', en: 'B-spline' },
  'position.bspline-interpolating': { ja: '補間B-Spline曲線', en: 'Interpolating B-spline' },
  'tangents.catmull-rom': { ja: 'Catmull-Rom', en: 'Catmull-Rom' },
  'tangents.forward-axis': { ja: 'キーの正面 (+Z)', en: 'Key front (+Z)' },
  'orientation.none': { ja: '補間なし', en: 'None' },
  'orientation.euler': { ja: 'オイラー角', en: 'Euler angles' },
  'orientation.slerp': { ja: '四元数 (球面線形補間)', en: 'Quaternion slerp' },

  'badge.position': { ja: '位置', en: 'Position' },
  'badge.orientation': { ja: '向き', en: 'Orientation' },
  'badge.tangents': { ja: '接線', en: 'tangents' },

  'timeline.play': { ja: '再生', en: 'Play' },
  'timeline.pause': { ja: '一時停止', en: 'Pause' },
  'timeline.start': { ja: '先頭へ', en: 'Jump to start' },
  'timeline.end': { ja: '末尾へ', en: 'Jump to end' },
  'timeline.time': { ja: '{t} 秒', en: '{t} s' },
  'timeline.keyTime': { ja: 'キー{n}の時刻', en: 'Key {n} time' },
  'timeline.noKey': { ja: 'キー未選択', en: 'No key selected' },
  'timeline.seconds': { ja: '秒', en: 's' },
  'timeline.label': { ja: 'タイムライン', en: 'Timeline' },

  'key.label': { ja: '{n} · {t}秒', en: '{n} · {t} s' },

  'refusal.timeCollision': {
    ja: 'キー{key}の時刻は前後のキーの間 ({min}〜{max}秒) にしてください。時刻は変更していません。',
    en: 'Key {key} must stay between its neighbours ({min}–{max} s). Its time was not changed.',
  },
  'refusal.notANumber': { ja: '数値を入力してください。', en: 'Please enter a number.' },
  'refusal.noSuchKey': { ja: 'キー{key}はありません。', en: 'There is no key {key}.' },
  'refusal.lastKey': { ja: '最後の1つのキーは削除できません。', en: 'The last key cannot be deleted: a track needs one key.' },
  'refusal.core': { ja: '補間コアが変更を拒否しました: {message} 直前の状態を保ちます。', en: 'The interpolation core refused the change: {message} The last good state is kept.' },
  'refusal.unknown': { ja: '変更できませんでした: {message}', en: 'The change failed: {message}' },

  'trackError.1': { ja: 'キーがありません。', en: 'The track has no keys.' },
  'trackError.2': { ja: 'キー{key}の時刻が数値ではありません。', en: 'Key {key}: the time is not a number.' },
  'trackError.3': { ja: 'キー{key}の位置が数値ではありません。', en: 'Key {key}: the position is not three numbers.' },
  'trackError.4': { ja: 'キー{key}の向きが数値ではありません。', en: 'Key {key}: the rotation is not four numbers.' },
  'trackError.5': { ja: 'キー{key}の四元数の長さが0です。', en: 'Key {key}: the rotation quaternion has zero length.' },
  'trackError.6': { ja: 'キー{key}の時刻はキー{prev}より後にしてください。', en: 'Key {key} must come after key {prev}.' },
  'trackError.7': { ja: '未知の位置補間方法です。', en: 'Unknown position method.' },
  'trackError.8': { ja: '未知の向き補間方法です。', en: 'Unknown orientation method.' },
  'trackError.9': { ja: '未知の接線モードです。', en: 'Unknown tangent mode.' },
  'trackError.10': { ja: '未知のオイラー角の順序です。', en: 'Unknown Euler order.' },
  'trackError.11': { ja: '時刻が数値ではありません。', en: 'The time is not a number.' },
  'trackError.12': { ja: '補間コアのメモリが足りません。', en: 'The core ran out of memory.' },

  'model.loaded': { ja: 'モデル「{name}」を読み込みました。', en: 'Loaded the model “{name}”.' },
  'model.noObj': { ja: 'OBJファイル (.obj) がありません。モデルは変更していません。', en: 'No .obj file was given. The model was not changed.' },
  'model.empty': { ja: '「{name}」には表示できる面がありません。モデルは変更していません。', en: '“{name}” has no faces to show. The model was not changed.' },
  'model.binary': { ja: '「{name}」はテキストのOBJファイルではありません。モデルは変更していません。', en: '“{name}” is not a text OBJ file. The model was not changed.' },
  'model.noVertices': { ja: '「{name}」に頂点 (v 行) がありません。モデルは変更していません。', en: '“{name}” has no vertices (“v” lines). The model was not changed.' },
  'model.tooLarge': { ja: '「{name}」は大きすぎます ({size} MB、上限 {limit} MB)。モデルは変更していません。', en: '“{name}” is too large ({size} MB; the limit is {limit} MB). The model was not changed.' },
  'model.broken': { ja: '「{name}」をOBJとして読めませんでした ({detail})。モデルは変更していません。', en: '“{name}” could not be read as OBJ ({detail}). The model was not changed.' },
  'model.mtlBroken': { ja: '材質ファイル「{name}」を読めなかったため、標準の材質を使います。', en: 'The material file “{name}” could not be read; plain materials are used.' },
  'model.default': { ja: '既定の飛行機モデルに戻しました。', en: 'Back to the default airplane.' },
  'model.dropHint': { ja: 'OBJファイル (とMTL) をドロップするとモデルを置き換えます', en: 'Drop an OBJ file (and its MTL) to replace the model' },

  'toast.close': { ja: '閉じる', en: 'Close' },

  'help.title': { ja: '操作方法', en: 'How to use' },
  'help.intro': {
    ja: 'キーフレーム (時刻・位置・向き) を置くと、補間で連続的な動きになります。',
    en: 'Place keyframes (time, position, orientation); interpolation turns them into continuous motion.',
  },
  'help.mouse': { ja: 'マウス', en: 'Mouse' },
  'help.keyboard': { ja: 'キーボード', en: 'Keyboard' },
  'help.close': { ja: '閉じる (Esc)', en: 'Close (Esc)' },
  'help.legend': { ja: '軌道の見方', en: 'Reading the trajectory' },
  'legend.through': { ja: '曲線が通るキー', en: 'a key the curve passes through' },
  'legend.control': { ja: '制御点 (曲線は通らない)', en: 'a control point (the curve does not pass through it)' },
  'legend.polygon': { ja: '制御多角形 (Bézier・B-Spline)', en: 'the control polygon (Bézier, B-spline)' },
  'legend.curve': { ja: '軌道 (補間コアで計算)', en: 'the trajectory (computed by the core)' },
  'legend.triads': { ja: '一定時間ごとの向き (赤X・緑Y・青Z=正面)', en: 'orientation at even time steps (red X, green Y, blue Z = front)' },

  'mouse.clickGround': { ja: '地面をクリック: そこにキーを追加 (選択中のキーの次、なければ最後)', en: 'Click the ground: add a key there (after the selected key, else at the end)' },
  'mouse.clickKey': { ja: 'キーをクリック: 選択', en: 'Click a key: select it' },
  'mouse.dragGizmo': { ja: 'ギズモをドラッグ: 選択したキーを移動・回転', en: 'Drag the gizmo: move or rotate the selected key' },
  'mouse.orbit': { ja: 'ドラッグ: 視点の回転 / 右ドラッグ: 平行移動 / ホイール: ズーム', en: 'Drag: orbit / right-drag: pan / wheel: zoom' },
  'mouse.scrub': { ja: 'タイムラインをドラッグ: 時刻を動かす', en: 'Drag on the timeline: scrub the time' },
  'mouse.retime': { ja: 'タイムラインのキーをドラッグ: キーの時刻を変更', en: 'Drag a key on the timeline: change its time' },
  'mouse.drop': { ja: 'OBJ (+MTL) ファイルをドロップ: モデルを置き換え', en: 'Drop an OBJ (+MTL) file: replace the model' },

  'action.position': { ja: '位置の補間: {method}', en: 'Position: {method}' },
  'action.orientation': { ja: '向きの補間: {method}', en: 'Orientation: {method}' },
  'action.toggleTangents': { ja: 'Hermiteの接線: 前後のキーの差 (Catmull-Rom) ↔ キーの正面 (+Z)', en: 'Hermite tangents: from neighbours (Catmull-Rom) ↔ key front (+Z)' },
  'action.cycleEulerOrder': { ja: 'オイラー角の順序を切り替え', en: 'Next Euler order' },
  'action.playPause': { ja: '再生 / 一時停止', en: 'Play / pause' },
  'action.toStart': { ja: '先頭へ', en: 'Jump to start' },
  'action.toEnd': { ja: '末尾へ', en: 'Jump to end' },
  'action.stepBack': { ja: '0.1秒戻る', en: 'Step back 0.1 s' },
  'action.stepForward': { ja: '0.1秒進む', en: 'Step forward 0.1 s' },
  'action.addKey': { ja: 'キーを追加 (選択中のキーの次、なければ最後)', en: 'Add a key (after the selected key, else at the end)' },
  'action.duplicateKey': { ja: '選択したキーを複製', en: 'Duplicate the selected key' },
  'action.deleteKey': { ja: '選択したキーを削除', en: 'Delete the selected key' },
  'action.previousKey': { ja: '前のキーを選択', en: 'Select the previous key' },
  'action.nextKey': { ja: '次のキーを選択', en: 'Select the next key' },
  'action.escape': { ja: '選択解除 / ヘルプを閉じる', en: 'Deselect / close the help' },
  'action.translate': { ja: 'ギズモ: 移動', en: 'Gizmo: move' },
  'action.rotate': { ja: 'ギズモ: 回転', en: 'Gizmo: rotate' },
  'action.toggleSpace': { ja: 'ギズモ: ローカル軸 ↔ ワールド軸', en: 'Gizmo: local ↔ world axes' },
  'action.toggleSnap': { ja: 'スナップ (0.25 / 15° / 0.1秒) の切り替え', en: 'Snapping on/off (0.25 / 15° / 0.1 s)' },
  'action.toggleTrajectory': { ja: '軌道の表示切り替え', en: 'Show/hide the trajectory' },
  'action.toggleKeys': { ja: 'キーの表示切り替え', en: 'Show/hide the keys' },
  'action.toggleLabels': { ja: 'ラベルの表示切り替え', en: 'Show/hide the labels' },
  'action.frameAll': { ja: '全体が見えるように視点を合わせる', en: 'Frame all keys' },
  'action.loadModel': { ja: 'OBJモデルを読み込む', en: 'Load an OBJ model' },
  'action.help': { ja: 'このヘルプの表示切り替え', en: 'Show/hide this help' },

  'state.on': { ja: 'オン', en: 'on' },
  'state.off': { ja: 'オフ', en: 'off' },
  'notice.snap': { ja: 'スナップ: {state}', en: 'Snapping: {state}' },

  'unsupported.title': { ja: 'このブラウザでは動作しません', en: 'This browser cannot run Keyframe Studio' },
  'unsupported.webgl2': { ja: 'WebGL 2 が使えません (3D表示に必要です)。', en: 'WebGL 2 is not available (needed for the 3D view).' },
  'unsupported.wasm': { ja: 'WebAssembly が使えません (補間の計算に必要です)。', en: 'WebAssembly is not available (needed for the interpolation).' },
  'unsupported.hint': {
    ja: '最新の Chrome・Edge・Firefox・Safari で開き、ハードウェアアクセラレーションを有効にしてください。',
    en: 'Open this page in a current Chrome, Edge, Firefox or Safari with hardware acceleration turned on.',
  },
  'unsupported.startTitle': { ja: 'キーフレームスタジオを起動できませんでした', en: 'Keyframe Studio could not start' },
  'unsupported.reload': { ja: 'ページを再読み込みしてください。続く場合は .wasm ファイルが配信されているか確認してください。', en: 'Please reload the page. If this persists, check that the .wasm files are being served.' },
  'unsupported.startFailed': { ja: '起動中にエラーが発生しました: {detail}', en: 'An error stopped the start: {detail}' },
  'unsupported.coreFailed': { ja: '補間コア (WebAssembly) を読み込めませんでした: {detail}', en: 'The interpolation core (WebAssembly) could not be loaded: {detail}' },
} as const satisfies Record<string, Record<Language, string>>;

export type Language = 'ja' | 'en';
export const LANGUAGES: readonly Language[] = ['ja', 'en'];
/** Each language's name in itself (for the language menu). */
export const LANGUAGE_NAMES: Readonly<Record<Language, string>> = { ja: '日本語', en: 'English' };
export type StringId = keyof typeof STRINGS;
export type StringParams = Readonly<Record<string, string | number>>;

/** The string `id` in `language`, with {placeholders} filled from `params`. */
export function translate(language: Language, id: StringId, params?: StringParams): string {
  const template: string = STRINGS[id][language];
  return params ? template.replace(/\{(\w+)\}/g, (m, name: string) => (name in params ? String(params[name]) : m)) : template;
}

/** Whether `id` names a string (for ids built at run time, e.g. from an error code). */
export function isStringId(id: string): id is StringId {
  return Object.hasOwn(STRINGS, id);
}

/** Japanese for a Japanese browser, English otherwise. */
export function detectLanguage(browserLanguage: string | undefined): Language {
  return browserLanguage?.toLowerCase().startsWith('ja') ? 'ja' : 'en';
}

/** The current language; the UI re-labels itself when it changes. */
export class Localizer {
  private current: Language;
  private readonly changes = new Emitter<Language>();

  constructor(language: Language) {
    this.current = language;
  }

  get language(): Language {
    return this.current;
  }

  set language(language: Language) {
    if (language === this.current) return;
    this.current = language;
    document.documentElement.lang = language;
    this.changes.emit(language);
  }

  t(id: StringId, params?: StringParams): string {
    return translate(this.current, id, params);
  }

  /** Calls `relabel` now and after every language change. */
  bind(relabel: () => void): () => void {
    relabel();
    return this.changes.on(relabel);
  }
}
