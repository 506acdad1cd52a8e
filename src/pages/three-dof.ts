import '../styles/page.ts';
import '../styles/chain.css';
import { startDemo } from '../shell/start-demo.ts';
import { threeDofView } from '../demos/three-dof/view.ts';

startDemo(threeDofView);
