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
  'tool.local': { ja: 'ローカル座標', en: 'Local space' },
  'tool.world': { ja: 'ワールド座標', en: 'World space' },
  'tool.snap': { ja: 'スナップ', en: 'Snap' },
  'tool.loadModel': { ja: 'モデル読込', en: 'Load model' },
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
  'menu.loadModel': { ja: 'モデルを読み込む (OBJ / glTF)…', en: 'Load a model (OBJ / glTF)…' },
  'menu.defaultModel': { ja: '既定の飛行機に戻す', en: 'Back to the airplane' },
  'menu.language': { ja: '言語 / Language', en: 'Language / 言語' },

  'position.linear': { ja: '線形補間', en: 'Linear' },
  'position.hermite': { ja: 'Hermite曲線', en: 'Hermite' },
  'position.bezier': { ja: 'Bézier曲線', en: 'Bézier' },
  'position.bspline': { ja: 'B-Spline曲線', en: 'B-spline' },
  'position.bspline-interpolating': { ja: '補間B-Spline曲線', en: 'Interpolating B-spline' },
  'tangents.catmull-rom': { ja: 'Catmull-Rom', en: 'Catmull-Rom' },
  'tangents.forward-axis': { ja: 'キーの正面 (+Z)', en: 'Key front (+Z)' },
  'tangents.next-difference': { ja: '方法1: 次のキーとの差', en: 'To the next key' },
  'tangents.sample-code-axis': { ja: '方法2: キーの向き', en: 'Key axis (−Z)' },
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
  'timeline.playhead': { ja: '再生位置', en: 'Playhead' },
  'stage.label': {
    ja: '3D ビュー: 動く物体と {n} 個のキー。位置は{position}、向きは{orientation}',
    en: '3D view: the animated object and its {n} keys; position {position}, orientation {orientation}',
  },
  'timeline.keyName': { ja: 'キー {n}, {time}', en: 'Key {n}, {time}' },

  'key.label': { ja: '{n} · {time}', en: '{n} · {time}' },

  'refusal.timeCollision': {
    ja: 'キー{key}の時刻は前後のキーの間 ({min} 秒〜{max} 秒) にしてください。時刻は変更していません。',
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
  'trackError.13': { ja: 'キー{key}の時刻はキー{prev}より {gap} 秒以上後にしてください。', en: 'Key {key} must come at least {gap} s after key {prev}.' },
  'trackError.14': { ja: 'キー{key}の時刻が範囲 (±{maxTime} 秒) の外です。', en: 'Key {key}: the time is outside ±{maxTime} s.' },
  'trackError.15': { ja: 'キー{key}の位置の座標が範囲 (±{maxCoordinate}) の外です。', en: 'Key {key}: a coordinate of the position is outside ±{maxCoordinate}.' },

  'model.loaded': { ja: 'モデル「{name}」を読み込みました。', en: 'Loaded the model “{name}”.' },
  'model.noObj': { ja: 'OBJファイル (.obj) がありません。モデルは変更していません。', en: 'No .obj file was given. The model was not changed.' },
  'model.empty': { ja: '「{name}」には表示できる面がありません。モデルは変更していません。', en: '“{name}” has no faces to show. The model was not changed.' },
  'model.binary': { ja: '「{name}」はテキストのOBJファイルではありません。モデルは変更していません。', en: '“{name}” is not a text OBJ file. The model was not changed.' },
  'model.noVertices': { ja: '「{name}」に頂点 (v 行) がありません。モデルは変更していません。', en: '“{name}” has no vertices (“v” lines). The model was not changed.' },
  'model.tooLarge': { ja: '「{name}」は大きすぎます ({size} MB、上限 {limit} MB)。モデルは変更していません。', en: '“{name}” is too large ({size} MB; the limit is {limit} MB). The model was not changed.' },
  'model.broken': { ja: '「{name}」をOBJとして読めませんでした ({detail})。モデルは変更していません。', en: '“{name}” could not be read as OBJ ({detail}). The model was not changed.' },
  'model.mtlBroken': { ja: '材質ファイル「{name}」を読めなかったため、標準の材質を使います。', en: 'The material file “{name}” could not be read; plain materials are used.' },
  'model.default': { ja: '既定の飛行機モデルに戻しました。', en: 'Back to the default airplane.' },
  'model.dropHint': { ja: 'OBJファイル (とMTL) か glTF (.glb / .gltf) をドロップするとモデルを置き換えます', en: 'Drop an OBJ file (and its MTL) or a glTF file (.glb / .gltf) to replace the model' },

  'toast.close': { ja: '閉じる', en: 'Close' },
  'toast.more': { ja: 'ほかに {n} 件のメッセージ (閉じると次を表示)', en: '{n} more (close a message to see the next)' },

  'help.title': { ja: '操作方法', en: 'How to use' },
  'help.intro': {
    ja: 'キーフレーム (時刻・位置・向き) を置くと、補間で連続的な動きになります。',
    en: 'Place keyframes (time, position, orientation); interpolation turns them into continuous motion.',
  },
  'help.keyboard': { ja: 'キーボード', en: 'Keyboard' },
  'help.close': { ja: '閉じる (Esc)', en: 'Close (Esc)' },
  'help.legend': { ja: '軌道の見方', en: 'Reading the trajectory' },
  'legend.through': { ja: '曲線が通るキー', en: 'a key the curve passes through' },
  'legend.control': { ja: '制御点 (曲線は通らない)', en: 'a control point (the curve does not pass through it)' },
  'legend.polygon': { ja: '制御多角形 (Bézier・B-Spline)', en: 'the control polygon (Bézier, B-spline)' },
  'legend.curve': { ja: '軌道 (補間コアで計算)', en: 'the trajectory (computed by the core)' },
  'legend.triads': { ja: '一定時間ごとの向き (赤X・緑Y・青Z=正面)', en: 'orientation at even time steps (red X, green Y, blue Z = front)' },

  'help.pointer': { ja: 'マウス・タッチ', en: 'Mouse and touch' },
  'help.task.keys': { ja: 'キーを置く', en: 'Add keys' },
  'help.task.move': { ja: 'キーを動かす・回す', en: 'Move and rotate keys' },
  'help.task.methods': { ja: '補間方法を選ぶ', en: 'Choose the methods' },
  'help.task.play': { ja: '再生する', en: 'Play' },
  'help.task.view': { ja: '見る・学ぶ', en: 'Look and learn' },
  'help.task.share': { ja: '保存・共有する', en: 'Save and share' },
  'help.task.more': { ja: 'そのほかのキー', en: 'More keys' },
  'gesture.ground': { ja: '地面をクリック / タップ', en: 'Click or tap the ground' },
  'gesture.ground.does': { ja: 'そこにキーを追加 (選択中のキーの次、なければ最後)', en: 'adds a key there (after the selected key, else at the end)' },
  'gesture.key': { ja: 'キーをクリック / タップ', en: 'Click or tap a key' },
  'gesture.key.does': { ja: 'キーを選択', en: 'selects it' },
  'gesture.gizmo': { ja: 'ギズモの矢印・輪をドラッグ', en: 'Drag the gizmo’s arrows or rings' },
  'gesture.gizmo.does': { ja: '選択したキーを移動・回転', en: 'moves or rotates the selected key' },
  'gesture.retime': { ja: 'タイムラインのキーをドラッグ', en: 'Drag a key on the timeline' },
  'gesture.retime.does': { ja: 'キーの時刻を変更', en: 'changes its time' },
  'gesture.methods.does': { ja: '位置と向きの補間方法を選ぶ', en: 'picks the position and the orientation method' },
  'gesture.play': { ja: '▶ をクリック / タップ', en: 'Click or tap ▶' },
  'gesture.play.does': { ja: '再生 / 一時停止', en: 'plays / pauses' },
  'gesture.scrub': { ja: 'タイムラインをドラッグ', en: 'Drag along the timeline' },
  'gesture.scrub.does': { ja: '時刻を動かす', en: 'moves the time' },
  'gesture.orbit': { ja: 'ドラッグ (1本指)', en: 'Drag (one finger)' },
  'gesture.orbit.does': { ja: '視点を回す', en: 'turns the view' },
  'gesture.pan': { ja: '右ドラッグ / 2本指でドラッグ', en: 'Right-drag, or drag with two fingers' },
  'gesture.pan.does': { ja: '視点を平行移動', en: 'pans the view' },
  'gesture.zoom': { ja: 'ホイール / ピンチ', en: 'Wheel or pinch' },
  'gesture.zoom.does': { ja: 'ズーム', en: 'zooms' },
  'gesture.teaching.does': { ja: '方法の比較・グラフ・曲線の作図、例題', en: 'compare the methods, plots, how the curve is built, examples' },
  'gesture.share': { ja: '「共有」「埋め込み」ボタン', en: 'The Share and Embed buttons' },
  'gesture.share.does': { ja: 'リンク / 授業ページ用のHTML', en: 'a link; HTML for a course page' },
  'gesture.drop': { ja: 'OBJ (+MTL) か glTF ファイルをドロップ', en: 'Drop an OBJ (+MTL) or glTF file' },
  'gesture.drop.does': { ja: 'モデルを置き換え', en: 'replaces the model' },

  'action.position': { ja: '位置の補間: {method}', en: 'Position: {method}' },
  'action.orientation': { ja: '向きの補間: {method}', en: 'Orientation: {method}' },
  'action.toggleTangents': { ja: 'Hermiteの接線を順に切り替え: Catmull-Rom → キーの正面 (+Z) → 方法1 (次のキーとの差分) → 方法2 (キーの向き)', en: 'Cycle Hermite tangents: Catmull-Rom → key front (+Z) → method 1 (next key difference) → method 2 (key direction)' },
  'action.cycleEulerOrder': { ja: 'オイラー角の順序を切り替え', en: 'Next Euler order' },
  'action.playPause': { ja: '再生 / 一時停止', en: 'Play / pause' },
  'action.toStart': { ja: '先頭へ', en: 'Jump to start' },
  'action.toEnd': { ja: '末尾へ', en: 'Jump to end' },
  'action.stepBack': { ja: '0.1 秒戻る', en: 'Step back 0.1 s' },
  'action.stepForward': { ja: '0.1 秒進む', en: 'Step forward 0.1 s' },
  'action.addKey': { ja: 'キーを追加 (選択中のキーの次、なければ最後)', en: 'Add a key (after the selected key, else at the end)' },
  'action.duplicateKey': { ja: '選択したキーを複製', en: 'Duplicate the selected key' },
  'action.deleteKey': { ja: '選択したキーを削除', en: 'Delete the selected key' },
  'action.previousKey': { ja: '前のキーを選択', en: 'Select the previous key' },
  'action.nextKey': { ja: '次のキーを選択', en: 'Select the next key' },
  'action.escape': { ja: '選択解除 / ヘルプを閉じる', en: 'Deselect / close the help' },
  'action.translate': { ja: 'ギズモ: 移動', en: 'Gizmo: move' },
  'action.rotate': { ja: 'ギズモ: 回転', en: 'Gizmo: rotate' },
  'action.toggleSpace': { ja: 'ギズモ: ローカル軸 ↔ ワールド軸', en: 'Gizmo: local ↔ world axes' },
  'action.toggleSnap': { ja: 'スナップ (0.25 / 15° / 0.1 秒) の切り替え', en: 'Snapping on/off (0.25 / 15° / 0.1 s)' },
  'action.toggleTrajectory': { ja: '軌道の表示切り替え', en: 'Show/hide the trajectory' },
  'action.toggleKeys': { ja: 'キーの表示切り替え', en: 'Show/hide the keys' },
  'action.toggleLabels': { ja: 'ラベルの表示切り替え', en: 'Show/hide the labels' },
  'action.frameAll': { ja: '全体が見えるように視点を合わせる', en: 'Frame all keys' },
  'action.examples': { ja: '例題の一覧を開く', en: 'Open the list of examples' },
  'action.nextExample': { ja: '次の例題(プレゼンターのクリッカー)', en: 'Next example (a presenter’s clicker)' },
  'action.previousExample': { ja: '前の例題', en: 'Previous example' },
  'action.present': { ja: 'プレゼンテーションモードの切り替え(大きな文字と太い線)', en: 'Presentation mode on/off (large text, thick lines)' },
  'tool.frameAll': { ja: '全体表示', en: 'Frame all' },
  'tool.examples': { ja: '例題', en: 'Examples' },
  'tool.present': { ja: 'プレゼン', en: 'Present' },
  'tool.more': { ja: 'その他のツール', en: 'More tools' },
  'hint.firstKey': { ja: '地面をクリックしてキーを追加', en: 'Click the ground to add a key' },
  'hint.firstKeyTouch': { ja: '地面をタップしてキーを追加', en: 'Tap the ground to add a key' },
  'hint.close': { ja: 'ヒントを閉じる', en: 'Close the hint' },
  'menu.display': { ja: '画面', en: 'Display' },
  'menu.theme': { ja: '配色', en: 'Theme' },
  'theme.dark': { ja: '暗い部屋向け(ダーク)', en: 'Dark room (dark)' },
  'theme.light': { ja: '明るい部屋向け(ライト)', en: 'Lit room (light)' },
  'menu.presentScale': { ja: 'プレゼン時の拡大率', en: 'Presentation scale' },
  'menu.presenting': { ja: 'プレゼンテーションモード', en: 'Presentation mode' },
  'action.loadModel': { ja: 'モデル (OBJ / glTF) を読み込む', en: 'Load a model (OBJ or glTF)' },
  'action.help': { ja: 'このヘルプの表示切り替え', en: 'Show/hide this help' },

  'state.on': { ja: 'オン', en: 'on' },
  'state.off': { ja: 'オフ', en: 'off' },
  'notice.snap': { ja: 'スナップ: {state}', en: 'Snapping: {state}' },

  // Teaching views: compare, plots, construction, examples.
  'action.toggleCompare': { ja: '全手法を並べて比較 (軌道・ゴースト・凡例)', en: 'Compare every method side by side (paths, ghosts, legend)' },
  'action.togglePlots': { ja: '動きのグラフ (位置・速さ・加速度・角速度)', en: 'Motion plots (position, speed, acceleration, angular speed)' },
  'action.toggleConstruction': { ja: '曲線の作り方 (制御点・de Casteljau・基底関数・式)', en: 'How the curve is built (control points, de Casteljau, basis, formula)' },
  'menu.teaching': { ja: '授業', en: 'Teaching' },
  'menu.compare': { ja: '全手法を比較 (C)', en: 'Compare methods (C)' },
  'menu.plots': { ja: '動きのグラフ (P)', en: 'Motion plots (P)' },
  'menu.construction': { ja: '曲線の作り方 (B)', en: 'How it is built (B)' },
  'menu.presets': { ja: '例題', en: 'Examples' },

  'compare.hint': { ja: 'クリックで表示/非表示。太線・不透明が今の手法。', en: 'Click to show or hide. Bold and solid: the current method.' },
  'compare.position': { ja: '位置', en: 'Position' },
  'compare.orientation': { ja: '向き', en: 'Orientation' },
  'compare.toggle': { ja: '{method}: クリックで表示/非表示', en: '{method}: click to show or hide' },
  'compare.close': { ja: '比較を終える (C)', en: 'Stop comparing (C)' },

  'plots.title': { ja: '動きのグラフ', en: 'Motion plots' },
  'plots.position': { ja: '位置', en: 'Position' },
  'plots.speed': { ja: '速さ |p′(t)| (/秒)', en: 'Speed |p′(t)| (per s)' },
  'plots.acceleration': { ja: '加速度 |p″(t)| (/秒²)', en: 'Acceleration |p″(t)| (per s²)' },
  'plots.angular': { ja: '角速度 |ω(t)|', en: 'Angular speed |ω(t)|' },
  'plots.legend': {
    ja: '印は今の手法で値が跳ぶキー (C0 = 速度、G1 = 速さだけ、C1 = 加速度が不連続)。k1, k2… はキーの番号。グラフをクリックでその時刻へ。',
    en: 'Marks: where the current method makes a value jump (C0: the velocity, G1: the speed only, C1: the acceleration). k1, k2…: the keys. Click a plot to go to that time.',
  },
  'plots.showAll': { ja: 'すべてのグラフを表示', en: 'Show all plots' },
  'plots.close': { ja: 'グラフを閉じる (P)', en: 'Close the plots (P)' },
  'mark.step': { ja: '段差', en: 'step' },
  'mark.velocity': { ja: '速度が跳ぶ (C0)', en: 'velocity jumps (C0)' },
  'mark.speed': { ja: '速さが跳ぶ (G1)', en: 'speed jumps (G1)' },
  'mark.acceleration': { ja: '加速度が跳ぶ (C1)', en: 'acceleration jumps (C1)' },
  'mark.angular': { ja: '角速度が跳ぶ (C0)', en: 'angular velocity jumps (C0)' },
  'mark.orientation': { ja: '姿勢が跳ぶ', en: 'orientation jumps' },
  'orientation.slerp-naive': { ja: '符号チェックなし', en: 'No sign check' },
  'naive.dot': { ja: 'キー{a}→{b}: q{a}·q{b} = {dot}', en: 'Keys {a} → {b}: q{a}·q{b} = {dot}' },
  'naive.long': {
    ja: '内積が負。符号チェックなしの補間は {naive}° の遠回り、最短弧の球面線形補間は q{b} を −q{b} に替えて {short}° だけ回ります。',
    en: 'Negative: slerp without the sign check turns the long way, {naive}°; the shortest arc takes −q{b} instead and turns {short}°.',
  },
  'naive.short': { ja: '内積が正。どちらも同じ {short}° の弧を回ります。', en: 'Positive: both turn the same {short}° arc.' },
  'teach.loading': { ja: '授業用の表示を読み込んでいます…', en: 'Loading the teaching views…' },
  'teach.loadFailed': { ja: '授業用の表示を読み込めませんでした ({detail})。接続を確かめて、もう一度開いてください。', en: 'The teaching views could not be loaded ({detail}). Check the connection and open them again.' },
  'model.loaderFailed': { ja: 'OBJ読込の機能を読み込めませんでした ({detail})。接続を確かめて、もう一度試してください。', en: 'The OBJ loader could not be loaded ({detail}). Check the connection and try again.' },

  'explain.title': { ja: '曲線の作り方', en: 'How the curve is built' },
  'explain.close': { ja: '閉じる (B)', en: 'Close (B)' },
  'explain.linear': { ja: '隣り合う2つのキーを直線で結びます。キーで速度が急に変わります (C0)。', en: 'Joins neighbouring keys by straight lines; the velocity changes abruptly at every key (C0).' },
  'explain.hermite': {
    ja: '区間の両端の位置と速度 (接線 v) から3次式を作ります。キーで速度は連続、加速度は不連続です (C1)。矢印は接線 × d/3 (同じ曲線の Bézier 制御点)。方法2 (サンプルコード) は接線に d を掛けないので、矢印は接線 × 1/3 で、区間の長さが違うキーでは速さが変わります (G1)。',
    en: 'A cubic from the two end positions and velocities (tangents v): the velocity is continuous at the keys, the acceleration jumps (C1). Arrows: tangent × d/3 (the same curve\'s Bézier handles). Method 2 (the sample code) does not multiply its tangents by d: its arrows are tangent × 1/3, and the speed jumps at a key between segments of different durations (G1).',
  },
  'explain.bezier': {
    ja: 'キー4つずつ (1–4, 4–7, …) で1本の曲線。通るのは両端だけで、中の2点は曲線を引っ張ります。つなぎ目は前後の点が一直線のときだけ滑らか。線は de Casteljau の作図 (線形補間の繰り返し)。',
    en: 'Four keys at a time (1–4, 4–7, …) make one curve: it passes through the ends only, the middle two pull. Joints are smooth only where the points around them are collinear. Lines: de Casteljau\'s construction (repeated linear interpolation).',
  },
  'explain.bspline': {
    ja: '4つの制御点の重み付き平均。重みは常に正で和が1なので、曲線はキーを通らず角を丸めます。キーが等間隔なら、どこでも C2 です。',
    en: 'A weighted average of four control points: the weights are positive and sum to 1, so the curve rounds the corners and misses the keys. C2 everywhere when the keys are evenly timed.',
  },
  'explain.bspline-interpolating': {
    ja: '曲線がすべてのキーを通るように、制御点 C を連立方程式 (三重対角) で解いた B-Spline。紫の ◇ が解いた制御点、点線がそれぞれの通すキーへ。',
    en: 'A B-spline on control points C solved (a tridiagonal system) so that the curve passes through every key. Purple diamonds: the solved control points, dotted to the key each one reproduces.',
  },
  'explain.none': { ja: '次のキーまで向きを変えず、キーで急に切り替わります。', en: 'Holds each key\'s orientation until the next key, then jumps.' },
  'explain.euler': {
    ja: '3つの角度をそれぞれ線形補間します。±180° をまたぐと遠回りし、中央の軸が 90° になるとジンバルロックが起きます。',
    en: 'Interpolates the three angles separately: it goes the long way round across ±180°, and locks when the middle angle reaches 90° (gimbal lock).',
  },
  'explain.slerp': {
    ja: '単位四元数の球面上で最短の弧をたどります。回転軸も角速度も一定。q と −q は同じ回転です。',
    en: 'Follows the shortest arc on the sphere of unit quaternions: a fixed axis at a constant rate. q and −q are the same rotation.',
  },
  'construction.legend': {
    ja: '3D表示: ◇ 制御点と今の重み、● de Casteljau の点、→ 接線、◎ 現在位置 (補間コア)。',
    en: 'In 3D: ◇ control points with their weights now, ● de Casteljau points, → tangents, ◎ the current point (core).',
  },
  'basis.captionS': { ja: '基底関数 (区間の s = {value})', en: 'Basis at s = {value} (segment)' },
  'basis.captionU': { ja: '基底関数 (グループの u = {value})', en: 'Basis at u = {value} (group)' },
  'basis.key': { ja: 'キー{n}', en: 'key {n}' },
  'basis.control': { ja: 'C{n}', en: 'C{n}' },
  'basis.tangent': { ja: '接線{n}', en: 'tangent {n}' },
  'basis.phantom': { ja: '仮想点', en: 'phantom' },

  'preset.opened': { ja: '例題「{title}」: {point}', en: 'Example “{title}”: {point}' },
  'preset.bspline-loop.title': { ja: 'B-Spline は角を丸める', en: 'The B-spline rounds the corners' },
  'preset.bspline-loop.point': {
    ja: '正方形を一周します。B-Spline は角のキーを通らず内側を回り、補間 B-Spline はすべてのキーを通ります。',
    en: 'A square flown once round: the B-spline passes inside the corner keys, the interpolating B-spline passes through every key.',
  },
  'preset.bezier-joints.title': { ja: 'Bézier のつなぎ目', en: 'Bézier joints' },
  'preset.bezier-joints.point': {
    ja: 'キー4では前後の点が一直線で等間隔なので滑らか (C1)。キー7では折れ曲がり、速度が飛びます (C0)。グラフの印を見てください。',
    en: 'At key 4 the points around the joint are collinear and evenly spaced: smooth (C1). At key 7 they make a corner and the velocity jumps (C0): see the marks on the plots.',
  },
  'preset.euler-long-way.title': { ja: 'オイラー角の遠回り', en: 'Euler goes the long way' },
  'preset.euler-long-way.point': {
    ja: '機首の向きが180°をまたぐ旋回 (キー2→3)。オイラー角は130°から−160°へ290°も回り、球面線形補間は70°だけ回ります。',
    en: 'A turn across the 180° heading (key 2 → 3): the Euler angle runs from 130° to −160°, a 290° spin, while slerp turns the short 70°.',
  },
  'preset.gimbal-lock.title': { ja: 'ジンバルロック', en: 'Gimbal lock' },
  'preset.gimbal-lock.point': {
    ja: 'インメルマンターン。宙返りで機首が真上 (ピッチ90°、キー3) を過ぎると、オイラー角はヨーとロールを180°反転させるしかなく、機体が機首の軸回りにねじれます。球面線形補間はそのまま回ります。',
    en: 'An Immelmann turn: past the vertical (pitch 90°, key 3) Euler angles can go on only by flipping yaw and roll by 180°, so the plane twists about its nose; slerp just keeps pitching.',
  },
  'preset.negated-quaternion.title': { ja: 'q と −q は同じ回転', en: 'q and −q are the same rotation' },
  'preset.negated-quaternion.point': {
    ja: 'キー3の四元数は符号を反転して保存しています (w < 0)。球面線形補間は内積が負なら −q に替えて短い弧を選ぶので、動きは +q のときとまったく同じです。黄色は符号チェックなしの補間で、キー2→3と3→4で遠回りします。',
    en: 'Key 3 stores its quaternion negated (w < 0). Slerp takes −q when the dot product is negative, the shorter arc, so the motion is exactly the same as with +q. Yellow: slerp without the sign check, which goes the long way from key 2 to 3 and from 3 to 4.',
  },

  'unsupported.title': { ja: 'このブラウザでは動作しません', en: 'This browser cannot run Keyframe Studio' },
  'unsupported.webgl2': { ja: 'WebGL 2 が使えません (3D表示に必要です)。', en: 'WebGL 2 is not available (needed for the 3D view).' },
  'unsupported.wasm': { ja: 'WebAssembly が使えません (補間の計算に必要です)。', en: 'WebAssembly is not available (needed for the interpolation).' },
  'unsupported.hint': {
    ja: '最新の Chrome・Edge・Firefox・Safari で開き、ハードウェアアクセラレーションを有効にしてください。',
    en: 'Open this page in a current Chrome, Edge, Firefox or Safari with hardware acceleration turned on.',
  },
  'crowd.readout': {
    ja: '{count} 体 · サンプリング {sampling} ms/フレーム ({path}) · フレーム {frame} ms',
    en: '{count} instances · sampling {sampling} ms/frame ({path}) · frame {frame} ms',
  },
  'crowd.caption': { ja: '{count} 本の矢印がそれぞれ自分のトラックを動き、WASM の一括サンプリング1回で毎フレームの姿勢が決まります', en: '{count} arrows, each on its own track, posed by one WASM batch call a frame' },
  'crowd.back': { ja: '← エディタに戻る', en: '← Back to the editor' },
  'crowd.invalid': { ja: '?crowd= には 1〜100000 の整数を指定してください。', en: '?crowd= takes a whole number from 1 to 100000.' },
  'unsupported.startTitle': { ja: 'キーフレームスタジオを起動できませんでした', en: 'Keyframe Studio could not start' },
  'unsupported.reload': { ja: 'ページを再読み込みしてください。続く場合は .wasm ファイルが配信されているか確認してください。', en: 'Please reload the page. If this persists, check that the .wasm files are being served.' },
  'unsupported.startFailed': { ja: '起動中にエラーが発生しました: {detail}', en: 'An error stopped the start: {detail}' },
  'unsupported.coreFailed': { ja: '補間コア (WebAssembly) を読み込めませんでした: {detail}', en: 'The interpolation core (WebAssembly) could not be loaded: {detail}' },

  // Sharing, files, autosave, undo and the embedded player.
  'tool.undo': { ja: '元に戻す', en: 'Undo' },
  'tool.redo': { ja: 'やり直す', en: 'Redo' },
  'tool.save': { ja: 'ファイルに保存 (.json)', en: 'Save to a file (.json)' },
  'tool.open': { ja: 'ファイルを開く (.json)', en: 'Open a file (.json)' },
  'tool.share': { ja: '共有', en: 'Share' },
  'tool.embed': { ja: '埋め込み', en: 'Embed' },

  'dialog.close': { ja: '閉じる', en: 'Close' },

  'action.lectureTimes': { ja: 'キーの時刻を 1, 2, …, n 秒にする (サンプルプログラムと同じ)', en: 'Keys at t = 1, 2, …, n s (as in the sample program)' },
  'menu.lectureTimes': { ja: 'キーの時刻を 1, 2, …, n に', en: 'Keys at t = 1, 2, …, n' },
  'notice.lectureTimes': { ja: '{n} 個のキーの時刻を 1, 2, …, {n} 秒にしました (元に戻す: Ctrl+Z)。', en: 'The {n} keys are now at t = 1, 2, …, {n} s (Ctrl+Z undoes it).' },
  'action.toggleKeyFields': { ja: '選択したキーの数値 (時刻・位置・向き) の入力欄', en: 'Number fields for the selected key (time, position, rotation)' },
  'menu.keyFields': { ja: 'キーの数値を入力…', en: 'Type a key’s numbers…' },
  'action.exportCpp': { ja: 'C++ プログラム用にキーを書き出す', en: 'Keys for the C++ program' },
  'menu.exportCpp': { ja: 'C++ プログラム用のキー…', en: 'Keys for the C++ program…' },
  'menu.homework': { ja: 'レポート課題', en: 'Report' },

  'keyFields.title': { ja: 'キー {n} の数値', en: 'Key {n}' },
  'keyFields.titleNone': { ja: 'キーの数値', en: 'Key numbers' },
  'keyFields.none': { ja: 'キーを選んでください ([ と ] で選択)。', en: 'Select a key ([ and ] select one).' },
  'keyFields.time': { ja: '時刻 (秒)', en: 'Time (s)' },
  'keyFields.position': { ja: '位置', en: 'Position' },
  'keyFields.euler': { ja: 'オイラー角 ({order}, 度)', en: 'Euler ({order}, °)' },
  'keyFields.quaternion': { ja: '四元数', en: 'Quaternion' },
  'keyFields.name.time': { ja: '時刻', en: 'Time' },
  'keyFields.name.position': { ja: '位置 {axis}', en: 'Position {axis}' },
  'keyFields.name.euler': { ja: 'オイラー角 {axis}', en: 'Euler angle {axis}' },
  'keyFields.name.quaternion': { ja: '四元数 {axis}', en: 'Quaternion {axis}' },
  'keyTools.loadFailed': { ja: 'この機能を読み込めませんでした ({detail})。もう一度お試しください。', en: 'This tool could not be loaded ({detail}). Please try again.' },
  'keyFields.hint': { ja: 'Enter で確定、Esc で取り消し。四元数は入力した成分を保ち、長さ 1 に正規化します。', en: 'Enter applies, Esc goes back. A quaternion keeps the typed component and is normalized to length 1.' },

  'cpp.title': { ja: 'C++ プログラム用のキー', en: 'Keys for the C++ program' },
  'cpp.intro': {
    ja: 'サンプルプログラム (keyframe_sample.cpp) に貼り付けると、いまのキーで UpdateModelMat() を試せます。書き出した結果のファイルをこのアプリで開くと答え合わせができます。',
    en: 'Paste these into the sample program (keyframe_sample.cpp) to run your UpdateModelMat() on these keys; open the file it writes in this app to check it.',
  },
  'cpp.keys': { ja: '1. キーフレームを設定する関数 (vector<Keyframe> keyframes に追加)', en: '1. A function that fills vector<Keyframe> keyframes' },
  'cpp.plain': { ja: '同じキーをテキストで (1行に 時刻 x y z qx qy qz qw)', en: 'The same keys as text (one line time x y z qx qy qz qw each)' },
  'cpp.output': { ja: '2. UpdateModelMat() の結果をファイルに書き出す関数 (1行に t m0 … m15)', en: '2. A function that writes UpdateModelMat()’s results to a file (one line t m0 … m15 each)' },
  'cpp.step': { ja: '時間の刻み Δ (秒)', en: 'Time step Δ (s)' },
  'cpp.lines': { ja: '{n} 行 (最初のキーの時刻 {first} 秒から最後の {last} 秒まで)', en: '{n} lines (from the first key’s time, {first} s, to the last, {last} s)' },
  'cpp.step.notANumber': { ja: 'Δ には数値を入力してください。', en: 'Δ must be a number.' },
  'cpp.step.tooSmall': { ja: 'Δ は {min} 秒以上にしてください。', en: 'Δ must be at least {min} s.' },
  'cpp.step.tooManySamples': { ja: '{max} 行を超えます。Δ を大きくしてください。', en: 'That is more than {max} lines: take a larger Δ.' },
  'copy.button': { ja: 'コピー', en: 'Copy' },
  'copy.copied': { ja: 'クリップボードにコピーしました。', en: 'Copied to the clipboard.' },
  'copy.manual': { ja: '選択しました。Ctrl+C (Macは⌘C) でコピーしてください。', en: 'Selected: press Ctrl+C (⌘C on a Mac) to copy.' },

  // The report tools: the UpdateModelMat inspector and the check of a program's output.
  'action.toggleInspector': { ja: 'UpdateModelMat の計算を見る (区間・s・重み・q・mat[16])', en: 'See what UpdateModelMat computes (segment, s, weights, q, mat[16])' },
  'action.toggleHomework': { ja: 'レポートの確認: プログラムの出力を開いて正しい動きと比べる', en: 'Check your report: open your program’s output and compare it with the right motion' },
  'menu.inspector': { ja: 'UpdateModelMat の計算 (U)', en: 'Inside UpdateModelMat (U)' },
  'menu.checkOutput': { ja: 'レポートの確認 (Y)', en: 'Check your report (Y)' },
  'homework.loadFailed': { ja: 'レポート課題の画面を読み込めませんでした ({detail})。接続を確かめて、もう一度開いてください。', en: 'The report tools could not be loaded ({detail}). Check the connection and open them again.' },
  'inspector.title': { ja: 'UpdateModelMat の計算', en: 'Inside UpdateModelMat' },
  'inspector.close': { ja: '閉じる (U)', en: 'Close (U)' },
  'inspector.oneKey': { ja: 'キーが1つだけ: その位置・向きのまま', en: 'One key only: its pose, still' },
  'inspector.before': { ja: '最初のキーより前: 最初のキーの位置・向きのまま (s = 0)', en: 'Before the first key: its pose is held (s = 0)' },
  'inspector.after': { ja: '最後のキーより後: 最後のキーの位置・向きのまま (s = 1)', en: 'After the last key: its pose is held (s = 1)' },
  'inspector.keys': { ja: 'キー{a} → キー{b}', en: 'key {a} → key {b}' },
  'inspector.segment': { ja: '区間とローカル時刻', en: 'Segment and local time' },
  'inspector.position': { ja: '位置', en: 'Position' },
  'inspector.orientation': { ja: '向き', en: 'Orientation' },
  'inspector.negated': { ja: '< 0 なので −q1 を使う (短い方の弧)', en: '< 0: −q1 is used (the shorter arc)' },
  'inspector.copyLabel': { ja: 'C の配列として書いた mat[16]', en: 'mat[16] written as a C array' },
  'inspector.mat': { ja: 'mat[16] (列優先: glMultMatrixf に渡す並び)', en: 'mat[16] (column-major, as glMultMatrixf takes it)' },
  'inspector.step': { ja: '間隔 Δ (秒)', en: 'Step Δ (s)' },
  'inspector.csv': { ja: '参照値を CSV に保存', en: 'Save reference samples (CSV)' },
  'inspector.step.notPositive': { ja: '間隔 Δ には正の数を入れてください (「{value}」)。', en: 'The step Δ must be a positive number (“{value}”).' },
  'inspector.step.tooManyRows': { ja: '間隔 Δ = {value} 秒では行が多すぎます (20万行まで)。Δ を大きくしてください。', en: 'A step Δ of {value} s gives too many rows (at most 200,000): choose a larger Δ.' },
  'homework.title': { ja: 'レポートの確認', en: 'Check your report' },
  'homework.close': { ja: '閉じる (Y)', en: 'Close (Y)' },
  'homework.intro': {
    ja: 'プログラムの出力 (1行に t m0 … m15) を開くと、今のキーと補間方法による正しい動きと比べて、ずれる場所と考えられる原因を示します。ファイルは画面のどこにドロップしても開けます。',
    en: 'Open your program’s output (one line t m0 … m15 per sample): it is compared with the right motion for the current keys and methods, and where it goes wrong and the likely reasons are shown. You can also drop the file anywhere on the page.',
  },
  'homework.open': { ja: '出力ファイルを開く…', en: 'Open an output file…' },
  'homework.file': { ja: '{name} ({lines} 行)', en: '{name} ({lines} lines)' },
  'homework.figure.lines': { ja: '読み込んだ行数', en: 'Lines read' },
  'homework.figure.position': { ja: '位置の最大誤差 (シーンの大きさ比)', en: 'Largest position error (of the scene size)' },
  'homework.figure.angle': { ja: '向きの最大誤差 (角度)', en: 'Largest rotation angle error' },
  'homework.figure.first': { ja: '最初にずれる時刻', en: 'First deviation at' },
  'homework.figure.segments': { ja: 'ずれている区間 (seg_no)', en: 'Wrong segments (seg_no)' },
  'homework.figure.none': { ja: 'なし', en: 'none' },
  'homework.tolerance': { ja: '許容範囲: 位置 {position}、向き {angle} (float の計算なら収まります)', en: 'Tolerance: position {position}, angle {angle} (a float program stays within it)' },
  'homework.diagnosisTitle': { ja: '診断 (当てはまるものから順に)', en: 'Diagnosis (best fit first)' },
  'homework.plot.position': { ja: '位置の誤差 (シーンの大きさに対する %、点線は許容範囲)', en: 'Position error (% of the scene size; dashed: the tolerance)' },
  'homework.plot.angle': { ja: '向きの誤差 (度、点線は許容範囲)', en: 'Rotation angle error (degrees; dashed: the tolerance)' },
  'homework.readFailed': { ja: '{name} はプログラムの出力として読めません: {reason}', en: '{name} cannot be read as a program’s output: {reason}' },
  'homework.diagnoseFailed': { ja: '出力を診断できませんでした ({detail})。', en: 'The output could not be diagnosed ({detail}).' },
  'homework.reading': { ja: '出力を読み込んでいます…', en: 'Reading the output…' },
  'homework.diagnosing': { ja: '診断しています…', en: 'Diagnosing…' },
  'homework.diagnosis.match': { ja: '現在の補間方法と一致しています (許容範囲内)。', en: 'It matches the current methods, within the tolerance.' },
  'homework.diagnosis.matrix-transposed': { ja: '行列を行優先で書いています (平行移動が m3, m7, m11 に入っています)。glMultMatrixf は列優先なので、mat[列 × 4 + 行] の順に書いてください。', en: 'The matrix is written row by row (the translation is in m3, m7, m11). glMultMatrixf takes it column by column: write mat[column × 4 + row].' },
  'homework.diagnosis.rotation-inverted': { ja: '回転の部分だけが転置されています (逆向きの回転になります)。平行移動は正しく m12, m13, m14 にあるので、回転行列を mat に書くところの行と列の添字を確かめてください。', en: 'Only the rotation is transposed (it turns the other way); the translation is right, in m12, m13, m14. Check the row and column indices where the rotation matrix goes into mat.' },
  'homework.diagnosis.bezier-slides-basis': { ja: 'Bézier曲線の基底関数がスライドに印刷された (t−1)³, 3(t−1)t² のままです。正しくは (1−s)³, 3(1−s)²s, 3(1−s)s², s³ です (スライドの符号の誤り)。', en: 'The Bézier basis is the one printed on the slides, with (t−1)³ and 3(t−1)t²; it should be (1−s)³, 3(1−s)²s, 3(1−s)s², s³ (a sign error on the slides).' },
  'homework.diagnosis.bezier-segment-time': { ja: 'Bézier曲線の関数に、区間 seg_no のローカル時刻 t を渡しています。連続する4つのキーフレーム (3区間) をまとめた区間の正規化時間 s (bezier_seg_no から求める s) を使ってください。', en: 'The Bézier function is given the local time t of one key interval (seg_no); it needs s over the group of four keys (three intervals), the s computed from bezier_seg_no.' },
  'homework.diagnosis.bspline-slides-basis': { ja: 'B-Spline曲線の X₀ がスライドに印刷された t³/6 + t²/2 + t/2 + 1/6 のままです。正しくは (1−t)³/6 = −t³/6 + t²/2 − t/2 + 1/6 です。', en: 'The B-spline’s X₀ is the one printed on the slides, t³/6 + t²/2 + t/2 + 1/6; it should be (1−t)³/6 = −t³/6 + t²/2 − t/2 + 1/6.' },
  'homework.diagnosis.bspline-index-shift': { ja: 'B-Spline曲線の区間 i に i〜i+3 番目の点を使っています。区間 i の4つの制御点は i−1〜i+2 番目です (添字が1つずれています)。', en: 'B-spline segment i uses points i … i+3; its four control points are i−1 … i+2 (the index is off by one).' },
  'homework.diagnosis.bspline-clamped-ends': { ja: 'B-Spline曲線の両端で端の点をそのまま繰り返しています。範囲の外の制御点は P₋₁ = 2P₀ − P₁、Pₙ = 2Pₙ₋₁ − Pₙ₋₂ としてください。', en: 'At the B-spline’s ends the end point is repeated; the control points outside should be P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂.' },
  'homework.diagnosis.hermite-tangents': { ja: 'Hermite曲線の速度 (接線) が別の方法「{name}」で計算されています。キーフレームでの速度 v0, v1 の計算を、選んでいる接線の方法に合わせてください。', en: 'The Hermite velocities (tangents) are computed another way, “{name}”. Make the velocities at the keys, v0 and v1, follow the chosen tangents.' },
  'homework.diagnosis.slerp-long-arc': { ja: '球面線形補間で内積の符号を確かめていないため、遠回りに回転しています。q0・q1 < 0 のときは q1 の代わりに −q1 を使ってください。', en: 'The slerp does not check the sign of the dot product, so it turns the long way round; when q0·q1 < 0, use −q1 instead of q1.' },
  'homework.diagnosis.slerp-nlerp': { ja: '四元数を線形補間して正規化しています (nlerp)。球面線形補間では θ = acos(q0・q1) として sin((1−s)θ)/sinθ と sin(sθ)/sinθ を重みにします。', en: 'The quaternions are interpolated linearly and normalized (nlerp); slerp weighs them by sin((1−s)θ)/sin θ and sin(sθ)/sin θ, with θ = acos(q0·q1).' },
  'homework.diagnosis.euler-order': { ja: 'オイラー角の回転の順序が {name} になっています。回転行列からオイラー角を求める式と、オイラー角から回転行列を作る順序を、選んでいる順序に合わせてください。', en: 'The Euler angles are taken and applied in the order {name}. Make both the angles from the rotation matrix and the matrix from the angles follow the chosen order.' },
  'homework.diagnosis.position-method': { ja: '位置が別の補間方法「{name}」で計算されています。pos_method による分岐を確かめてください。', en: 'The position is computed with another method, “{name}”. Check the branch on pos_method.' },
  'homework.diagnosis.orientation-method': { ja: '向きが別の補間方法「{name}」で計算されています。ori_method による分岐を確かめてください。', en: 'The orientation is computed with another method, “{name}”. Check the branch on ori_method.' },
  'homework.diagnosis.unknown': { ja: 'どの誤りの例にも当てはまりません。最初にずれる時刻と、ずれている区間 (seg_no) の計算から確かめてください。', en: 'None of the known mistakes fits. Start from the first deviation and the computation of the wrong segments (seg_no).' },
  'homework.parse.empty': { ja: '数値の行がありません (空のファイルか、コメントだけです)。', en: 'There is no line of numbers (the file is empty or holds only comments).' },
  'homework.parse.binary': { ja: '{line} 行目: テキストではありません (バイナリのファイルです)。', en: 'Line {line}: this is not text (a binary file).' },
  'homework.parse.tooManyLines': { ja: '{line} 行目: 行が多すぎます ({detail} 行まで)。Δ を大きくしてください。', en: 'Line {line}: too many lines (at most {detail}). Use a larger Δ.' },
  'homework.parse.columns': { ja: '{line} 行目: 数値が {detail} 個あります。1行に t m0 … m15 の 17 個が必要です。', en: 'Line {line}: {detail} numbers; a line needs 17: t m0 … m15.' },
  'homework.parse.notANumber': { ja: '{line} 行目: 「{detail}」は数値ではありません。', en: 'Line {line}: “{detail}” is not a number.' },
  'homework.parse.notFinite': { ja: '{line} 行目: 「{detail}」は有限の数ではありません (NaN や inf)。その時刻の計算を確かめてください。', en: 'Line {line}: “{detail}” is not a finite number (NaN or inf); check the computation at that time.' },
  'homework.parse.timesNotIncreasing': { ja: '{line} 行目: 時刻 {detail} が前の行の時刻より後ではありません。時刻は行ごとに増えていく必要があります。', en: 'Line {line}: the time {detail} is not after the previous line’s; the times must increase line by line.' },
  'homework.parse.tooLarge': { ja: 'ファイルが大きすぎます (6400万文字まで)。', en: 'The file is too large (at most 64 million characters).' },
  'share.title': { ja: 'リンクで共有', en: 'Share a link' },
  'share.intro': {
    ja: 'このリンクを開くと、今のアニメーション (キー・補間方法・表示・視点) がそのまま表示されます。アップロードはしません: 文書全体がリンクに入っています。',
    en: 'This link opens the animation exactly as it is now (keys, methods, view and camera). Nothing is uploaded: the whole document is in the link.',
  },
  'share.length': { ja: 'リンクの長さ: {n} 文字', en: 'Link length: {n} characters' },
  'share.long': { ja: '長いリンクはメールやチャットで途切れることがあります。その場合は .json ファイルで渡してください。', en: 'Some mail and chat programs cut long links; a .json file travels better.' },
  'share.modelLeftOut': { ja: '読み込んだOBJモデルはリンクに入りません (組み込みモデルのみ)。受け取った人には飛行機が表示されます。', en: 'Your OBJ model is not in the link (only built-in models are); the receiver sees the airplane.' },
  'embed.title': { ja: 'Webページに埋め込む', en: 'Embed on a web page' },
  'embed.intro': {
    ja: 'このHTMLを授業のWebページに貼り付けてください。再生・一時停止・タイムラインで見るだけのプレーヤーになります (編集はできません)。',
    en: 'Paste this HTML into the course web page: a player with play, pause and the timeline (nothing can be edited there).',
  },
  'embed.width': { ja: '幅', en: 'Width' },
  'embed.height': { ja: '高さ', en: 'Height' },
  'embed.menu': { ja: '閲覧者が補間方法を切り替えられる', en: 'Let viewers switch the interpolation methods' },
  'embed.times': { ja: 'キーに時刻も表示する', en: 'Label the keys with their times' },
  'embed.badge': { ja: '補間方法の表示 (バッジ)', en: 'Show the method badge' },
  'embed.frameTitle': { ja: 'キーフレームアニメーション (Keyframe Studio)', en: 'Keyframe animation (Keyframe Studio)' },
  'embed.openEditor': { ja: 'エディタで開く ↗', en: 'Open in the editor ↗' },
  'embed.refused': { ja: 'このアニメーションを読み込めませんでした: {reason}', en: 'This animation could not be loaded: {reason}.' },
  'embed.missing': { ja: 'アニメーションが指定されていません (リンクに文書がありません)。', en: 'No animation was given to this player (its link holds no document).' },
  'update.ready': { ja: '新しいバージョンがあります。再読み込みすると切り替わります。', en: 'A new version of Keyframe Studio is ready. Reload to use it.' },
  'update.reload': { ja: '再読み込み', en: 'Reload' },
  'update.later': { ja: 'あとで', en: 'Later' },
  'update.label': { ja: '更新のお知らせ', en: 'Update' },

  'banner.shared': { ja: '共有リンクの文書を表示中 — あなたの作業は保存されています', en: 'Showing a shared document — your own work is kept' },
  'banner.back': { ja: '自分の作業に戻る', en: 'Back to my work' },
  'back.done': { ja: '自分の作業に戻りました。共有された文書は次にリンクを開くまで残ります。', en: 'Back to your own work. The shared document stays until you open another link.' },
  'back.failed': { ja: '自分の作業を読み込めませんでした: {reason}', en: 'Your own work could not be read: {reason}.' },
  'back.missing': { ja: 'このブラウザにはあなたの作業が保存されていません。', en: 'No work of yours is saved in this browser.' },
  'link.opened': { ja: '共有された文書を開きました。あなたの作業は上書きされていません (「自分の作業に戻る」)。', en: 'Opened a shared document. Your own work was not overwritten: “Back to my work” returns to it.' },
  'link.openedFirst': { ja: '共有された文書を開きました。', en: 'Opened a shared document.' },
  'link.refusedKept': { ja: '共有リンクを開けませんでした: {reason} 保存されていたあなたの作業を表示しています。', en: 'The shared link could not be opened: {reason}. Your saved work is shown instead.' },
  'link.refusedDefault': { ja: '共有リンクを開けませんでした: {reason} 既定のシーンを表示しています。', en: 'The shared link could not be opened: {reason}. The default scene is shown instead.' },
  'file.opened': { ja: '「{name}」を開きました (元に戻す: Ctrl+Z)。', en: 'Opened “{name}” (Ctrl+Z undoes it).' },
  'file.saved': { ja: '「{name}」としてダウンロードしました。', en: 'Downloaded as “{name}”.' },
  'file.refused': { ja: '「{name}」を開けませんでした: {reason} シーンは変更していません。', en: '“{name}” could not be opened: {reason}. The scene was not changed.' },
  'tool.exportGltf': { ja: 'glTF書き出し', en: 'Export glTF' },
  'menu.exportGltf': { ja: 'glTF (.glb / .gltf) に書き出す…', en: 'Export glTF (.glb / .gltf)…' },
  'export.title': { ja: 'glTFに書き出す', en: 'Export glTF' },
  'export.intro': { ja: '表示中のモデルとアニメーションを glTF 2.0 にします (Blender、three.js など)。', en: 'The shown model and its animation as glTF 2.0 (for Blender, three.js…).' },
  'export.position': { ja: '位置', en: 'Position' },
  'export.orientation': { ja: '姿勢', en: 'Orientation' },
  'export.exact': { ja: '{what} ({method}): 補間そのまま — glTF の {interpolation}、キー {keys} 個', en: '{what} ({method}): exact — glTF {interpolation}, {keys} keys' },
  'export.halfTurns': { ja: ' (180°近い回転の中間に {n} 個追加)', en: ' ({n} added halfway through turns of nearly 180°)' },
  'export.resampled': { ja: '{what} ({method}): 再サンプリング (glTFにオイラー角はありません) — {interpolation}、キー {keys} 個 (追加 {inserted} 個)、最大角度誤差 {error}°', en: '{what} ({method}): resampled (glTF has no Euler angles) — {interpolation}, {keys} keys ({inserted} added), largest angle error {error}°' },
  'export.shifted': { ja: 'glTF の時刻は 0 から始まるため、すべての時刻を {shift} 秒ずらしました。', en: 'glTF times start at 0: every time is shifted by {shift} s.' },
  'export.floats': { ja: '「そのまま」はファイルの32ビット浮動小数点の精度での一致です。', en: '“Exact” holds to the file’s 32-bit floating-point precision.' },
  'export.format': { ja: 'ファイル形式', en: 'File format' },
  'export.glb': { ja: '.glb (バイナリ1ファイル)', en: '.glb (one binary file)' },
  'export.gltf': { ja: '.gltf (テキスト、データ埋め込み)', en: '.gltf (text, data embedded)' },
  'export.download': { ja: 'ダウンロード', en: 'Download' },
  'export.timesCollide': { ja: '{time} 秒付近のキーが近すぎて、glTF の32ビットの時刻では区別できません。キーの間隔を広げてください。', en: 'Keys near {time} s are too close together for glTF’s 32-bit times; move them further apart.' },
  'export.failed': { ja: 'glTFファイルを書き出せませんでした ({detail})。', en: 'The glTF file could not be written ({detail}).' },
  'export.loadFailed': { ja: 'glTF書き出し機能を読み込めませんでした ({detail})。', en: 'The glTF export could not be loaded ({detail}).' },
  'model.gltfBroken': { ja: '「{name}」をglTFとして読めませんでした ({detail})。モデルは変更していません。', en: '“{name}” could not be read as glTF ({detail}). The model was not changed.' },
  'model.gltfExternal': { ja: '「{name}」は別ファイル「{uri}」を参照しています。.glb かデータ埋め込みの .gltf にしてください。モデルは変更していません。', en: '“{name}” refers to another file, “{uri}”: use a .glb or a .gltf with its data embedded. The model was not changed.' },
  'model.gltfExtension': { ja: '「{name}」は未対応の拡張 {extension} を使っています (Draco・KTX2・meshopt の圧縮は未対応)。モデルは変更していません。', en: '“{name}” uses {extension}, which is not supported (nor is Draco, KTX2 or meshopt compression). The model was not changed.' },
  'model.gltfAnimated': { ja: '「{name}」にはアニメーションがあります。キーフレームにするには、メニューの「glTFからモーションを開く…」を使ってください。', en: '“{name}” holds an animation too: the menu’s “Open motion from glTF…” turns it into keys.' },
  'storage.full': { ja: 'ブラウザの保存領域がいっぱいで、最新の変更を自動保存できません。ファイルに保存 (Ctrl+S) してください。', en: 'The browser storage is full: your latest changes are not autosaved. Save them to a file (Ctrl+S).' },
  'storage.unavailable': { ja: 'このブラウザでは作業を自動保存できません (プライベートモードやサイトデータのブロック)。ファイルに保存 (Ctrl+S) してください。', en: 'This browser does not let Keyframe Studio autosave (private mode or blocked site data). Save your work to a file (Ctrl+S).' },
  'storage.damaged': { ja: '自動保存された{slot}を読めませんでした: {reason} 元のデータは「{key}」に残してあります。', en: 'Your autosaved {slot} could not be read: {reason}. Its data was kept under “{key}”.' },
  'slot.mine': { ja: 'あなたの作業', en: 'work' },
  'slot.link': { ja: '共有文書のコピー', en: 'copy of the shared document' },
  'model.unknownBuiltin': { ja: '文書の組み込みモデル「{name}」はこのバージョンにないため、今のモデルのままにします。', en: 'The document names a built-in model “{name}” that this version does not have; the current model is kept.' },
  'refusal.unsavable': { ja: 'この変更をすると保存できない文書になります ({reason})。変更していません。', en: 'This change would make a document that cannot be saved ({reason}). It was not made.' },
  'note.rotationNormalized': { ja: 'キー {keys} の向き (四元数) の長さが1でなかったため正規化しました。', en: 'The rotation of key {keys} was not of unit length and was normalized.' },

  'reason.at': { ja: '{path}: {reason}', en: '{path}: {reason}' },
  'reason.notADocument': { ja: 'キーフレームスタジオの文書ではありません。', en: 'it is not a Keyframe Studio document' },
  'reason.newerVersion': {
    ja: '新しいバージョンのキーフレームスタジオで作られた文書です (形式 {version}、このバージョンは {supported} まで)。最新版で開いてください。',
    en: 'it was made by a newer version of Keyframe Studio (format {version}; this version reads up to {supported}). Please open it with the current version',
  },
  'reason.missingField': { ja: '「{field}」がありません。', en: '“{field}” is missing' },
  'reason.badField': { ja: '{expected}である必要があります。', en: 'expected {expected}' },
  'reason.badNumber': { ja: '有限の数値ではありません。', en: 'not a finite number' },
  'reason.outOfRange': { ja: '{min}〜{max} の範囲外です。', en: 'outside {min} … {max}' },
  'reason.noKeys': { ja: 'キーが1つもありません。', en: 'the track has no keys' },
  'reason.tooManyKeys': { ja: 'キーが {count} 個あり、上限の {max} 個を超えています。', en: '{count} keys, more than the {max} allowed' },
  'reason.timesNotIncreasing': { ja: 'キー{key}の時刻はキー{previous}より後にしてください。', en: 'key {key}’s time must be after key {previous}’s' },
  'share.linkLabel': { ja: '共有リンク', en: 'Link to this animation' },
  'reason.keysTooClose': { ja: 'キー{key}の時刻はキー{previous}より {gap} 秒以上後にしてください。', en: 'key {key}’s time must be at least {gap} s after key {previous}’s' },
  'reason.unknownMethod': { ja: '未知の{field}の方法「{value}」です。', en: 'unknown {field} method “{value}”' },
  'reason.zeroRotation': { ja: '向きの四元数の長さが0です。', en: 'the rotation quaternion has zero length' },
  'reason.cameraAtTarget': { ja: 'カメラが注視点と同じ位置にあります。', en: 'the camera is at the point it looks at' },
  'reason.badFile': { ja: 'JSONのテキストではありません。', en: 'it is not JSON text' },
  'reason.rotationNormalized': { ja: 'キー{key}の向きの長さが1でなかったため正規化しました。', en: 'key {key}’s rotation was not of unit length and was normalized' },
  'reason.badLink.base64': { ja: 'リンクが途中で切れているか、使えない文字が入っています (最後まで正しくコピーしましたか)。', en: 'the link is cut off or holds characters a link cannot have (was it copied completely?)' },
  'reason.badLink.deflate': { ja: 'リンクが途中で切れているか壊れています (最後までコピーしましたか)。', en: 'the link is cut off or damaged (was it copied completely?)' },
  'reason.badLink.checksum': { ja: 'リンクのチェックサムが合いません (リンクが書き換えられています)。', en: 'the link’s checksum does not match (the link was altered)' },
  'reason.badLink.text': { ja: 'リンクの中身がテキストではありません。', en: 'the link does not hold text' },
  'reason.badLink.json': { ja: 'リンクの中身がJSONではありません。', en: 'the link does not hold JSON' },
  'reason.tooLong.hashLength': { ja: 'リンクが長すぎます ({max} 文字まで)。', en: 'the link is too long (at most {max} characters)' },
  'embed.snippetLabel': { ja: '授業ページに貼り付けるHTML', en: 'HTML to paste into the course page' },
  'reason.tooLong.documentBytes': { ja: 'リンクの文書が大きすぎます (展開後 {max} バイトまで)。', en: 'the link’s document is too large (at most {max} bytes unpacked)' },
  'reason.tooLong.fileLength': { ja: 'ファイルが大きすぎます ({max} 文字まで)。', en: 'the file is too large (at most {max} characters)' },
  'expected.object': { ja: 'オブジェクト { … }', en: 'an object { … }' },
  'expected.array': { ja: '配列 [ … ]', en: 'an array [ … ]' },
  'expected.threeNumbers': { ja: '3つの数値', en: 'three numbers' },
  'expected.fourNumbers': { ja: '4つの数値', en: 'four numbers' },
  'expected.boolean': { ja: 'true か false', en: 'true or false' },
  'expected.builtin': { ja: '"builtin"', en: '"builtin"' },
  'expected.modelName': { ja: '英数字・-・_ の名前', en: 'a name of letters, digits, - and _' },
} as const satisfies Record<string, Record<Language, string>>;

