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

function sources(): Map<string, string> {
  const src = join(root, 'src');
  const files = new Map<string, string>();
  const walk = (dir: string): void => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.ts')) files.set(posix.join(...p.slice(src.length + 1).split(/[\\/]/)), readFileSync(p, 'utf8'));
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
