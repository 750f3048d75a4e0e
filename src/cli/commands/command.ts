export interface Command {
  name: string;
  /** One line for the command list. */
  summary: string;
  /** Full --help text. */
  help: string;
  /** Returns the exit code (0 when omitted). Throw UsageError / DecorumError for exit 2. */
  // biome-ignore lint/suspicious/noConfusingVoidType: a command that returns nothing exits 0
  run(argv: string[]): Promise<number | void>;
}
