import '../styles/page.ts';
import '../styles/absorber.css';
import { startDemo } from '../shell/start-demo.ts';
import { absorberView } from '../demos/absorber/view.ts';

startDemo(absorberView);
