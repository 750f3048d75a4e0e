import type { App } from '../app-shell.js';
import { LabelBridgeSlot, type LabelBridge } from './label-bridge.js';
import { LinkOpener } from './link-opener.js';
import { SharePanel } from './share-panel.js';
import type { GhostView } from '../../share/index.js';
import './share.css';

/**
 * Plugs sharing into the app: the "Share" panel, and opening the replay link in the address (now, and
 * whenever the fragment changes). Call right after startApp, so a link wins over the default sample.
 * `labels`: label mode's bridge (labelModeBridge), or a promise of it while label mode starts.
 */
export function installShare(
  app: App,
  root: HTMLElement,
  labels: LabelBridge | null | Promise<LabelBridge | null> = null,
): { panel: SharePanel; opener: LinkOpener } {
  const slot = new LabelBridgeSlot(labels);
  // The raw-input view travels in the link: the sender's goes in, the receiver's stage takes it.
  const ghost = { get: () => app.stage.ghost, set: (m: GhostView) => app.stage.setGhostMode(m) };
  const opener = new LinkOpener(app.store, app.scoring, slot, root, ghost);
  const panel = new SharePanel(app.store, app.scoring, opener, slot, ghost);
  app.store.addPanel({ id: 'share', title: 'share.title', element: panel.element, area: 'side', order: 50 });
  void opener.openHash(location.hash);
  return { panel, opener };
}