export type Language = 'ja' | 'en';
export const LANGUAGES: readonly Language[] = ['ja', 'en'];
/** Each language's name in itself (for the language menu). */
export const LANGUAGE_NAMES: Readonly<Record<Language, string>> = { ja: '日本語', en: 'English' };
export type StringId = keyof typeof STRINGS;
export type StringParams = Readonly<Record<string, string | number>>;

type Table = Partial<Record<StringId, Readonly<Record<Language, string>>>>;
/** Words a page's chunk brings: a build moves the groups only the editor shows out of STRINGS into the chunks that show them (scripts/chunkStrings.ts). */
const ADDED: Table = {};

/** Adds the words of a chunk (the build's `virtual:strings/…`). */
export function addStrings(table: Table): void {
  Object.assign(ADDED, table);
}

/** The string `id` in `language`, with {placeholders} filled from `params`. */
export function translate(language: Language, id: StringId, params?: StringParams): string {
  const entry = (STRINGS as Table)[id] ?? ADDED[id];
  if (!entry) throw new Error(`No words for "${id}" on this page`);
  const template: string = entry[language];
  return params ? template.replace(/\{(\w+)\}/g, (m, name: string) => (name in params ? String(params[name]) : m)) : template;
}

/** Whether `id` names a string (for ids built at run time, e.g. from an error code). */
export function isStringId(id: string): id is StringId {
  return Object.hasOwn(STRINGS, id) || Object.hasOwn(ADDED, id);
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
