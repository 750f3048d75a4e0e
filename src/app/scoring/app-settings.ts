import { DEFAULT_SETTINGS, type PipelineSettings, validateSettings } from '../../pipeline/index.js';

/** The app edits the pipeline's own settings object; nothing app-specific is mixed in. */
export type Settings = PipelineSettings;

export function defaultSettings(): Settings {
  return validateSettings({ ...DEFAULT_SETTINGS });
}

/** Applies a partial change, checked by the pipeline's validator (throws DecorumError on bad values). */
export function changeSettings(s: Settings, change: Partial<Settings>): Settings {
  return validateSettings({ ...s, ...change }, 'settings');
}
