import { svg } from '../dom.js';

/** Inline icons (24x24 paths), drawn in currentColor so they follow the theme. */
const PATHS = {
  play: 'M8 5.5v13a1 1 0 0 0 1.5.86l10.5-6.5a1 1 0 0 0 0-1.72L9.5 4.64A1 1 0 0 0 8 5.5z',
  pause: 'M7 5h3.5v14H7zM13.5 5H17v14h-3.5z',
  prev: 'M6 5h2v14H6zM18 6.2v11.6a.8.8 0 0 1-1.2.7L9.5 12.7a.8.8 0 0 1 0-1.4l7.3-5.8a.8.8 0 0 1 1.2.7z',
  next: 'M16 5h2v14h-2zM6 6.2v11.6a.8.8 0 0 0 1.2.7l7.3-5.8a.8.8 0 0 0 0-1.4L7.2 5.5A.8.8 0 0 0 6 6.2z',
  start: 'M5 5h2v14H5zM12.5 12l7-5.5v11zM5.5 12l7-5.5v11z',
  end: 'M17 5h2v14h-2zM11.5 12l-7-5.5v11zM18.5 12l-7-5.5v11z',
  open: 'M4 6a2 2 0 0 1 2-2h4l2 2h6a2 2 0 0 1 2 2v1H4zM3 11h18l-1.6 7.2A2 2 0 0 1 17.5 20h-11a2 2 0 0 1-1.9-1.8z',
  globe:
    'M12 3a9 9 0 1 0 0 18 9 9 0 0 0 0-18zm6.9 8h-3a14 14 0 0 0-1.3-5.3A7 7 0 0 1 18.9 11zM12 5c.9 1.2 1.7 3.3 1.9 6h-3.8c.2-2.7 1-4.8 1.9-6zM9.4 5.7A14 14 0 0 0 8.1 11h-3a7 7 0 0 1 4.3-5.3zM5.1 13h3a14 14 0 0 0 1.3 5.3A7 7 0 0 1 5.1 13zm6.9 6c-.9-1.2-1.7-3.3-1.9-6h3.8c-.2 2.7-1 4.8-1.9 6zm2.6-.7a14 14 0 0 0 1.3-5.3h3a7 7 0 0 1-4.3 5.3z',
  close: 'M6.4 5 12 10.6 17.6 5 19 6.4 13.4 12l5.6 5.6-1.4 1.4L12 13.4 6.4 19 5 17.6 10.6 12 5 6.4z',
  alert: 'M12 3 2 20h20zm-1 6h2v6h-2zm0 8h2v2h-2z',
} as const;

export type IconName = keyof typeof PATHS;

export function icon(name: IconName, size = 20): SVGSVGElement {
  const el = svg('svg', {
    viewBox: '0 0 24 24',
    width: size,
    height: size,
    'aria-hidden': 'true',
    focusable: 'false',
    class: 'icon',
  });
  el.append(svg('path', { d: PATHS[name], fill: 'currentColor' }));
  return el;
}

export function setIcon(el: SVGSVGElement, name: IconName): void {
  el.querySelector('path')?.setAttribute('d', PATHS[name]);
}
