import { DecorumError, type Recording } from '../../core/index.js';
import {
  type ClipOrigin,
  crc32,
  decodeLink,
  type GhostView,
  looksLikeLink,
  resolveSource,
  type SharedLink,
  type ShareView,
  sliceRecording,
} from '../../share/index.js';
import type { AppStore, OpenedRecording } from '../app-state.js';
import { h } from '../dom.js';
import { t } from '../i18n/i18n.js';
import { loadSampleIndex, sampleUrl } from '../open/sample-index.js';
import type { ScoringClient } from '../scoring/scoring-client.js';
import type { LabelBridgeSlot } from './label-bridge.js';

/**
 * Opens replay links: the page's fragment on load and on every hashchange, and the links this page makes
 * itself (the sender's view goes through the same path, so it shows exactly what a receiver will).
 * A link's text is shown only through textContent; a broken link is one clear message and the current
 * recording carries on. A source link's file is fetched by itself only from this app's origin; another
 * host needs the user's yes in a dialog first.
 */
export interface OpenedLink {
  key: string;
  link: SharedLink;
}

export class LinkOpener {
  /** The link currently shown (null when the recording did not come from a link). */
  current: OpenedLink | null = null;
  private token = 0;

  constructor(
    private readonly store: AppStore,
    private readonly scoring: Pick<ScoringClient, 'open' | 'openRecording'>,
    private readonly labels: LabelBridgeSlot,
    private readonly root: HTMLElement,
    private readonly ghost: { set(m: GhostView): void } | null = null,
  ) {
    window.addEventListener('hashchange', () => void this.openHash(location.hash));
    store.on('recording', (r) => {
      if (this.current && r.key !== this.current.key) this.current = null;
    });
  }

  /** Opens the fragment when it is a replay link; true when it was one (opened or refused). */
  async openHash(hash: string): Promise<boolean> {
    if (!looksLikeLink(hash)) return false;
    if (this.current && this.current.key === keyOf(hash)) return true; // our own pushState, already shown
    await this.open(hash);
    return true;
  }

  /** Decodes and shows a link; any problem is shown as an error and leaves the current recording alone. */
  async open(text: string): Promise<void> {
    const token = ++this.token;
    this.root.dataset.linkState = 'opening';
    try {
      const link = decodeLink(text);
      const key = keyOf(text);
      if (link.kind === 'clip') {
        await this.show(key, link, link.recording, link.view, link.origin);
      } else {
        const rec = await this.fetchSource(link.src, link.origin, token);
        if (rec === null || token !== this.token) return;
        await this.show(key, link, rec, link.view, link.origin);
      }
      this.root.dataset.linkState = 'open';
    } catch (e) {
      if (token !== this.token) return;
      this.root.dataset.linkState = 'error';
      const message = e instanceof DecorumError || e instanceof Error ? e.message : String(e);
      // It stays until dismissed: the default sample opening next must not take the reason away.
      this.store.showError({ title: 'share.openError', message, sticky: true });
      // A page opened with a broken link still gets something to play (the shell waits for the link).
      if (!this.store.recording) await this.openDefaultSample(token);
    }
  }

  /**
   * The fallback for a page whose link did not open. Only while that link is still the newest: another
   * link opened meanwhile (while the sample index loads) must not be replaced by the sample.
   */
  private async openDefaultSample(token: number): Promise<void> {
    try {
      const base = document.baseURI;
      const samples = await loadSampleIndex(base);
      const s = samples.find((x) => x.default) ?? samples[0];
      if (s && !this.store.recording && token === this.token)
        await this.scoring.open(s.file.split('/').pop() ?? s.id, { url: sampleUrl(base, s) }, s.id, { autoplay: true });
    } catch {
      // The error about the link is already shown; the sample picker still works.
    }
  }

