/**
 * The package as users get it: `npm pack`, installed offline into a fresh project, then used from
 * Node ESM, Node CommonJS, a bundler, a `<script>` global and TypeScript (module nodenext, ESM and
 * CJS consumers), and checked by publint and @arethetypeswrong/cli. Also measures the bundle sizes
 * of scripts/sizes.ts and of every export of every subpath bundled alone (printed as a table, written
 * to dist/package-sizes.json) and checks them against the committed record docs/bench/sizes.json that
 * README's size table is made from (`npm run sizes` rewrites the record, `npm run readme` the table).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, openSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runInNewContext } from 'node:vm';
import { build } from 'esbuild';
import { BUNDLES, CONSTRUCTS, SIZES_FILE, measureSizes, readSizes, type SizeFile } from '../../scripts/sizes.js';
import { readModules } from '../../scripts/modules.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const bin = (name: string): string => join(root, 'node_modules', '.bin', name);

/** The environment without the variables `npm test` sets for its own script. */
function cleanEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) if (!k.startsWith('npm_') && k !== 'NODE_OPTIONS') env[k] = v;
  return env;
}

interface Run {
  code: number;
  stdout: string;
  stderr: string;
}

function run(cmd: string, args: string[], cwd: string): Run {
  try {
    const stdout = execFileSync(cmd, args, { cwd, env: cleanEnv(), encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 64 << 20 });
    return { code: 0, stdout, stderr: '' };
  } catch (e) {
    const err = e as { status?: number; stdout?: string; stderr?: string };
    return { code: err.status ?? 1, stdout: String(err.stdout ?? ''), stderr: String(err.stderr ?? '') };
  }
}

