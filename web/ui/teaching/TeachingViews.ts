import 'virtual:strings/teaching'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import { Vector3, type Object3D } from 'three';
import type { TeachingSnapshot } from '../../app/hookSnapshots';
import type { Core } from '../../core/Core';
import { ReferenceTrack } from '../../core/ReferenceTrack';
import { ORIENTATION_METHODS, POSITION_METHODS, resolvedMethods, type OrientationMethod, type PositionMethod, type Track } from '../../core/types';
import { BesidePath } from '../../scene/BesidePath';
import { CompareGhosts } from '../../scene/CompareGhosts';
import { CompareTrajectories } from '../../scene/CompareTrajectories';
import { ConstructionLabels } from '../../scene/ConstructionLabels';
import { ConstructionOverlay } from '../../scene/ConstructionOverlay';
import { MethodTracks, shownMethods } from '../../scene/MethodTracks';
import type { StudioScene } from '../../scene/StudioScene';
import { ScreenTags } from '../../scene/ScreenTags';
import { TeachingLabelBoxes } from '../../scene/TeachingLabelBoxes';
import type { DocumentStore } from '../../state/document/DocumentStore';
import { presetById, PRESETS, type Preset, type PresetId } from '../../state/presets';
import type { TeachState, TeachFields } from '../../state/TeachState';
import { BasisPlot } from './BasisPlot';
import { ComparePanel } from './ComparePanel';
import { button, element } from '../dom';
import { MethodExplainer } from './MethodExplainer';
import { MotionPlots } from './MotionPlots';
import { NaiveSlerp } from './NaiveSlerp';
import type { Localizer } from '../strings';
import { NOTE_MORE_CLASS, type PanelDock } from '../PanelDock';
import './teaching.css';

export interface TeachingDeps {
  readonly core: Core;
  readonly store: DocumentStore;
  readonly scene: StudioScene;
  /** Where the panels go (a column beside the 3D view, or a bottom sheet), and the notes' row under the toolbar. */
  readonly dock: PanelDock;
  readonly localizer: Localizer;
  /** The views' switches (kept by whoever loads the views, so a switch made before they are loaded counts). */
  readonly state: TeachState;
  /** Puts the playhead at `time` (a click or drag on a plot). */
  seek(time: number): void;
  /** A preset's document is in the store: frame it, play it, say what it shows. */
  presetOpened(preset: Preset): void;
}

/**
 * The teaching views over the editor, each switched on by the lecturer: compare mode (every method's path and
 * ghost, with a legend), the motion plots, and how the current curve is built (the construction in 3D, the
 * formula and the basis plot). Everything follows the document and the playhead, and is redrawn at most once a
 * frame (so a drag stays cheap); all poses and derivatives come from the WASM core.
 */
export class TeachingViews {
  readonly state: TeachState;
  private readonly tracks: MethodTracks;
  private readonly paths = new CompareTrajectories();
  private readonly beside = new BesidePath();
  private readonly ghosts: CompareGhosts;
  /** The ghosts' name tags on screen, which the key labels are laid out around. */
  private readonly tags = new ScreenTags();
  /** The tags and the construction's values, which the key labels are laid out around. */
  private readonly labelBoxes: TeachingLabelBoxes;
  private readonly construction = new ConstructionOverlay();
  private readonly legend: ComparePanel;
  private readonly plots: MotionPlots;
  private readonly explainPanel = element('aside', 'teach-panel explain-panel');
  private readonly explainHeading = element('h2', 'teach-panel-title');
  private readonly explainLegend = element('p', 'plot-legend');
  /** The open example's title and point, kept on screen (a toast would vanish before the lecturer has read it out). */
  private readonly caption = element('aside', 'preset-caption');
  private readonly captionTitle = element('strong', 'preset-caption-title');
  private readonly captionText = element('span', `preset-caption-text ${NOTE_MORE_CLASS}`);
  /** On a phone's sheet the caption is its title: its words unfold on request (the scene keeps the room). */
  private readonly captionMore = button('preset-caption-more', () => this.unfoldCaption(this.captionMore.getAttribute('aria-expanded') !== 'true'));
  private captioned: PresetId | null = null;
  private readonly explainer: MethodExplainer;
  private readonly basis: BasisPlot;
  private reference: ReferenceTrack | null = null;
  /** Naive slerp beside slerp (the q and −q example), or null. */
  private naive: NaiveSlerp | null = null;
  private shownTrack: Track | null = null;
  private shownFields: TeachFields | null = null;
  private shownTime = NaN;
  /** The compared methods, worked out on each switch (not every frame). */
  private shownPositions: readonly PositionMethod[] = [];
  private shownOrientations: readonly OrientationMethod[] = [];
  private model: Object3D | null = null;
  private readonly pose = new Float64Array(16);
  private readonly right = new Vector3();

