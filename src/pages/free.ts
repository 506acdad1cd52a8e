import '../styles/page.ts';
import { startDemo } from '../shell/start-demo.ts';
import { freeView } from '../demos/free/view.ts';

startDemo(freeView);
