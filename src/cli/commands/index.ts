import type { Command } from './command.js';
import { calibrate } from './calibrate.js';
import { convert } from './convert.js';
import { evalCommand } from './eval.js';
import { inspect } from './inspect.js';
import { link } from './link.js';
import { score } from './score.js';
import { synth } from './synth.js';

/**
 * Every CLI command, by name. Add a command by writing src/cli/commands/<name>.ts exporting a Command
 * and listing it here.
 */
export const COMMANDS: Record<string, Command> = {
  inspect,
  convert,
  score,
  link,
  eval: evalCommand,
  calibrate,
  synth,
};
