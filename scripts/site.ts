/**
 * `npm run docs`: the documentation site in dist/site, built offline from the lockfile alone.
 *
 * 1. TypeDoc (devDependency, loaded with TypeScript 6 through scripts/typescript6.mjs): the API
 *    reference of every module, README as the front page and the guides of typedoc.json's
 *    `projectDocuments` (chapter map and errata, accuracy, stability, the benchmark notes);
 * 2. the demo (docs/demo, built as by `npm run demo`) in dist/site/demo/;
 * 3. the charts in dist/site/bench/: every figure of docs/bench/ drawn by Vega in the page from the
 *    same spec as its SVG, with tooltips of the exact figures, grouped by family (see {@link charts}).
 * Links written `@site/…` in typedoc.json are made relative to each page.
 */
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { buildDemo, findRoot } from '../docs/demo/build.js';
import { chartFamilies, chartRows, familySlug, siteFigures } from '../bench/chart.js';
import { FAMILIES } from '../bench/families.js';
import { reviver, type Results } from '../bench/results.js';

const root = findRoot();
const out = join(root, 'dist', 'site');

function typedoc(): void {
  rmSync(out, { recursive: true, force: true });
  execFileSync(
    process.execPath,
    ['--import', join(root, 'scripts', 'typescript6.mjs'), join(root, 'node_modules', 'typedoc', 'bin', 'typedoc'), '--options', 'typedoc.json', '--out', out],
    { cwd: root, stdio: 'inherit' },
  );
}

async function demo(): Promise<void> {
  await buildDemo(root);
  const dir = join(out, 'demo');
  mkdirSync(dir, { recursive: true });
  for (const f of ['index.html', 'demo.js', 'demo.js.map', 'screenshot.png'])
    if (existsSync(join(root, 'docs', 'demo', f))) copyFileSync(join(root, 'docs', 'demo', f), join(dir, f));
}

const esc = (s: string): string => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The page's sections: the overview, then per family of bench/families.ts its charts and line figures. */
function sections(results: Results): { name: string; title: string; family?: string }[] {
  const out: { name: string; title: string; family?: string }[] = [{ name: 'overview', title: 'Overview: raymath against the fastest peer' }];
  const measured = new Set(chartRows(results).map((r) => r.family));
  const seen = new Set<string>();
  const add = (family: string, charts: string[], figures: { id: string; title: string }[]): void => {
    for (const c of charts)
      if (measured.has(c) && !seen.has(c)) {
        seen.add(c);
        out.push({ name: familySlug(c), title: c, family });
      }
    for (const f of figures)
      if (!seen.has(f.id)) {
        seen.add(f.id);
        out.push({ name: f.id, title: f.title, family });
      }
  };
  for (const f of FAMILIES) add(f.name, [...new Set(f.chart.map((c) => c.family))], results.figures?.[f.name] ?? []);
  // families of the record that bench/families.ts no longer has
  add('other', chartFamilies(results), Object.values(results.figures ?? {}).flat());
  return out;
}

/**
 * dist/site/bench/index.html: a contents list, then every figure drawn by Vega in the page from its
 * spec (inlined, so the page works opened from disk), with tooltips of the exact figures; the static
 * SVG of docs/bench/ beside each. The specs are those of the SVGs (bench/chart.ts).
 */
