// The structure docs/architecture.md states, checked: the pure core imports nothing from the app and
// compiles without DOM or Node types, no module imports itself round a cycle, file names are unique, and
// the unit tests mirror src/.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(new URL('../..', import.meta.url).pathname);
const SRC = join(ROOT, 'src');

function walk(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else out.push(p);
  }
  return out;
}

const SOURCES = walk(SRC).filter((f) => f.endsWith('.ts') && !f.endsWith('.d.ts'));

/** Relative module specifiers of one file: static imports and re-exports, type-only ones too, and import(). */
function importsOf(text: string): string[] {
  const info = ts.preProcessFile(text, true, true);
  return info.importedFiles.map((f) => f.fileName).filter((s) => s.startsWith('.'));
}

function resolveImport(from: string, spec: string): string | null {
  const base = resolve(dirname(from), spec);
  for (const c of [base.replace(/\.js$/, '.ts'), base, `${base}.ts`, join(base, 'index.ts')]) {
    try {
      if (statSync(c).isFile()) return c;
    } catch {
      // not this one
    }
  }
  return null;
}

/** file -> the files it imports (within src/). */
function importGraph(files: string[]): Map<string, string[]> {
  const g = new Map<string, string[]>();
  for (const f of files) {
    const targets = importsOf(readFileSync(f, 'utf8'))
      .map((s) => resolveImport(f, s))
      .filter((t): t is string => typeof t === 'string' && t.endsWith('.ts'));
    g.set(f, targets);
  }
  return g;
}

/** Strongly connected components of more than one file (or a file importing itself): the cycles. */
function cyclesOf(g: Map<string, string[]>): string[][] {
  let index = 0;
  const idx = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const on = new Set<string>();
  const out: string[][] = [];
  const visit = (v: string): void => {
    idx.set(v, index);
    low.set(v, index++);
    stack.push(v);
    on.add(v);
    for (const w of g.get(v) ?? []) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, idx.get(w)!));
    }
    if (low.get(v) === idx.get(v)) {
      const comp: string[] = [];
      let w: string;
      do {
        w = stack.pop()!;
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1 || (g.get(v) ?? []).includes(v)) out.push(comp);
    }
  };
  for (const v of g.keys()) if (!idx.has(v)) visit(v);
  return out;
}

const isApp = (f: string): boolean => relative(SRC, f).startsWith('app/');
const isCore = (f: string): boolean => {
  const r = relative(SRC, f);
  return !r.startsWith('app/') && !r.startsWith('cli/') && !r.split('/').includes('node');
};

describe('the pure core', () => {
  const graph = importGraph(SOURCES);

  it('imports nothing from src/app (only the app does)', () => {
    const bad = [...graph].flatMap(([f, ts]) =>
      isApp(f) ? [] : ts.filter(isApp).map((t) => `${relative(SRC, f)} -> ${relative(SRC, t)}`),
    );
    expect(bad).toEqual([]);
  });

  it('imports no CLI module and no node/ adapter', () => {
    const bad = [...graph].flatMap(([f, ts]) =>
      isCore(f) ? ts.filter((t) => !isCore(t)).map((t) => `${relative(SRC, f)} -> ${relative(SRC, t)}`) : [],
    );
    expect(bad).toEqual([]);
  });

  it('finds such an import when there is one (the check can fail)', () => {
    const fake = new Map(graph);
    const core = join(SRC, 'pipeline/compose.ts');
    fake.set(core, [...(graph.get(core) ?? []), join(SRC, 'app/dom.ts')]);
    const count = (g: Map<string, string[]>): number =>
      [...g].reduce((n, [f, ts]) => n + (isApp(f) ? 0 : ts.filter(isApp).length), 0);
    expect(count(fake)).toBe(count(graph) + 1);
  });

  // tsconfig.core.json is what `npm run typecheck` compiles the core with; here one file at a time.
  const coreOptions = (): ts.CompilerOptions => {
    const cfg = ts.readConfigFile(join(ROOT, 'tsconfig.core.json'), ts.sys.readFile);
    const parsed = ts.parseJsonConfigFileContent(cfg.config, ts.sys, ROOT);
    return { ...parsed.options, noEmit: true };
  };
  const compile = (code: string): string[] => {
    const file = join(SRC, 'pipeline/__architecture_probe__.ts');
    const options = coreOptions();
    const host = ts.createCompilerHost(options);
    const read = host.readFile.bind(host);
    host.readFile = (f) => (resolve(f) === file ? code : read(f));
    const exists = host.fileExists.bind(host);
    host.fileExists = (f) => resolve(f) === file || exists(f);
    const program = ts.createProgram([file, join(SRC, 'core/web-platform.d.ts')], options, host);
    return ts.getPreEmitDiagnostics(program).map((d) => ts.flattenDiagnosticMessageText(d.messageText, '\n'));
  };

  it('compiles under tsconfig.core.json without DOM or Node types', () => {
    expect(
      compile(
        `import { FEATURE_SIZE } from '../core/skeleton/joints.js';\nexport const n: number = FEATURE_SIZE + new TextEncoder().encode('a').length;\n`,
      ),
    ).toEqual([]);
    expect(compile(`export const w = document.body.clientWidth;\n`).join('\n')).toMatch(/Cannot find name 'document'/);
    expect(compile(`export const e = new HTMLCanvasElement();\n`).join('\n')).toMatch(
      /Cannot find name 'HTMLCanvasElement'/,
    );
    expect(compile(`import { readFileSync } from 'node:fs';\nexport const r = readFileSync;\n`).join('\n')).toMatch(
      /node:fs/,
    );
    expect(compile(`export const p = process.argv;\n`).join('\n')).toMatch(/Cannot find name 'process'/);
  }, 60_000);
});