  private async show(
    key: string,
    link: SharedLink,
    recording: Recording,
    view: ShareView,
    origin: ClipOrigin,
  ): Promise<void> {
    const name = t('share.clipName', {
      name: origin.name ?? t('share.unnamed'),
      from: (origin.start / recording.fps).toFixed(1),
      to: (origin.end / recording.fps).toFixed(1),
    });
    const opened: OpenedRecording = { recording, name, sampleId: null, key };
    const open = (): void => {
      // Settings first, so the clip is scored once with them.
      this.store.setSettings(view.settings);
      // A link made before the raw-input view travelled has none: the receiver's stays as it is.
      if (view.ghost) this.ghost?.set(view.ghost);
      this.root.dataset.linkGhost = view.ghost ?? '';
      this.current = { key, link };
      this.root.dataset.sharedClip = key;
      this.root.dataset.sharedRange = `${origin.start}-${origin.end}`;
      this.scoring.openRecording(opened, { at: view.playhead, autoplay: false });
    };
    const labels = view.labels;
    if (!labels || this.labels.isSettled) {
      if (labels && this.labels.now) await this.labels.now.seed(key, labels);
      open();
      return;
    }
    // Label mode is still starting (a link opened with the page): show the clip now, so nothing else
    // (the default sample) takes its place, and reopen it once its labels are stored.
    open();
    const bridge = await this.labels.ready;
    if (bridge && (await bridge.seed(key, labels)) && this.current?.key === key) {
      this.scoring.openRecording(opened, { at: this.store.frame, autoplay: false });
    }
  }

  /** The source link's recording, cut to its range; null when the user declined another host. */
  private async fetchSource(src: string, origin: ClipOrigin, token: number): Promise<Recording | null> {
    const { url, sameOrigin, host } = resolveSource(src, location.href);
    if (!sameOrigin && !(await confirmHost(host))) {
      this.root.dataset.linkState = 'declined';
      if (!this.store.recording) await this.openDefaultSample(token);
      return null;
    }
    const name = origin.name ?? (url.split('/').pop() || 'recording');
    // The worker reads the file (big ones never block the page); it becomes current only for a moment.
    const accepted = await this.scoring.open(name, { url }, null, { at: 0 });
    if (!accepted || token !== this.token) return null;
    const whole = this.store.recording?.recording;
    if (!whole) throw new DecorumError('the linked recording did not open', { file: name });
    if (whole.frameCount !== origin.frameCount) {
      throw new DecorumError(
        `the file now has ${whole.frameCount} frames; the link was made for ${origin.frameCount} (it changed since)`,
        { file: name },
      );
    }
    return sliceRecording(whole, origin.start, origin.end);
  }
}

/** A stable key for the link's labels and for recognising our own address-bar updates. */
export function keyOf(text: string): string {
  const frag = text.slice(text.indexOf('#') + 1);
  return `link:${crc32(new TextEncoder().encode(frag)).toString(16).padStart(8, '0')}:${frag.length}`;
}

/** Asks before fetching from another host: the page never calls another host unasked. */
function confirmHost(host: string): Promise<boolean> {
  return new Promise((resolve) => {
    const yes = h('button', {
      class: 'btn btn-primary',
      i18n: 'share.confirm.load',
      attrs: { type: 'button', 'data-testid': 'share-confirm-load' },
    });
    const no = h('button', {
      class: 'btn',
      i18n: 'share.confirm.cancel',
      attrs: { type: 'button', 'data-testid': 'share-confirm-cancel' },
    });
    const dialog = h(
      'dialog',
      { class: 'share-confirm', attrs: { 'aria-labelledby': 'share-confirm-h', 'data-testid': 'share-confirm' } },
      h('h2', { id: 'share-confirm-h', i18n: 'share.confirm.title' }),
      h('p', { text: t('share.confirm.body', { host }) }),
      h('div', { class: 'share-actions' }, no, yes),
    );
    const done = (v: boolean): void => {
      dialog.close();
      dialog.remove();
      resolve(v);
    };
    yes.addEventListener('click', () => done(true));
    no.addEventListener('click', () => done(false));
    dialog.addEventListener('cancel', (e) => {
      e.preventDefault();
      done(false);
    });
    document.body.append(dialog);
    dialog.showModal();
    no.focus();
  });
}
