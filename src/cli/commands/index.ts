import type { Command } from './command.js';
import { calibrate } from './calibrate-command.js';
import { convert } from './convert-command.js';
import { evalCommand } from './eval-command.js';
import { inspect } from './inspect-command.js';
import { link } from './link-command.js';
import { score } from './score-command.js';
import { synth } from './synth-command.js';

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
