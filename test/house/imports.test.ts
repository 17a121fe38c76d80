/**
 * The import graph of src/ (ARCHITECTURE.md, "Layers"): each layer imports only the layers below it
 * and itself, nothing imports the chapter adapter, nothing imports a package, and there are no cycles.
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join, posix } from 'node:path';
import { readModules, root } from '../../scripts/modules.js';

/** Layer → the layers its files may import. The one statement of the rule; ARCHITECTURE.md explains it. */
const MAY_IMPORT: Record<string, readonly string[]> = {
  core: ['core'],
  geometry: ['core', 'geometry'],
  kernels: ['core', 'geometry', 'kernels'],
  motion: ['core', 'geometry', 'motion'],
  accel: ['core', 'geometry', 'kernels', 'accel'],
  chapter: ['core', 'geometry', 'kernels', 'motion', 'accel', 'chapter'],
};

/**
 * The workshop around the library: top-level folder → the top-level folders its files may import.
 * `oracle/` is written independently of the library, so it imports no other folder; nothing imports
 * `test/`; `src/` is the library (its own layer rule is `MAY_IMPORT`).
 */
const WORKSHOP_MAY_IMPORT: Record<string, readonly string[]> = {
  src: ['src'],
  oracle: ['oracle'],
  bench: ['src', 'oracle', 'bench'],
  docs: ['src', 'oracle', 'bench', 'docs'],
  scripts: ['src', 'oracle', 'bench', 'docs', 'scripts'],
  test: ['src', 'oracle', 'bench', 'docs', 'scripts', 'test'],
};

/** The module specifiers a TypeScript source imports or re-exports (comments stripped first). */
function importsOf(text: string): string[] {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');
  const out: string[] = [];
  for (const re of [/\b(?:import|export)\b[^;'"]*?\bfrom\s*['"]([^'"]+)['"]/g, /\bimport\s*\(\s*['"]([^'"]+)['"]\s*\)/g, /^\s*import\s*['"]([^'"]+)['"]/gm]) {
    for (const m of code.matchAll(re)) out.push(m[1]);
  }
  return out;
}

/** Every broken rule in a set of files (path relative to src/ → source text). */
function violations(files: Map<string, string>): string[] {
  const bad: string[] = [];
  for (const [file, text] of files) {
    if (!file.includes('/')) continue; // src/index.ts, generated, re-exports every module
    const layer = file.split('/')[0];
    const allowed = MAY_IMPORT[layer];
    if (!allowed) {
      bad.push(`${file}: folder ${layer} is not a layer`);
      continue;
    }
    for (const spec of importsOf(text)) {
      if (!spec.startsWith('.')) {
        bad.push(`${file}: imports the package ${spec} (the library has no runtime dependency)`);
        continue;
      }
      const target = posix.normalize(posix.join(posix.dirname(file), spec)).replace(/\.js$/, '.ts');
      const to = target.split('/')[0];
      if (target.startsWith('..') || !files.has(target)) bad.push(`${file}: imports ${spec}, which is no file under src/`);
      else if (!allowed.includes(to)) bad.push(`${file}: ${layer} may not import ${to} (${spec})`);
    }
  }
  return bad;
}

/** The import cycles among the files (each as a path of files), empty when the graph is a DAG. */
function cycles(files: Map<string, string>): string[][] {
  const edges = new Map<string, string[]>();
  for (const [file, text] of files) {
    edges.set(
      file,
      importsOf(text)
        .filter((s) => s.startsWith('.'))
        .map((s) => posix.normalize(posix.join(posix.dirname(file), s)).replace(/\.js$/, '.ts'))
        .filter((t) => files.has(t)),
    );
  }
  const found: string[][] = [];
  const state = new Map<string, 'open' | 'done'>();
  const stack: string[] = [];
  const visit = (f: string): void => {
    state.set(f, 'open');
    stack.push(f);
    for (const t of edges.get(f) ?? []) {
      if (state.get(t) === 'open') found.push([...stack.slice(stack.indexOf(t)), t]);
      else if (!state.has(t)) visit(t);
    }
    stack.pop();
    state.set(f, 'done');
  };
  for (const f of files.keys()) if (!state.has(f)) visit(f);
  return found;
}

