/** The app version (package.json), shown in the footer, the CLI JSON, CSV files and postMessage replies. */
import { version as pkgVersion } from '../../package.json';

export const VERSION: string = pkgVersion;
