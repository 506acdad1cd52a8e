import '../styles/page.ts';
import '../styles/quarter-car.css';
import { startDemo } from '../shell/start-demo.ts';
import { quarterCarView } from '../demos/quarter-car/view.ts';

startDemo(quarterCarView);