/** Every broken workshop rule (path relative to the repository → source text): a relative import into a folder not allowed. */
function workshopViolations(files: Map<string, string>): string[] {
  const bad: string[] = [];
  for (const [file, text] of files) {
    const top = file.split('/')[0];
    const allowed = WORKSHOP_MAY_IMPORT[top];
    if (!allowed) {
      bad.push(`${file}: ${top}/ is not in WORKSHOP_MAY_IMPORT`);
      continue;
    }
    for (const spec of importsOf(text)) {
      if (!spec.startsWith('.')) continue;
      const to = posix.normalize(posix.join(posix.dirname(file), spec)).split('/')[0];
      if (!allowed.includes(to)) bad.push(`${file}: ${top}/ may not import ${to}/ (${spec})`);
    }
  }
  return bad;
}

function sources(dir = 'src'): Map<string, string> {
  const src = join(root, dir);
  const files = new Map<string, string>();
  const walk = (dir: string): void => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (/\.m?ts$/.test(e.name) && !e.name.endsWith('.d.ts')) files.set(posix.join(...p.slice(src.length + 1).split(/[\\/]/)), readFileSync(p, 'utf8'));
    }
  };
  walk(src);
  return files;
}

describe('the import graph of src/', () => {
  const files = sources();

  it('each layer imports only the layers ARCHITECTURE.md allows it, and no package', () => {
    expect(files.size).toBeGreaterThan(10);
    expect(violations(files)).toEqual([]);
  });

  it('has no import cycle', () => {
    expect(cycles(files)).toEqual([]);
  });

  it("every module's layer in src/modules.json is the folder it lives in", () => {
    for (const m of readModules().modules) expect(m.source.split('/')[0], m.name).toBe(m.layer);
  });

  it('catches what it forbids: core importing geometry, anything importing chapter, a package, a cycle', () => {
    const bad = new Map<string, string>([
      ['core/a.ts', "import { b } from './b.js';\nimport type { R } from '../geometry/r.js';"],
      ['core/b.ts', "export { a } from './a.js';"],
      ['geometry/r.ts', "import { c } from '../chapter/c.js';\nimport x from 'three';\n// import { y } from '../chapter/c.js' (a comment is no import)"],
      ['chapter/c.ts', "const m = await import('../motion/m.js');"],
      ['motion/m.ts', "/* from '../kernels/k.js' */ export {};"],
    ]);
    expect(violations(bad)).toEqual([
      'core/a.ts: core may not import geometry (../geometry/r.js)',
      'geometry/r.ts: geometry may not import chapter (../chapter/c.js)',
      'geometry/r.ts: imports the package three (the library has no runtime dependency)',
    ]);
    expect(cycles(bad).map((c) => c.join(' → '))).toEqual(['core/a.ts → core/b.ts → core/a.ts']);
  });
});

describe('the import graph of the workshop (oracle/, bench/, docs/, scripts/, test/)', () => {
  const files = new Map<string, string>();
  for (const dir of Object.keys(WORKSHOP_MAY_IMPORT)) for (const [f, text] of sources(dir)) files.set(`${dir}/${f}`, text);

  it('each folder imports only the folders WORKSHOP_MAY_IMPORT allows: the oracles nothing of src, nothing imports test/', () => {
    expect(files.size).toBeGreaterThan(100);
    expect(workshopViolations(files)).toEqual([]);
  });

  it('has no import cycle', () => {
    expect(cycles(files)).toEqual([]);
  });

  it('catches what it forbids: an oracle importing src, bench importing test', () => {
    const bad = new Map<string, string>([
      ['oracle/a.ts', "import { dot } from '../src/core/vec3.js';"],
      ['bench/b.ts', "import { c } from '../test/oracle/assert.js';\nimport { d } from '../oracle/a.js';"],
    ]);
    expect(workshopViolations(bad)).toEqual([
      'oracle/a.ts: oracle/ may not import src/ (../src/core/vec3.js)',
      'bench/b.ts: bench/ may not import test/ (../test/oracle/assert.js)',
    ]);
  });
});
