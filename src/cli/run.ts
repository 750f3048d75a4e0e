import { COMMANDS } from './commands/index.js';
import { UsageError } from './args.js';
import { DecorumError } from '../core/index.js';

const HELP = `decorum <command> [options]

Commands:
${Object.values(COMMANDS)
  .map((c) => `  ${c.name.padEnd(9)} ${c.summary}`)
  .join('\n')}

Run "decorum <command> --help" for a command's options.`;

/** Runs one CLI invocation; returns the exit code. Errors print one line on stderr. */
export async function runCli(argv: string[]): Promise<number> {
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h' || name === 'help') {
    process.stdout.write(HELP + '\n');
    return name ? 0 : 2;
  }
  const cmd = COMMANDS[name];
  if (!cmd) {
    process.stderr.write(`decorum: unknown command "${name}" (try --help)\n`);
    return 2;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    process.stdout.write(cmd.help + '\n');
    return 0;
  }
  try {
    return (await cmd.run(rest)) ?? 0;
  } catch (e) {
    if (e instanceof UsageError || e instanceof DecorumError) {
      process.stderr.write(`decorum ${name}: ${e.message.split('\n')[0]}\n`);
      return 2;
    }
    throw e;
  }
}