async function charts(): Promise<void> {
  const dir = join(out, 'bench');
  mkdirSync(dir, { recursive: true });
  for (const f of readdirSync(join(root, 'docs', 'bench')).filter((x) => x.endsWith('.svg'))) copyFileSync(join(root, 'docs', 'bench', f), join(dir, f));
  const resultsFile = join(root, 'docs', 'bench', 'results.json');
  let body: string;
  if (existsSync(resultsFile)) {
    const results = JSON.parse(readFileSync(resultsFile, 'utf8'), reviver) as Results;
    copyFileSync(join(root, 'node_modules', 'vega', 'build', 'vega.min.js'), join(dir, 'vega.min.js'));
    const specs = await siteFigures(results);
    const list = sections(results).filter((s) => specs.has(s.name));
    const contents = list.map((s) => `<li><a href="#${s.name}">${esc(s.title)}</a></li>`).join('\n');
    const figures = list
      .map(
        (s) =>
          `<section id="${s.name}"><h2>${esc(s.title)}</h2><div class="chart" data-name="${s.name}" aria-label="${esc(s.title)}: interactive chart"></div>` +
          `<p class="static"><a href="${s.name}.svg">${s.name}.svg</a> (the figure README shows)</p></section>`,
      )
      .join('\n');
    // `</` cannot appear inside a script element: JSON's \u003c reads back the same
    const json = JSON.stringify(Object.fromEntries(list.map((s) => [s.name, specs.get(s.name)]))).replace(/</g, '\\u003c');
    body = [
      `<p>From <code>docs/bench/results.json</code> (${results.mode} run of ${results.machine.date.slice(0, 10)}, ${esc(results.machine.cpu)}, ` +
        `Node ${results.machine.node}). Hover a point for its exact figures. Errors of 0 sit in the strip under a plot, NaN/∞ in the strip above it; lower ` +
        `left is faster and more accurate.</p>`,
      `<nav aria-label="contents"><h2>Contents</h2><ol>\n${contents}\n</ol></nav>`,
      figures,
      '<script src="vega.min.js"></script>',
      `<script type="application/json" id="specs">${json}</script>`,
      `<script>
var specs = JSON.parse(document.getElementById('specs').textContent);
Promise.all(Array.prototype.map.call(document.querySelectorAll('.chart'), function (el) {
  return new vega.View(vega.parse(specs[el.dataset.name]), { renderer: 'svg', container: el, hover: true }).runAsync();
})).then(function () { document.body.dataset.ready = 'true'; });
</script>`,
    ].join('\n');
  } else
    body =
      '<p>The benchmark has not been run yet: <code>npm run bench</code> writes docs/bench/results.json.</p>' +
      '<script>document.body.dataset.ready = "true";</script>';
  writeFileSync(
    join(dir, 'index.html'),
    `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>raymath: speed against accuracy</title><link rel="icon" href="data:,">
<style>body { font: 15px/1.5 system-ui, sans-serif; margin: 20px auto; max-width: 840px; padding: 0 12px; color: #222; }
.chart { margin: 0 -12px; } .chart svg { display: block; max-width: 100%; height: auto; } section { margin: 28px 0; } \
.static { font-size: 13px; margin: 4px 0; }
nav ol { columns: 2; }</style>
</head><body>
<p><a href="../index.html">raymath documentation</a> · <a href="../demo/index.html">demo</a></p>
<h1>Speed against accuracy</h1>
${body}
</body></html>
`,
  );
}

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}

/**
 * `@site/x` in a page → the path of x relative to that page. Source files the guides link to
 * (copied by TypeDoc into media/) become `.ts.txt`: a browser shows them as text, and a test
 * runner looking for `*.test.ts` under dist/ does not run them.
 */
function siteLinks(): void {
  const media = join(out, 'media');
  const sources = existsSync(media) ? readdirSync(media).filter((f) => /\.[cm]?tsx?$/.test(f)) : [];
  for (const f of sources) renameSync(join(media, f), join(media, `${f}.txt`));
  for (const file of walk(out).filter((f) => f.endsWith('.html'))) {
    const text = readFileSync(file, 'utf8');
    let next = text;
    for (const f of sources) next = next.split(`media/${f}"`).join(`media/${f}.txt"`);
    if (next.includes('@site/')) {
      const up = relative(dirname(file), out)
        .split(sep)
        .filter(Boolean)
        .map(() => '..')
        .join('/');
      next = next.replace(/@site\//g, up ? `${up}/` : '');
    }
    if (next !== text) writeFileSync(file, next);
  }
}

/**
 * The front page shows README's title once: TypeDoc puts the project's name above README, whose own
 * first heading is the same name, so TypeDoc's copy goes.
 */
function oneTitle(html: string): string {
  return html.replace(/<div class="tsd-page-title">\s*<h1>([^<]*)<\/h1><\/div>\s*(<div class="tsd-panel tsd-typography"><h1[^>]*>)\1</, '$2$1<');
}

async function main(): Promise<void> {
  typedoc();
  const index = join(out, 'index.html');
  writeFileSync(index, oneTitle(readFileSync(index, 'utf8')));
  await demo();
  await charts();
  siteLinks();
  const pages = walk(out).filter((f) => f.endsWith('.html')).length;
  console.log(`docs: ${pages} pages in ${relative(root, out)}/ (open ${relative(root, join(out, 'index.html'))})`);
}

main().catch((e: unknown) => {
  console.error(e instanceof Error ? e.message : e);
  process.exit(1);
});
