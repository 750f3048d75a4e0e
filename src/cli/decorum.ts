#!/usr/bin/env node
/*
 * The Decorum CLI: the same core as the app, run with Node. Each command lives in its own module under
 * src/cli/commands and registers here. Exit 0 on success, 2 with a one-line error for bad input or usage.
 */
import { runCli } from './run.js';

process.exitCode = await runCli(process.argv.slice(2));
