import '../styles/page.ts';
import '../styles/chain.css';
import { startDemo } from '../shell/start-demo.ts';
import { twoDofView } from '../demos/two-dof/view.ts';

startDemo(twoDofView);
