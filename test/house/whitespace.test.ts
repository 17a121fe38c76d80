/**
 * What .editorconfig asks of every text file, checked where Biome's formatter does not run (it
 * formats the JSON files only; see ARCHITECTURE.md, "Tools"): UTF-8 without a byte-order mark,
 * LF line ends, no tab, no trailing whitespace, one final newline, and no line longer than
 * `max_line_length` (160; Markdown, JSON and HTML are exempt, as .editorconfig says).
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { root } from '../../scripts/modules.js';

const DIRS = ['src', 'oracle', 'test', 'bench', 'docs', 'scripts', '.ci'];
// images, and the SVG charts that Vega writes
const BINARY = /\.(png|jpe?g|gif|ico|wasm|tgz|svg)$/;
const GENERATED = new Set(['docs/demo/demo.js', 'docs/demo/demo.js.map']);
/** .editorconfig's `max_line_length`; `[*.md]` and `[*.{json,html}]` turn it off. */
const MAX_LINE = 160;
// Not held to MAX_LINE, as data: JSON (Biome formats it, one value a line, and a JSON string cannot be
// broken), and HTML (a line break in markup is not neutral: between inline elements it renders as a space).
const UNWRAPPED_DATA = /\.(json|html)$/;

function textFiles(): string[] {
  const out = readdirSync(root, { withFileTypes: true })
    .filter((e) => e.isFile() && !e.name.endsWith('.tgz') && e.name !== 'package-lock.json')
    .map((e) => e.name);
  const walk = (rel: string): void => {
    for (const e of readdirSync(join(root, rel), { withFileTypes: true })) {
      const p = `${rel}/${e.name}`;
      if (e.isDirectory()) walk(p);
      else if (!BINARY.test(e.name) && !GENERATED.has(p)) out.push(p);
    }
  };
  for (const d of DIRS) walk(d);
  return out;
}

/** The lines of `text` longer than {@link MAX_LINE} columns (code points), as `line: N columns`. */
function longLines(text: string): string[] {
  const bad: string[] = [];
  text.split('\n').forEach((line, i) => {
    const n = [...line].length;
    if (n > MAX_LINE) bad.push(`${i + 1}: ${n} columns`);
  });
  return bad;
}

/** The .editorconfig rules a text breaks, as `line: what`. */
function whitespaceProblems(text: string): string[] {
  const bad: string[] = [];
  if (text.charCodeAt(0) === 0xfeff) bad.push('1: byte-order mark');
  if (text.length > 0 && !text.endsWith('\n')) bad.push('end: no final newline');
  text.split('\n').forEach((line, i) => {
    if (line.endsWith('\r')) bad.push(`${i + 1}: CRLF`);
    else if (/[ \t]$/.test(line)) bad.push(`${i + 1}: trailing whitespace`);
    if (line.includes('\t')) bad.push(`${i + 1}: tab`);
  });
  return bad;
}

describe('text files follow .editorconfig', () => {
  it('no BOM, LF only, no tab, no trailing whitespace, a final newline', () => {
    const files = textFiles();
    expect(files.length).toBeGreaterThan(50);
    const bad = files.flatMap((f) =>
      whitespaceProblems(readFileSync(join(root, f), 'utf8'))
        .slice(0, 3)
        .map((p) => `${f}:${p}`),
    );
    expect(bad).toEqual([]);
  });

  it('no line longer than 160 columns outside Markdown, JSON and HTML', () => {
    const files = textFiles().filter((f) => !f.endsWith('.md') && !UNWRAPPED_DATA.test(f));
    expect(files.length).toBeGreaterThan(100);
    expect(files.filter((f) => longLines(readFileSync(join(root, f), 'utf8')).length > 0)).toEqual([]);
  });

  it('counts a line of 160 columns as fine and one of 161 as long, in code points', () => {
    expect(longLines(`${'x'.repeat(160)}\n${'é'.repeat(160)}\n`)).toEqual([]);
    expect(longLines(`ok\n${'x'.repeat(161)}\n`)).toEqual(['2: 161 columns']);
  });

  it('catches each rule', () => {
    expect(whitespaceProblems('a \nb\tc\r\nd')).toEqual(['end: no final newline', '1: trailing whitespace', '2: CRLF', '2: tab']);
    expect(whitespaceProblems('\ufeffok\n')).toEqual(['1: byte-order mark']);
  });
});
