import type uPlot from 'uplot';
import { LazyChunk } from '../../core/LazyChunk';
import { Emitter } from '../../state/Emitter';

/** Says why uPlot could not be fetched (the teaching loader shows it); the next plot drawn tries again. */
export const plotLibraryFailed = new Emitter<unknown>();

/** uPlot, fetched when the first plot is drawn: compare mode and the examples draw none. */
export const plotLibrary = new LazyChunk<typeof uPlot>(
  () => import('./uplotModule').then((m) => m.default),
  (error) => plotLibraryFailed.emit(error),
);
