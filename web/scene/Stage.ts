import {
  ACESFilmicToneMapping, Color, DirectionalLight, Fog, GridHelper, HemisphereLight, Mesh, MeshStandardMaterial,
  PCFShadowMap, PerspectiveCamera, PlaneGeometry, Scene, SRGBColorSpace, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';

/** Half the side of the ground square (world units). */
export const GROUND_HALF_SIZE = 20;
const BACKGROUND = 0x161a21;

/** The scene, camera, lights, ground with grid and shadows, orbit controls and the label layer; fills its container. */
export class Stage {
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(42, 1, 0.1, 200);
  readonly renderer: WebGLRenderer;
  readonly labels = new CSS2DRenderer();
  readonly orbit: OrbitControls;
  readonly ground: Mesh;
  /** Listeners for a new canvas size (CSS pixels). */
  private readonly resizeListeners: ((width: number, height: number) => void)[] = [];
  /** Listeners called before each drawn frame. */
  private readonly drawListeners: (() => void)[] = [];
  private readonly projected = new Vector3();
  /** Whether something visible changed since the last frame (drawing only then saves a laptop's battery). */
  private dirty = true;

  constructor(private readonly container: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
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

  /** Calls `listener` before each frame is drawn, with the camera where it will be drawn from. */
  onBeforeDraw(listener: () => void): void {
    this.drawListeners.push(listener);
  }

  /** Asks for a new frame. */
  invalidate(): void {
    this.dirty = true;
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
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    for (const listener of this.resizeListeners) listener(w, h);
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
      new MeshStandardMaterial({ color: 0x262c36, roughness: 0.95, metalness: 0 }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    ground.name = 'ground';
    this.scene.add(ground);

    const grid = new GridHelper(size, size, 0x5a6a80, 0x394250);
    grid.position.y = 0.002; // just above the floor, against z-fighting
    grid.name = 'grid';
    this.scene.add(grid);
    return ground;
  }
}
