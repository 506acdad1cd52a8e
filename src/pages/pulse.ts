import '../styles/page.ts';
import '../styles/pulse.css';
import { startDemo } from '../shell/start-demo.ts';
import { pulseView } from '../demos/pulse/view.ts';

startDemo(pulseView);
