// Boots the page: fonts and styles, the shell (app-shell.ts), then the feature modules that plug into it.
import '@fontsource-variable/inter';
import '@fontsource-variable/noto-sans-jp';
import './styles/app.css';
import { messageOf, startApp } from './app-shell.js';
import { installLabelMode } from './label/label-install.js';
import { installLive } from './live/live-install.js';
import { registerOffline } from './offline/register.js';
import { labelModeBridge } from './share/label-bridge.js';
import { installShare } from './share/share-install.js';

/** The shell plus the feature modules that plug into it: label mode, evaluation, sharing. */
function boot(root: HTMLElement): void {
  const app = startApp(root);
  const labels = installLabelMode(app.store, new URL('models/', document.baseURI).href);
  labels.catch((e: unknown) => app.store.showError({ title: 'error.labelsTitle', message: messageOf(e) }));
  installShare(
    app,
    root,
    labels.then(
      (m) => labelModeBridge(m.labels),
      () => null,
    ),
  );
  installLive(app, root);
}

const rootEl = document.getElementById('app');
if (rootEl) boot(rootEl);
// Production builds: the second start comes from the browser's cache, with or without the network.
registerOffline();
