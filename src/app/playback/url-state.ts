/**
 * The URL's query keeps the place: ?sample=<id>&t=<seconds>, so a reload comes back to the same sample
 * and time. The fragment is left alone (replay links own #v=... and #src=...).
 */
export interface UrlPlace {
  sample: string | null;
  time: number | null;
  lang: string | null;
}

export function readPlace(href: string): UrlPlace {
  const u = new URL(href);
  const t = u.searchParams.get('t');
  const time = t === null ? null : Number(t);
  return {
    sample: u.searchParams.get('sample'),
    time: time !== null && Number.isFinite(time) && time >= 0 ? time : null,
    lang: u.searchParams.get('lang'),
  };
}

/** The href with sample and time replaced (sample null = a file: no sample, no time in the URL). */
export function withPlace(href: string, sample: string | null, time: number): string {
  const u = new URL(href);
  if (sample) {
    u.searchParams.set('sample', sample);
    u.searchParams.set('t', time.toFixed(2));
  } else {
    u.searchParams.delete('sample');
    u.searchParams.delete('t');
  }
  return u.toString();
}

/** Writes the place into the address bar without adding history entries, at most every `everyMs`. */
export function createPlaceWriter(everyMs = 500): (sample: string | null, time: number, now: number) => void {
  let last = -Infinity;
  let lastHref = '';
  return (sample, time, now) => {
    if (now - last < everyMs) return;
    last = now;
    const next = withPlace(location.href, sample, time);
    if (next !== lastHref && next !== location.href) history.replaceState(history.state, '', next);
    lastHref = next;
  };
}