function mustRun(cmd: string, args: string[], cwd: string): string {
  const r = run(cmd, args, cwd);
  if (r.code !== 0) throw new Error(`${cmd} ${args.join(' ')} exited ${r.code}\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
}

let work: string;
let consumer: string;
let tarball: string;
let packed: string[];
let measured: SizeFile | undefined;

/** The sizes of scripts/sizes.ts, measured once on the installed package. */
async function sizes(): Promise<Map<string, number>> {
  measured ??= await measureSizes(consumer);
  return new Map(measured.bundles.map((b) => [b.key, b.bytes]));
}

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'raymath-pack-'));
  mustRun('npm', ['run', 'build'], root);
  const out = mustRun('npm', ['pack', '--ignore-scripts', '--json', '--pack-destination', work], root);
  const info = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  tarball = join(work, info[0].filename);
  packed = info[0].files.map((f) => f.path).sort();
  consumer = join(work, 'consumer');
  mkdirSync(consumer);
  writeFileSync(join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true, type: 'module' }, null, 2));
  mustRun('npm', ['install', '--offline', '--no-audit', '--no-fund', tarball], consumer);
}, 240_000);

afterAll(() => {
  if (measured !== undefined) {
    mkdirSync(join(root, 'dist'), { recursive: true });
    writeFileSync(join(root, 'dist', 'package-sizes.json'), JSON.stringify(measured, null, 2) + '\n');
    console.log(
      ['| bundle | minified | gzip |', '| --- | ---: | ---: |', ...measured.bundles.map((s) => `| ${s.what} | ${s.bytes} B | ${s.gzip} B |`)].join('\n'),
    );
  }
  if (work !== undefined) rmSync(work, { recursive: true, force: true });
});

describe('the tarball', () => {
  it('holds only the builds, their types and maps, package.json, README, LICENSE, CHANGELOG and the documents README shows: no src, tests or bench', () => {
    for (const p of packed) {
      expect(p, p).toMatch(
        new RegExp(
          '^(' +
            /dist\/(esm|cjs|types)\/([\w-]+\/)?[\w.-]+|dist\/raymath\.iife\.min\.js(\.map)?|package\.json|README\.md|LICENSE|CHANGELOG\.md|ARCHITECTURE\.md/
              .source +
            '|' +
            /docs\/(chapter|accuracy|stability)\.md|docs\/bench\/README\.md|docs\/bench\/(results|sizes)\.json|docs\/bench\/[\w-]+\.svg/.source +
            '|' +
            /docs\/demo\/screenshot\.png/.source +
            ')$',
        ),
      );
    }
    for (const need of ['LICENSE', 'CHANGELOG.md', 'README.md']) expect(packed, need).toContain(need);
    for (const need of [
      'dist/esm/index.js',
      'dist/esm/core/vec3.js',
      'dist/cjs/index.js',
      'dist/cjs/package.json',
      'dist/cjs/index.d.ts',
      'dist/types/index.d.ts',
      'dist/types/core/vec3.d.ts',
      'dist/raymath.iife.min.js',
    ]) {
      expect(packed, need).toContain(need);
    }
  });

  it("README's relative links and images point to files in the package (npm shows README without the repository)", () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    const targets = [...readme.matchAll(/\]\(([^)\s]+)\)/g)].map((m) => m[1]).filter((t) => !/^(https?:|mailto:|#)/.test(t));
    expect(targets.length).toBeGreaterThan(5);
    for (const t of targets) expect(packed, `README links to ${t}`).toContain(t.split('#')[0]);
    // LICENSE: MIT, raymath contributors
    const license = readFileSync(join(consumer, 'node_modules', 'raymath', 'LICENSE'), 'utf8');
    expect(license).toMatch(/^MIT License/);
    expect(license).toContain('raymath contributors');
  });

  it('has a source map next to every script, and every script points to it', () => {
    const scripts = packed.filter((p) => p.endsWith('.js'));
    expect(scripts.length).toBeGreaterThan(20);
    const pkg = join(consumer, 'node_modules', 'raymath');
    for (const s of scripts) {
      expect(packed, s).toContain(`${s}.map`);
      const name = s.slice(s.lastIndexOf('/') + 1);
      expect(readFileSync(join(pkg, s), 'utf8'), s).toContain(`//# sourceMappingURL=${name}.map`);
    }
  });

  it('runs no install script and has no runtime dependency (`prepare`, the build, runs for git and directory installs only)', () => {
    const manifest = JSON.parse(readFileSync(join(consumer, 'node_modules', 'raymath', 'package.json'), 'utf8')) as {
      scripts?: Record<string, string>;
      dependencies?: object;
    };
    for (const hook of ['preinstall', 'install', 'postinstall']) expect(manifest.scripts?.[hook], hook).toBeUndefined();
    expect(manifest.scripts?.prepare).toBe('npm run build');
    expect(manifest.dependencies ?? {}).toEqual({});
    const lock = JSON.parse(readFileSync(join(consumer, 'package-lock.json'), 'utf8')) as { packages: Record<string, { hasInstallScript?: boolean }> };
    expect(lock.packages['node_modules/raymath']).toBeDefined();
    expect(lock.packages['node_modules/raymath'].hasInstallScript).toBeUndefined();
    expect(Object.keys(lock.packages).sort()).toEqual(['', 'node_modules/raymath']);
  });
});

