import '../styles/page.ts';
import '../styles/coupled-pendulums.css';
import { startDemo } from '../shell/start-demo.ts';
import { coupledPendulumsView } from '../demos/coupled-pendulums/view.ts';

startDemo(coupledPendulumsView);
