import type { Camera } from 'three';
import type { LabelCompanions } from './KeyLabelLayout';
import type { PlacedBoxes } from './LabelDeclutter';
import type { ConstructionLabels } from './ConstructionLabels';
import type { ScreenTags } from './ScreenTags';
import type { ScreenArea } from './Stage';
import { TagPlacement } from './TagPlacement';

/**
 * The teaching views' boxes among the key labels, kept on screen every frame: compare mode's method tags (they move
 * clear of everything placed) and the construction's values (fixed beside their points). The key labels give way
 * to both.
 */
export class TeachingLabelBoxes implements LabelCompanions {
  private readonly placement: TagPlacement;

  constructor(private readonly tags: ScreenTags, private readonly values: ConstructionLabels) {
    this.placement = new TagPlacement(tags, values);
  }

  readFont(): void {
    this.tags.readFont();
    this.values.readFont();
  }

  project(camera: Camera, width: number, height: number, free: ScreenArea): boolean {
    const tagsMoved = this.tags.project(camera, width, height, free);
    const valuesMoved = this.values.project(camera, width, height);
    return tagsMoved || valuesMoved;
  }

  measure(): boolean {
    return this.tags.measure() && this.values.measured;
  }

  placeAmong(boxes: PlacedBoxes): void {
    this.placement.placeAmong(boxes);
  }

  afterPlace(): void {
    this.tags.raise(this.placement.lift, this.placement.shift);
  }
}