describe('the installed package', () => {
  it("works from Node ESM: import { Vec3 } from 'raymath' and import { cross } from 'raymath/vec3'", () => {
    writeFileSync(
      join(consumer, 'esm.mjs'),
      [
        "import { Vec3, vec3 as ns } from 'raymath';",
        "import { cross } from 'raymath/vec3';",
        'const c = cross(new Vec3(), new Vec3(1, 0, 0), [0, 1, 0]);',
        'console.log(JSON.stringify({ c: Array.from(c), isVec3: c instanceof Vec3, same: ns.cross === cross }));',
      ].join('\n'),
    );
    const out = JSON.parse(mustRun('node', ['esm.mjs'], consumer)) as { c: number[]; isVec3: boolean; same: boolean };
    expect(out).toEqual({ c: [0, 0, 1], isVec3: true, same: true });
  }, 60_000);

  it("works from Node CommonJS: require('raymath') and require('raymath/vec3')", () => {
    writeFileSync(
      join(consumer, 'cjs.cjs'),
      [
        "const raymath = require('raymath');",
        "const { cross } = require('raymath/vec3');",
        'const v = new raymath.Vec3(1, 0, 0);',
        'const c = cross(new Float32Array(3), v, [0, 1, 0]);',
        'console.log(JSON.stringify({ c: Array.from(c), keys: Object.keys(raymath).length, len: raymath.vec3.length([3, 4, 0]), ' +
          'slice: v.slice(0, 2).constructor.name }));',
      ].join('\n'),
    );
    const out = JSON.parse(mustRun('node', ['cjs.cjs'], consumer)) as { c: number[]; keys: number; len: number; slice: string };
    expect(out.c).toEqual([0, 0, 1]);
    expect(out.keys).toBeGreaterThan(10);
    expect(out.len).toBe(5);
    expect(out.slice).toBe('Float32Array');
  }, 60_000);

  it('works as a <script>: dist/raymath.iife.min.js defines the global raymath', () => {
    const code = readFileSync(join(consumer, 'node_modules', 'raymath', 'dist', 'raymath.iife.min.js'), 'utf8');
    const sandbox: {
      raymath?: {
        Vec3: new (x: number, y: number, z: number) => Float32Array;
        vec3: { cross(o: Float32Array, a: ArrayLike<number>, b: ArrayLike<number>): Float32Array };
      };
    } = {};
    runInNewContext(code, sandbox);
    expect(sandbox.raymath).toBeDefined();
    const r = sandbox.raymath!;
    const c = r.vec3.cross(new r.Vec3(0, 0, 0), [1, 0, 0], [0, 1, 0]);
    expect(Array.from(c)).toEqual([0, 0, 1]);
  }, 60_000);

  it("bundles import { cross } from 'raymath/vec3' into at most 500 bytes (esbuild, minified)", async () => {
    const bytes = (await sizes()).get('vec3.cross');
    expect(bytes).toBeGreaterThan(0);
    expect(bytes).toBeLessThanOrEqual(500);
  }, 60_000);

  it('records the bundle sizes of one mat4 function, of everything, and gl-matrix for one mat4 function', async () => {
    const s = await sizes();
    const [one, all, ns, gl] = ['mat4.multiply', 'everything', 'namespace', 'gl-matrix'].map((k) => s.get(k) ?? NaN);
    expect(one).toBeLessThan(all / 10);
    expect(one).toBeLessThan(gl / 4);
    expect(ns).toBeGreaterThan(one);
  }, 60_000);

  it(`measures the sizes the committed record ${SIZES_FILE} holds (RAYMATH_SIZES=write rewrites it)`, async () => {
    await sizes();
    const got = measured as SizeFile;
    if (process.env.RAYMATH_SIZES === 'write') writeFileSync(join(root, SIZES_FILE), JSON.stringify(got, null, 2) + '\n');
    expect(readSizes()).toEqual(got);
  }, 120_000);

  it('bundles every export of every subpath alone: a class ships itself, an export that constructs a class ships it, ' +
    'any other export ships no class', async () => {
    await sizes();
    const functions = (measured as SizeFile).functions;
    const modules = readModules().modules;
    for (const m of modules) expect(functions.filter((f) => f.key.startsWith(`${m.name}.`)).length, m.name).toBeGreaterThan(0);
    for (const key of Object.keys(CONSTRUCTS))
      expect(
        functions.map((f) => f.key),
        key,
      ).toContain(key);
    for (const f of functions) {
      const dot = f.key.indexOf('.');
      const m = modules.find((x) => x.name === f.key.slice(0, dot));
      const name = f.key.slice(dot + 1);
      expect(f.bytes, f.key).toBeGreaterThan(0);
      if (m?.classes.includes(name)) expect(f.classes, f.key).toContain(name);
      else if (CONSTRUCTS[f.key] !== undefined) expect(f.classes, f.key).toContain(CONSTRUCTS[f.key]);
      else expect(f.classes, `${f.key} ships ${f.classes.join(', ')}`).toEqual([]);
    }
  }, 120_000);

  it('records the bundle of raymath/simd (its wasm inline), and a bundle that does not import it ships no wasm', async () => {
    const wasm = 'AGFzbQ'; // base64 of the module header "\0asm"
    const bundle = async (code: string) =>
      (
        await build({
          stdin: { contents: code, resolveDir: consumer, loader: 'js' },
          bundle: true,
          minify: true,
          format: 'esm',
          write: false,
          logLevel: 'silent',
        })
      ).outputFiles[0].text;
    const code = BUNDLES.find((b) => b.key === 'simd')?.code ?? '';
    expect(await bundle(code)).toContain(wasm);
    expect((await sizes()).get('simd')).toBeGreaterThan(4000);
    expect(await bundle("import { transformPoints } from 'raymath/batch'; console.log(transformPoints(new Float32Array(3), [1, 2, 3], [1]));")).not.toContain(
      wasm,
    );
    expect(await bundle("import { mat4 } from 'raymath'; console.log(mat4.multiply(new Float32Array(16), [1], [1]));")).not.toContain(wasm);
  }, 60_000);

  it('type-checks an ESM and a CommonJS consumer against the packed types (tsc, module nodenext)', () => {
    writeFileSync(
      join(consumer, 'tsconfig.json'),
      JSON.stringify(
        {
          compilerOptions: {
            target: 'es2022',
            lib: ['es2022'],
            module: 'nodenext',
            moduleResolution: 'nodenext',
            strict: true,
            noEmit: true,
            types: [],
            skipLibCheck: false,
          },
          files: ['consumer-esm.mts', 'consumer-cjs.cts'],
        },
        null,
        2,
      ),
    );
    writeFileSync(
      join(consumer, 'consumer-esm.mts'),
      [
        "import { AABB, Mat4, OBB, Ray, Vec3, mat4, type ReadonlyNumArray } from 'raymath';",
        "import { cross, normalize } from 'raymath/vec3';",
        "import { intersectRay } from 'raymath/aabb';",
        'const a: Vec3 = new Vec3(1, 2, 3);',
        'const c: Float32Array = cross(new Float32Array(3), a, [0, 1, 0]);',
        'const n: number[] = normalize([0, 0, 0], c);',
        'const m: Mat4 = new Mat4();',
        'const inv: Float32Array | null = mat4.invert(new Float32Array(16), m);',
        'const t: number = intersectRay(new AABB([0, 0, 0], [1, 1, 1]), new Ray([0.5, 0.5, 5], [0, 0, -1]));',
        'const hit: boolean = new OBB().intersects(new OBB([0.5, 0, 0]));',
        'const r: ReadonlyNumArray = n;',
        '// @ts-expect-error cross takes an output and two inputs',
        'cross(a);',
        'export { inv, t, hit, r };',
      ].join('\n'),
    );
    writeFileSync(
      join(consumer, 'consumer-cjs.cts'),
      [
        "import raymath = require('raymath');",
        "import vec3 = require('raymath/vec3');",
        'const a: raymath.Vec3 = new raymath.Vec3(1, 2, 3);',
        'const c: Float32Array = vec3.cross(new Float32Array(3), a, [0, 1, 0]);',
        'const q: raymath.Quat = new raymath.Quat();',
        '// @ts-expect-error lengthSq takes a vector, not a string',
        "vec3.lengthSq('abc');",
        'export = { c, q };',
      ].join('\n'),
    );
    const r = run(bin('tsc'), ['-p', 'tsconfig.json'], consumer);
    expect(`${r.stdout}${r.stderr}`).toBe('');
    expect(r.code).toBe(0);
  }, 60_000);

  it('publint reports nothing (strict)', () => {
    const r = run(bin('publint'), [join(consumer, 'node_modules', 'raymath'), '--pack', 'false', '--strict'], root);
    expect(r.code, r.stdout + r.stderr).toBe(0);
    expect(r.stdout).toContain('All good!');
  }, 60_000);

  it('@arethetypeswrong/cli reports no problem for any entry under node10, node16 (ESM and CJS) and bundlers', () => {
    // to a file, not a pipe: attw exits (code 1 on any problem) before a large piped write drains
    const file = join(work, 'attw.json');
    const fd = openSync(file, 'w');
    let code = 0;
    try {
      execFileSync(bin('attw'), [tarball, '--format', 'json'], { cwd: root, env: cleanEnv(), stdio: ['ignore', fd, 'pipe'] });
    } catch (e) {
      code = (e as { status?: number }).status ?? 1;
    } finally {
      closeSync(fd);
    }
    const report = JSON.parse(readFileSync(file, 'utf8')) as { problems?: Record<string, unknown[]> };
    // node10 ignores "exports": the subpaths resolve there through "typesVersions"
    expect(Object.values(report.problems ?? {}).flat()).toEqual([]);
    expect(code).toBe(0);
  }, 60_000);
});

// keep the package test honest about where it ran: the tarball must exist while the tests run
it('packed a tarball', () => {
  expect(existsSync(tarball)).toBe(true);
});