/** The pure folder a file is in (src/<folder>/...), or null for the app and the CLI. */
const coreFolder = (f: string): string | null => (isCore(f) ? relative(SRC, f).split('/')[0]! : null);

describe('imports', () => {
  it("go through a pure folder's index.ts from outside it (files inside a folder import each other directly)", () => {
    const bad: string[] = [];
    for (const [f, targets] of importGraph(SOURCES)) {
      for (const t of targets) {
        const folder = coreFolder(t);
        if (!folder || folder === coreFolder(f) || relative(SRC, f).startsWith(`${folder}/`)) continue;
        if (t !== join(SRC, folder, 'index.ts')) bad.push(`${relative(SRC, f)} -> ${relative(SRC, t)}`);
      }
    }
    expect(bad).toEqual([]);
  });

  it('have no cycle anywhere in src/ (type-only imports included)', () => {
    const cycles = cyclesOf(importGraph(SOURCES)).map((c) =>
      c
        .map((f) => relative(SRC, f))
        .sort()
        .join(' <-> '),
    );
    expect(cycles).toEqual([]);
  });

  it('a cycle is found when there is one', () => {
    const g = new Map([
      ['a', ['b']],
      ['b', ['c']],
      ['c', ['a']],
      ['d', ['a']],
    ]);
    expect(cyclesOf(g).map((c) => c.sort())).toEqual([['a', 'b', 'c']]);
    expect(
      cyclesOf(
        new Map([
          ['a', ['b']],
          ['b', []],
        ]),
      ),
    ).toEqual([]);
  });

  it('are read with type-only imports, re-exports and import() alike', () => {
    expect(
      importsOf(
        `import type { A } from './a.js';\nexport { b } from '../b.js';\nconst c = await import('./c.js');\nimport x from 'three';`,
      ),
    ).toEqual(['./a.js', '../b.js', './c.js']);
  });
});

describe('the tree', () => {
  it('names every file uniquely across src/ (index.ts aside: each folder spells out its public surface)', () => {
    const seen = new Map<string, string[]>();
    for (const f of walk(SRC)) {
      const name = f.split('/').pop()!;
      if (name === 'index.ts') continue;
      seen.set(name, [...(seen.get(name) ?? []), relative(SRC, f)]);
    }
    expect([...seen.values()].filter((v) => v.length > 1)).toEqual([]);
  });

  it('keeps doc comments on what they describe: a file-level comment is a plain header, never a /** on an import', () => {
    const misplaced: string[] = [];
    for (const f of SOURCES) {
      const text = readFileSync(f, 'utf8');
      const sf = ts.createSourceFile(f, text, ts.ScriptTarget.ES2022, true);
      for (const st of sf.statements) {
        if (!ts.isImportDeclaration(st) && !(ts.isExportDeclaration(st) && st.moduleSpecifier)) continue;
        const docs = (ts.getLeadingCommentRanges(text, st.getFullStart()) ?? []).filter((r) =>
          text.startsWith('/**', r.pos),
        );
        if (docs.length) misplaced.push(relative(SRC, f));
      }
    }
    expect(misplaced).toEqual([]);
  });

  it('lays the unit tests out as src/ is: each test folder is a src/ folder', () => {
    const dirs = new Set(
      walk(join(ROOT, 'tests/unit'))
        .map((f) => relative(join(ROOT, 'tests/unit'), dirname(f)))
        .filter((d) => d !== ''),
    );
    const missing = [...dirs].filter((d) => {
      try {
        return !statSync(join(SRC, d)).isDirectory();
      } catch {
        return true;
      }
    });
    expect(missing).toEqual([]);
  });
});

describe('the architecture document', () => {
  const docs = ['docs/architecture.md', 'README.md'].map((f) => [f, readFileSync(join(ROOT, f), 'utf8')] as const);

  it('names only paths that exist', () => {
    const missing: string[] = [];
    for (const [doc, text] of docs) {
      for (const m of text.matchAll(/\b((?:src|tests|bench|scripts|models|docs)\/[A-Za-z0-9_./-]*[A-Za-z0-9_])/g)) {
        const p = m[1]!;
        if (p.includes('*')) continue;
        try {
          statSync(join(ROOT, p));
        } catch {
          missing.push(`${doc}: ${p}`);
        }
      }
    }
    expect(missing).toEqual([]);
  });

  it('maps every folder of src/ (and of src/app) in its diagram', () => {
    const text = docs[0]![1];
    const folders = readdirSync(SRC).filter((d) => statSync(join(SRC, d)).isDirectory());
    const appFolders = readdirSync(join(SRC, 'app')).filter((d) => statSync(join(SRC, 'app', d)).isDirectory());
    const unnamed = [
      ...folders.filter((d) => !text.includes(`src/${d}/`)),
      ...appFolders.filter((d) => !new RegExp(`\\b${d}/`).test(text)).map((d) => `app/${d}`),
    ];
    expect(unnamed).toEqual([]);
  });
});
