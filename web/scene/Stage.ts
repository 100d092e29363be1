import {
  ACESFilmicToneMapping, Color, DirectionalLight, Fog, GridHelper, HemisphereLight, Mesh, MeshStandardMaterial,
  PCFShadowMap, PerspectiveCamera, PlaneGeometry, Scene, SRGBColorSpace, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { stagePixelRatio, takeStageCanvas } from './stageCanvas';

/** Half the side of the ground square (world units). */
export const GROUND_HALF_SIZE = 20;
const BACKGROUND = 0x161a21;
/** The look of the room around the keys, for a dark room (projector) or a lit one. */
const LOOKS = {
  dark: { background: BACKGROUND, ground: 0x262c36, grid: [0x5a6a80, 0x394250] },
  light: { background: 0xe9edf3, ground: 0xd5dbe4, grid: [0x8793a5, 0xb3bcc9] },
} as const;
/** A free area narrower than this (width / height) keeps this one's width in view instead of its height (portrait screens, a docked column). */
const WIDEST_KEPT_ASPECT = 1.6;

/** A rectangle in CSS pixels from the canvas's top left. */
export interface ScreenArea {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The scene, camera, lights, ground with grid and shadows, orbit controls and the label layer; fills its container. */
export class Stage {
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(42, 1, 0.1, 200);
  readonly renderer: WebGLRenderer;
  readonly labels = new CSS2DRenderer();
  readonly orbit: OrbitControls;
  readonly ground: Mesh;
  private grid: GridHelper | null = null;
  /** Listeners for a new canvas size (CSS pixels). */
  private readonly resizeListeners: ((width: number, height: number) => void)[] = [];
  /** Listeners called before each drawn frame. */
  private readonly drawListeners: (() => void)[] = [];
  /** Listeners for a new free area (after the projection follows it). */
  private readonly freeAreaListeners: (() => void)[] = [];
  /** True while the camera frames the keys for the app (frame-all, the start): a new free area frames them again. Moving the camera or placing it from a document ends it. */
  framing = false;
  /** True while the app itself moves the camera (framing the keys): no change of the user's to save. */
  cameraByApp = false;
  /** The part of the canvas no panel covers, where the view is centred and framed; null: the whole canvas. */
  private free: ScreenArea | null = null;
  private readonly projected = new Vector3();
  /** Whether something visible changed since the last frame (drawing only then saves a laptop's battery). */
  private dirty = true;

  constructor(private readonly container: HTMLElement) {
    this.renderer = new WebGLRenderer({ canvas: takeStageCanvas(), antialias: true });
    this.renderer.setPixelRatio(stagePixelRatio());
    this.renderer.outputColorSpace = SRGBColorSpace;
    this.renderer.toneMapping = ACESFilmicToneMapping;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = PCFShadowMap;
    this.renderer.domElement.className = 'stage-canvas';
    container.append(this.renderer.domElement);

    this.labels.domElement.className = 'stage-labels';
    container.append(this.labels.domElement);

    this.scene.background = new Color(BACKGROUND);
    this.scene.fog = new Fog(BACKGROUND, 30, 70);
    this.camera.position.set(7.4, 7.2, 13.6);

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.target.set(1.2, 1.9, 0.6); // a little right of the keys: the settings panel covers the right edge
    this.orbit.enableDamping = true;
    this.orbit.maxPolarAngle = Math.PI * 0.495; // stay above the floor
    this.orbit.minDistance = 2;
    this.orbit.maxDistance = 60;
    this.orbit.update();
    this.orbit.addEventListener('change', () => this.invalidate());
    this.orbit.addEventListener('start', () => (this.framing = false));

    this.addLights();
    this.ground = this.addGround();

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** Calls `listener` with the canvas size now and on every resize. */
  onResize(listener: (width: number, height: number) => void): void {
    this.resizeListeners.push(listener);
    listener(this.width, this.height);
  }

  get width(): number {
    return this.container.clientWidth || 1;
  }

  get height(): number {
    return this.container.clientHeight || 1;
  }

  /**
   * Centres and frames the view in `area` of the canvas (the rest is under panels): the camera's axis goes through
   * its middle and its field of view spans its height (or, when it is narrow, the width it would have at
   * WIDEST_KEPT_ASPECT). The canvas itself stays whole, so the scene still shows behind the panels.
   */
  setFreeArea(area: ScreenArea | null): void {
    const old = this.free;
    if (old && area && old.x === area.x && old.y === area.y && old.width === area.width && old.height === area.height) return;
    this.free = area && area.width >= 1 && area.height >= 1 ? area : null;
    this.project();
    for (const listener of this.freeAreaListeners) listener();
  }

  /** The free area (the whole canvas when none was set). */
  get freeArea(): ScreenArea {
    return this.free ?? { x: 0, y: 0, width: this.width, height: this.height };
  }

  /** Calls `listener` after each change of the free area. */
  onFreeAreaChange(listener: () => void): void {
    this.freeAreaListeners.push(listener);
  }

  /** The tangent of half the vertical field of view over the free area (what framing fits to). */
  get tanHalfHeight(): number {
    return Math.tan((this.camera.fov * Math.PI) / 360) / this.camera.zoom;
  }

  /** Calls `listener` before each frame is drawn, with the camera where it will be drawn from. */
  onBeforeDraw(listener: () => void): void {
    this.drawListeners.push(listener);
  }

  /** Asks for a new frame. */
  invalidate(): void {
    this.dirty = true;
  }

  /**
   * Hands the GPU process the programs the shown scene needs now, without waiting for them: it compiles them
   * while the page builds the rest of its UI, not in the first frame.
   */
  prepareShaders(): void {
    // Object by object, only what is shown: compile() of the whole scene would also link the hidden ones' programs.
    this.scene.traverseVisible((o) => {
      if (o.children.length === 0 && (o as Mesh).material) this.renderer.compile(o, this.camera, this.scene);
    });
    this.renderer.getContext().flush(); // sends the commands now, not at the end of the page's task
  }

  /** Draws the scene and the labels if anything changed; returns whether it drew. */
  renderIfNeeded(): boolean {
    this.orbit.update(); // moves on with damping; asks for a frame through 'change'
    if (!this.dirty) return false;
    this.dirty = false;
    for (const listener of this.drawListeners) listener();
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
    return true;
  }

  /** Viewport CSS pixels of a world point (`out.z` > 1 when it is behind the camera). */
  worldToScreen(x: number, y: number, z: number, out: { x: number; y: number }): { x: number; y: number } {
    const p = this.projected.set(x, y, z).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    out.x = rect.left + ((p.x + 1) / 2) * rect.width;
    out.y = rect.top + ((1 - p.y) / 2) * rect.height;
    return out;
  }

  /** Canvas CSS pixels of a world point into `out`; false when it is behind the camera. */
  worldToCanvas(x: number, y: number, z: number, out: { x: number; y: number }): boolean {
    const p = this.projected.set(x, y, z).project(this.camera);
    out.x = ((p.x + 1) / 2) * this.width;
    out.y = ((1 - p.y) / 2) * this.height;
    return p.z < 1;
  }

  /** Normalised device coordinates of a pointer event over the canvas into `out`. */
  pointerToNdc(clientX: number, clientY: number, out: { x: number; y: number }): { x: number; y: number } {
    const rect = this.renderer.domElement.getBoundingClientRect();
    out.x = ((clientX - rect.left) / rect.width) * 2 - 1;
    out.y = -((clientY - rect.top) / rect.height) * 2 + 1;
    return out;
  }

  private resize(): void {
    const w = this.width;
    const h = this.height;
    this.project();
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    for (const listener of this.resizeListeners) listener(w, h);
    this.invalidate();
  }

  private project(): void {
    const camera = this.camera;
    const f = this.free;
    if (f) {
      camera.aspect = f.width / f.height;
      camera.zoom = Math.min(1, camera.aspect / WIDEST_KEPT_ASPECT);
      camera.setViewOffset(f.width, f.height, -f.x, -f.y, this.width, this.height);
    } else {
      camera.aspect = this.width / this.height;
      camera.zoom = 1;
      camera.clearViewOffset();
    }
    camera.updateProjectionMatrix();
    this.invalidate();
  }

  /** Colours the background, the fog, the ground and its grid for a dark or a lit room. */
  setTheme(theme: keyof typeof LOOKS): void {
    const look = LOOKS[theme];
    (this.scene.background as Color).setHex(look.background);
    (this.scene.fog as Fog).color.setHex(look.background);
    (this.ground.material as MeshStandardMaterial).color.setHex(look.ground);
    this.addGrid(look.grid[0], look.grid[1]);
    this.invalidate();
  }

  private addLights(): void {
    this.scene.add(new HemisphereLight(0xdfe9ff, 0x30343c, 1.6));
    const sun = new DirectionalLight(0xffffff, 2.4);
    sun.position.set(6, 14, 8);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const s = sun.shadow.camera;
    s.left = -GROUND_HALF_SIZE * 0.7;
    s.right = GROUND_HALF_SIZE * 0.7;
    s.top = GROUND_HALF_SIZE * 0.7;
    s.bottom = -GROUND_HALF_SIZE * 0.7;
    s.near = 1;
    s.far = 40;
    sun.shadow.bias = -0.0005;
    sun.shadow.normalBias = 0.02;
    sun.shadow.radius = 3;
    this.scene.add(sun);
  }

  private addGround(): Mesh {
    const size = GROUND_HALF_SIZE * 2;
    const ground = new Mesh(
      new PlaneGeometry(size, size),
      // Flat shading on a plane is the same light as smooth, and the model's parts are flat: one shader program for both.
      new MeshStandardMaterial({ color: 0x262c36, roughness: 0.95, metalness: 0, flatShading: true }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    ground.name = 'ground';
    this.scene.add(ground);

    this.addGrid(LOOKS.dark.grid[0], LOOKS.dark.grid[1]);
    return ground;
  }

  private addGrid(centre: number, lines: number): void {
    if (this.grid) {
      this.scene.remove(this.grid);
      this.grid.dispose();
    }
    const size = GROUND_HALF_SIZE * 2;
    const grid = new GridHelper(size, size, centre, lines);
    grid.position.y = 0.002; // just above the floor, against z-fighting
    grid.name = 'grid';
    this.scene.add(grid);
    this.grid = grid;
  }
}