  constructor(private readonly deps: TeachingDeps) {
    const { scene, dock, localizer } = deps;
    this.state = deps.state;
    this.tracks = new MethodTracks(deps.core);
    this.ghosts = new CompareGhosts((kind, method) => localizer.t(kind === 'position' ? `position.${method as Track['position']}` : `orientation.${method as Track['orientation']}`));
    scene.stage.scene.add(this.paths.root, this.beside.root, this.ghosts.root, this.construction.root);
    // The key labels give way to the compare tags and the construction's values; the tags rise over the values.
    this.labelBoxes = new TeachingLabelBoxes(this.tags, new ConstructionLabels(this.construction));
    scene.stage.onResize((w, h) => {
      this.paths.setResolution(w, h);
      this.beside.setResolution(w, h);
      this.construction.setResolution(w, h);
    });
    // The orientation line-up spreads along the camera's right; follow the camera before each frame is drawn.
    scene.stage.orbit.addEventListener('change', () => this.followCamera());
    this.followCamera();

    this.legend = new ComparePanel(dock.root, localizer, {
      togglePosition: (m) => this.state.toggleHidden('position', m),
      toggleOrientation: (m) => this.state.toggleHidden('orientation', m),
      close: () => this.state.set({ compare: false }),
    });
    this.plots = new MotionPlots(dock.root, localizer, { seek: deps.seek, close: () => this.state.set({ plots: false }), showAll: () => this.state.set({ shownPlots: null }) });
    const close = button('teach-panel-close', () => this.state.set({ construction: false }));
    close.textContent = '×';
    const header = element('header', 'teach-panel-header');
    header.append(this.explainHeading, close);
    const columns = element('div', 'explain-columns');
    const words = element('div', 'explain-words');
    const figure = element('div', 'explain-figure');
    columns.append(words, figure);
    this.explainPanel.append(header, columns);
    this.explainer = new MethodExplainer(words, localizer);
    this.basis = new BasisPlot(figure, localizer);
    figure.append(this.explainLegend);
    this.explainPanel.hidden = true;
    // The legend is no panel: it stays in view beside whichever is open. Docked in this order: the plots, the construction.
    dock.pin(this.legend.root);
    for (const panel of [this.plots.root, this.explainPanel]) dock.add({ element: panel });
    const closeCaption = button('teach-panel-close', () => this.showCaption(null));
    closeCaption.textContent = '×';
    this.caption.append(this.captionTitle, this.captionMore, this.captionText, closeCaption);
    this.caption.hidden = true;
    // The example's point stands under the method badge.
    dock.info.append(this.caption);
    localizer.bind(() => {
      this.explainHeading.textContent = localizer.t('explain.title');
      close.title = localizer.t('explain.close');
      this.explainLegend.textContent = localizer.t('construction.legend');
      this.ghosts.relabel();
      this.tags.use(this.ghosts.tags); // the key labels keep clear of the tags, measured anew in these words
      scene.markers.setCompanions(this.labelBoxes);
      closeCaption.title = localizer.t('toast.close');
      this.captionMore.textContent = localizer.t('preset.more');
      this.showCaption(this.captioned);
      this.shownFields = null; // redraw the labels that are painted (plot badges, basis chips)
    });
    this.state.subscribe(() => scene.stage.invalidate());
  }

  /** Opens example `id` as one edit (one undoable step), with the teaching views that show its point. */
  openPreset(id: PresetId): void {
    const preset = presetById(id);
    if (!this.deps.store.apply({ type: 'replaceDocument', document: preset.document })) return;
    this.state.set(preset.teach);
    this.showCaption(id);
    this.deps.presetOpened(preset);
  }

  /** Shows example `id`'s title and point under the 3D view (null hides it). */
  private showCaption(id: PresetId | null): void {
    if (id !== this.captioned) this.unfoldCaption(false);
    this.captioned = id;
    this.caption.hidden = id === null;
    if (id === null) return;
    const t = this.deps.localizer.t.bind(this.deps.localizer);
    this.captionTitle.textContent = t(`preset.${id}.title`);
    this.captionText.textContent = t(`preset.${id}.point`);
  }

  /** Shows the caption's words (where they fold: a sheet) and scrolls the notes to them, or folds them. */
  private unfoldCaption(on: boolean): void {
    this.captionMore.setAttribute('aria-expanded', String(on));
    if (on) this.caption.scrollIntoView({ block: 'nearest' });
  }

