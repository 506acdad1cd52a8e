import '../styles/page.ts';
import { startDemo } from '../shell/start-demo.ts';
import { baseView } from '../demos/base/view.ts';

startDemo(baseView);
