import '../styles/page.ts';
import '../styles/beam.css';
import { startDemo } from '../shell/start-demo.ts';
import { beamView } from '../demos/beam/view.ts';

startDemo(beamView);
