import { PerspectiveCamera, WebGLRenderer } from 'three';
import type { Stage } from '../../scene/Stage';

/** The badge's share of the frame's height (its type size), and its margins in type sizes. */
const BADGE_TYPE = 1 / 26;
const BADGE_PAD = 0.6;

/**
 * Draws the stage's scene from its camera, with everything visible, into a canvas of a fixed size, with the method
 * badge's words on top when given. A renderer of its own does it: resizing the user's canvas for every frame
 * costs seconds on a software GPU, and the view on screen stays as it is.
 */
export class FrameGrabber {
  readonly canvas: HTMLCanvasElement;
  private readonly context: CanvasRenderingContext2D;
  private readonly renderer: WebGLRenderer;
  private readonly camera = new PerspectiveCamera();

  constructor(private readonly stage: Stage, readonly width: number, readonly height: number, private readonly badge: string | null) {
    this.canvas = document.createElement('canvas');
    this.canvas.width = width;
    this.canvas.height = height;
    this.context = this.canvas.getContext('2d', { willReadFrequently: true })!;
    const shown = stage.renderer;
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(width, height, false);
    this.renderer.outputColorSpace = shown.outputColorSpace;
    this.renderer.toneMapping = shown.toneMapping;
    this.renderer.toneMappingExposure = shown.toneMappingExposure;
    this.renderer.shadowMap.enabled = shown.shadowMap.enabled;
    this.renderer.shadowMap.type = shown.shadowMap.type;
  }

  /** Renders the scene as posed now into `canvas`. */
  grab(): void {
    const camera = this.camera.copy(this.stage.camera);
    camera.aspect = this.width / this.height;
    camera.clearViewOffset(); // the free area's framing, over the whole frame (and updates the projection)
    this.renderer.render(this.stage.scene, camera);
    this.context.drawImage(this.renderer.domElement, 0, 0, this.width, this.height);
    if (this.badge) this.drawBadge(this.badge);
  }

  /** Frees the renderer's GPU context. */
  dispose(): void {
    this.renderer.dispose();
    this.renderer.forceContextLoss();
  }

  /** The badge's words at the top centre, light on a dark rounded plate (as the editor shows it). */
  private drawBadge(text: string): void {
    const c = this.context;
    const type = Math.round(this.height * BADGE_TYPE);
    c.font = `600 ${type}px system-ui, sans-serif`;
    const pad = type * BADGE_PAD;
    const w = c.measureText(text).width + 2 * pad;
    const h = type + 2 * pad;
    const x = (this.width - w) / 2;
    const y = type * BADGE_PAD;
    c.fillStyle = 'rgba(16, 20, 27, 0.82)';
    c.beginPath();
    c.roundRect(x, y, w, h, pad);
    c.fill();
    c.fillStyle = '#f2f5fa';
    c.textBaseline = 'middle';
    c.textAlign = 'center';
    c.fillText(text, this.width / 2, y + h / 2);
  }
}
