/** Types of scripts/cli-bundle.mjs (the CLI's bundle), for the unit tests' global setup. */
export declare const bundle: string;
export declare function ensureBundle(): Promise<void>;
