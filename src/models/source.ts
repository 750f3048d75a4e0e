/**
 * Where the model files come from. The browser fetches them from the app's own origin (urlModelSource);
 * Node reads them from disk (node/fs-source.ts). Both hand over raw bytes.
 */
export interface ModelSource {
  /** For messages, e.g. the folder or base URL. */
  readonly name: string;
  bytes(file: string): Promise<Uint8Array>;
}

/** Files under a base URL of the app itself, e.g. `${import.meta.env.BASE_URL}models/`. */
export function urlModelSource(baseUrl: string, fetchImpl: typeof fetch = fetch): ModelSource {
  const base = baseUrl.endsWith('/') ? baseUrl : `${baseUrl}/`;
  return {
    name: base,
    async bytes(file) {
      const res = await fetchImpl(base + file);
      if (!res.ok) throw new Error(`${base + file}: HTTP ${res.status}`);
      return new Uint8Array(await res.arrayBuffer());
    },
  };
}
