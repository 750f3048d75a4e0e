import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseArgs, UsageError } from '../../../src/cli/args.js';
import { methodFlag, settingsFromFlags } from '../../../src/cli/settings-flags.js';
import { DEFAULT_SETTINGS } from '../../../src/pipeline/settings.js';

/** The --method / --settings flags `score` and `link` share (src/cli/settings-flags.ts). */
const args = (...argv: string[]) => parseArgs(argv, { values: ['method', 'settings'] });

describe('CLI settings flags', () => {
  it('checks --method and leaves it undefined when not given', () => {
    expect(methodFlag(args())).toBeUndefined();
    expect(methodFlag(args('--method', 'both'))).toBe('both');
    expect(() => methodFlag(args('--method', 'magic'))).toThrow(UsageError);
    expect(() => methodFlag(args('--method', 'magic'))).toThrow(
      /--method must be one of proposed, baseline, both, got "magic"/,
    );
  });

  it('reads --settings (validated), with --method over its method; the defaults without it', async () => {
    expect(await settingsFromFlags(args(), undefined)).toEqual(DEFAULT_SETTINGS);
    expect((await settingsFromFlags(args(), 'baseline')).method).toBe('baseline');
    const dir = mkdtempSync(join(tmpdir(), 'decorum-flags-'));
    const file = join(dir, 's.json');
    writeFileSync(file, JSON.stringify({ method: 'both', thresholdScale: 0.5 }));
    const s = await settingsFromFlags(args('--settings', file), undefined);
    expect([s.method, s.thresholdScale]).toEqual(['both', 0.5]);
    expect((await settingsFromFlags(args('--settings', file), 'proposed')).method).toBe('proposed');
    await expect(settingsFromFlags(args('--settings', join(dir, 'none.json')), undefined)).rejects.toThrow(
      /none\.json: cannot read the settings \(ENOENT\)/,
    );
    writeFileSync(file, '{"thresholdScale": "big"}');
    await expect(settingsFromFlags(args('--settings', file), undefined)).rejects.toThrow(/thresholdScale/);
  });
});
