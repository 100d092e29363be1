// uPlot with its stylesheet: the chunk plotLibrary.ts fetches when the first plot is drawn.
import 'uplot/dist/uPlot.min.css';

export { default } from 'uplot';
