import '../styles/page.ts';
import '../styles/pendulum.css';
import { startDemo } from '../shell/start-demo.ts';
import { pendulumView } from '../demos/pendulum/view.ts';

startDemo(pendulumView);
