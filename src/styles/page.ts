/** The styles every page loads: KaTeX's (for the build-time formulas) and ours. */
import 'katex/dist/katex.min.css';
import './app.css';
