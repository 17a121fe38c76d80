/**
 * No public subpath exports a helper documented `@internal`: such a helper lives in an internal
 * file (src/modules.json's "internal" list, not a package subpath) that the public modules import.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

interface ModuleEntry {
  name: string;
  source: string;
}
const LIST = JSON.parse(readFileSync(new URL('../../src/modules.json', import.meta.url), 'utf8')) as { modules: ModuleEntry[] };

/** The names of the exports of `text` whose doc comment (or a comment just above) says `@internal`. */
function internalExports(text: string): string[] {
  const found: string[] = [];
  // a doc comment, any line comments, then the export (two literals joined: neither has a top-level `|`)
  const re = new RegExp(
    /\/\*\*((?:[^*]|\*(?!\/))*)\*\/\s*(?:\/\/[^\n]*\n\s*)*/.source +
      /export\s+(?:declare\s+)?(?:async\s+)?(?:function\*?|const|let|class|interface|type|enum)\s+([A-Za-z_$][\w$]*)/.source,
    'g',
  );
  for (const m of text.matchAll(re)) if (/@internal\b/.test(m[1])) found.push(m[2]);
  return found;
}

describe('public subpaths export nothing marked @internal', () => {
  it('no public module file exports a declaration documented @internal', () => {
    const bad: string[] = [];
    for (const m of LIST.modules) {
      const text = readFileSync(new URL(`../../src/${m.source}`, import.meta.url), 'utf8');
      for (const name of internalExports(text)) bad.push(`${m.name}.${name}`);
    }
    expect(bad).toEqual([]);
  });

  it('catches what it forbids: an @internal doc comment above an export, also on one line or above a comment', () => {
    const text = [
      '/**\n * Helper.\n * @internal\n */\nexport function hidden(): void {}',
      '/** @internal The whole test. */\nexport function whole(): void {}',
      '/** @internal */\n// a note\nexport const K = 1;',
      '/** Public. */\nexport function shown(): void {}',
      '/** @internal */\nfunction local(): void {}\nexport function after(): void {}',
    ].join('\n');
    expect(internalExports(text)).toEqual(['hidden', 'whole', 'K']);
  });
});