  /** Brings every view up to the document and the playhead at `time`; call once per frame, before drawing. */
  frame(time: number): void {
    const { scene } = this.deps;
    const doc = this.deps.store.document;
    const fields = this.state.value;
    this.followModel();
    const changed = doc.track !== this.shownTrack || fields !== this.shownFields;
    if (changed) this.rebuild(doc.track, fields);
    // In compare mode the current method's path stands in for the trajectory and its ghost for the object.
    const { position, orientation } = doc.track;
    const pathStandsIn = fields.compare && this.shownPositions.includes(position);
    // Position ghosts are small markers: only an orientation ghost (a copy of the model) can be the object.
    const ghostStandsIn = fields.compare && this.shownOrientations.includes(orientation);
    this.setVisible(scene.trajectory.root, doc.view.showTrajectory && !pathStandsIn);
    this.setVisible(scene.animated.root, !ghostStandsIn);
    if (!changed && time === this.shownTime) return;
    this.shownTime = time;
    this.pose3d(time, fields);
    if (this.plots.visible) this.plots.setTime(time);
    scene.stage.invalidate();
  }

  /** What the views show now (for the test hook). */
  snapshot(): TeachingSnapshot {
    const state = this.construction.current;
    return {
      fields: this.state.value,
      mainTrajectoryVisible: this.deps.scene.trajectory.root.visible,
      animatedObjectVisible: this.deps.scene.animated.root.visible,
      orientationTicksVisible: this.deps.scene.trajectory.triadsVisible,
      trajectories: this.paths.describe(),
      beside: this.beside.describe(),
      ghosts: this.ghosts.describe(),
      plots: { visible: this.plots.visible, ...this.plots.describe() },
      construction: {
        visible: this.construction.root.visible,
        segment: state.segment, s: state.s, u: state.u, weights: Array.from(state.weights.subarray(0, state.count)),
        ...this.construction.describe(),
        basis: this.basis.describe(),
      },
      presets: PRESETS.map((p) => p.id),
      caption: this.captioned,
    };
  }

  /** After an edit or a switch: recompile per method and redraw what depends on the keys. */
  private rebuild(track: Track, fields: TeachFields): void {
    this.shownTrack = track;
    this.shownFields = fields;
    this.shownPositions = shownMethods(POSITION_METHODS, fields.hiddenPositions);
    this.shownOrientations = shownMethods(ORIENTATION_METHODS, fields.hiddenOrientations);
    this.tracks.use(track);
    this.paths.setVisible(fields.compare);
    this.ghosts.setVisible(fields.compare);
    // The triads clash with the compared paths and the construction's lines.
    this.deps.scene.trajectory.setTriadsVisible(!fields.compare && !fields.construction);
    if (fields.compare) {
      this.paths.update(this.tracks, this.shownPositions);
      this.paths.setCurrent(track.position);
    }
    this.legend.setState(fields, track);
    // Shown with the example's views, gone with the last of them.
    const beside = fields.besideTangents;
    this.beside.update(beside !== null && (fields.compare || fields.plots || fields.construction) ? this.tracks.hermite(beside) : null);
    this.plots.setVisible(fields.plots);
    this.naive = fields.naiveSlerp ? new NaiveSlerp(track) : null;
    if (fields.plots) this.plots.update(this.tracks, fields, this.naive);
    this.construction.setVisible(fields.construction);
    this.explainPanel.hidden = !fields.construction;
    this.reference = fields.construction ? new ReferenceTrack(track) : null;
    if (fields.construction) {
      this.explainer.update(resolvedMethods(track));
    }
  }

  /** The ghosts and the construction at `time`. */
  private pose3d(time: number, fields: TeachFields): void {
    if (fields.compare) {
      this.ghosts.update(time, this.tracks, this.shownPositions, this.shownOrientations, this.naive);
    }
    if (this.reference) {
      const p = this.tracks.currentCompiled.sample(time, this.pose);
      this.construction.update(this.reference, time, p.subarray(12, 15));
      this.basis.update(this.reference.track.position, this.construction.current, this.reference.keyCount);
      this.explainer.showKeys(this.reference, this.construction.current.segment);
    }
  }

  /** Copies a new model (a file was loaded, or the airplane came back) into the ghosts. */
  private followModel(): void {
    const model = this.deps.scene.animated.root.children[0] ?? null;
    if (model === this.model || !model) return;
    this.model = model;
    this.ghosts.setModel(model);
    this.shownTime = NaN;
  }

  /**
   * Lines the orientation ghosts up along the camera's right. Runs inside the orbit's update, just before the
   * frame is drawn, so the line-up never lags the camera (the camera's matrix is not updated yet: use its quaternion).
   */
  private followCamera(): void {
    this.right.set(1, 0, 0).applyQuaternion(this.deps.scene.stage.camera.quaternion);
    this.ghosts.setRight(this.right.x, this.right.y, this.right.z);
    const fields = this.state.value;
    if (fields.compare && Number.isFinite(this.shownTime) && this.shownFields) this.pose3d(this.shownTime, fields);
  }

  private setVisible(object: Object3D, visible: boolean): void {
    if (object.visible === visible) return;
    object.visible = visible;
    this.deps.scene.stage.invalidate();
  }
}
