/**
 * The bundle sizes that README's size table shows: which bundles, and how one is measured (esbuild,
 * minified ESM, and its gzip size). test/package/pack.test.ts measures them on the packed and
 * installed package and compares them with the committed record, docs/bench/sizes.json;
 * `npm run sizes` runs that test with RAYMATH_SIZES=write, which rewrites the record instead.
 * The record also holds every value export of every public subpath bundled alone
 * ({@link measureFunctions}): its size and the classes it ships, so that a function which
 * constructs no class is seen to ship none. scripts/readme.ts renders the record into README.
 */
import { build, version as esbuildVersion } from 'esbuild';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { readModules, root } from './modules.js';

export interface SizeRecord {
  key: string;
  what: string;
  bytes: number;
  gzip: number;
}
/** One export of one subpath bundled alone: `key` is `<subpath>.<export>`; `classes` the classes in its bundle. */
export interface FunctionSize {
  key: string;
  bytes: number;
  gzip: number;
  classes: string[];
}
export interface SizeFile {
  esbuild: string;
  bundles: SizeRecord[];
  functions: FunctionSize[];
}

export const SIZES_FILE = 'docs/bench/sizes.json';

const peerVersion = (name: string): string =>
  (JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')) as { version: string }).version;

/**
 * The measured bundles, in the table's order. `from`: resolve imports from the consumer project
 * that installed the tarball, or from this repository (gl-matrix is a dev dependency here).
 * The `<script>` bundle is the installed dist/raymath.iife.min.js itself (`file`).
 */
export const BUNDLES: { key: string; what: string; code?: string; file?: string; from: 'consumer' | 'root' }[] = [
  {
    key: 'vec3.cross',
    what: "`import { cross } from 'raymath/vec3'`",
    code: "import { cross } from 'raymath/vec3'; console.log(cross(new Float32Array(3), [1, 0, 0], [0, 1, 0]));",
    from: 'consumer',
  },
  {
    key: 'mat4.multiply',
    what: "`import { multiply } from 'raymath/mat4'`",
    code: "import { multiply } from 'raymath/mat4'; console.log(multiply(new Float32Array(16), [1], [1]));",
    from: 'consumer',
  },
  {
    key: 'namespace',
    what: "`import { mat4 } from 'raymath'` (the namespace, one function used)",
    code: "import { mat4 } from 'raymath'; console.log(mat4.multiply(new Float32Array(16), [1], [1]));",
    from: 'consumer',
  },
  {
    key: 'everything',
    what: "`import * as raymath from 'raymath'` (everything)",
    code: "import * as raymath from 'raymath'; console.log(raymath);",
    from: 'consumer',
  },
  {
    key: 'simd',
    what: "`import { createArena, transformPoints } from 'raymath/simd'` (its WebAssembly inline)",
    code: "import { createArena, transformPoints } from 'raymath/simd'; const a = createArena(6); console.log(transformPoints(a.alloc(3), a.alloc(3), [1]));",
    from: 'consumer',
  },
  { key: 'iife', what: '`dist/raymath.iife.min.js` (everything, global `raymath`)', file: 'node_modules/raymath/dist/raymath.iife.min.js', from: 'consumer' },
  {
    key: 'gl-matrix',
    what: `gl-matrix ${peerVersion('gl-matrix')}, \`import { mat4 } from 'gl-matrix'\`, one function used`,
    code: "import { mat4 } from 'gl-matrix'; console.log(mat4.multiply(new Float32Array(16), [1], [1]));",
    from: 'root',
  },
];

/**
 * The exports that construct a class and so ship it (the class each one constructs). Every other
 * export that is not itself a class must bundle without any class (test/package/pack.test.ts).
 */
export const CONSTRUCTS: Record<string, string> = {
  'aabb.create': 'AABB',
  'obb.create': 'OBB',
  'sphere.create': 'Sphere',
  'frustum.create': 'Frustum',
  'simd.createArena': 'Arena',
  'chapter.animateAABB': 'AnimatedTransform',
  'bvh.fromTriangles': 'MeshBVH',
  'bvh.fromBoxes': 'BoxBVH',
  'bvh.fromData': 'MeshBVH',
};

/** The function README's size table shows for each subpath (the others are in the record). */
export const README_FUNCTIONS: Record<string, string> = {
  vec3: 'cross',
  mat3: 'invert',
  mat4: 'lookAt',
  quat: 'slerp',
  coords: 'sphericalToCartesian',
  vec4: 'transformMat4',
  normals: 'vertexNormals',
  ray: 'fromNDC',
  aabb: 'intersectRay',
  obb: 'intersects',
  triangle: 'intersectRay',
  plane: 'transform',
  sphere: 'fromPoints',
  frustum: 'fromMatrix',
  animate: 'AnimatedTransform',
  batch: 'transformPoints',
  simd: 'transformPoints',
  bvh: 'intersectRay',
  chapter: 'crossProduct',
};

/**
 * The classes a bundle declares (built with its names kept): `class X`, or `X = class` for the
 * form esbuild writes; an unnamed class is `(anonymous)`. The names are the source's: esbuild's
 * `_` prefix goes, and its numeric suffix too unless the name is one of `known` (`Vec3`, `Mat3`, …).
 * Sorted, without repeats.
 */
export function classNames(text: string, known: readonly string[]): string[] {
  const names = new Set<string>();
  for (const m of text.matchAll(/\bclass\b\s*([\w$]*)\s*(?:extends\b|\{)/g)) {
    const assigned = /([\w$]+)\s*=\s*$/.exec(text.slice(Math.max(0, (m.index ?? 0) - 80), m.index));
    const name = (m[1] !== '' ? m[1] : (assigned?.[1] ?? '(anonymous)')).replace(/^_+/, '');
    names.add(known.includes(name) ? name : name.replace(/(\D)\d+$/, '$1'));
  }
  return [...names].sort();
}

/** Minified size and gzip size of a text. */
export function sizeOf(key: string, what: string, text: string): SizeRecord {
  return { key, what, bytes: Buffer.byteLength(text), gzip: gzipSync(text).length };
}

/** Bundles `code` with esbuild (bundle, minify, ESM), resolving imports from `resolveDir`, and measures it. */
export async function bundleSize(key: string, what: string, code: string, resolveDir: string): Promise<SizeRecord> {
  const result = await build({
    stdin: { contents: code, resolveDir, loader: 'js' },
    bundle: true,
    minify: true,
    format: 'esm',
    write: false,
    logLevel: 'silent',
  });
  return sizeOf(key, what, result.outputFiles[0].text);
}

/** Measures every bundle of {@link BUNDLES} and every export ({@link measureFunctions}); `consumer` has the packed tarball installed. */
export async function measureSizes(consumer: string): Promise<SizeFile> {
  const bundles: SizeRecord[] = [];
  for (const b of BUNDLES) {
    const dir = b.from === 'consumer' ? consumer : root;
    bundles.push(b.file !== undefined ? sizeOf(b.key, b.what, readFileSync(join(dir, b.file), 'utf8')) : await bundleSize(b.key, b.what, b.code ?? '', dir));
  }
  return { esbuild: esbuildVersion, bundles, functions: await measureFunctions(consumer) };
}

/** The value exports of `raymath/<name>` as installed in `consumer` (from esbuild's metafile), sorted. */
export async function exportsOf(name: string, consumer: string): Promise<string[]> {
  const result = await build({
    stdin: { contents: `export * from 'raymath/${name}';`, resolveDir: consumer, loader: 'js' },
    bundle: true,
    format: 'esm',
    write: false,
    metafile: true,
    logLevel: 'silent',
  });
  return Object.values(result.metafile.outputs)
    .flatMap((o) => o.exports)
    .sort();
}

/** The bundle of one import, minified (`text`) and with its names kept (`named`, to find classes). */
export async function bundleOne(name: string, fn: string, consumer: string): Promise<{ text: string; named: string }> {
  const contents = `import { ${fn} } from 'raymath/${name}'; console.log(${fn});`;
  const options = {
    stdin: { contents, resolveDir: consumer, loader: 'js' as const },
    bundle: true,
    format: 'esm' as const,
    write: false as const,
    logLevel: 'silent' as const,
  };
  const [min, kept] = await Promise.all([build({ ...options, minify: true }), build({ ...options, minifySyntax: true, minifyWhitespace: true })]);
  return { text: min.outputFiles[0].text, named: kept.outputFiles[0].text };
}

/**
 * Every value export of every public subpath (src/modules.json), each bundled alone from the
 * installed package (esbuild, minified ESM), with the classes its bundle declares.
 */
export async function measureFunctions(consumer: string): Promise<FunctionSize[]> {
  const modules = readModules().modules;
  const known = modules.flatMap((m) => m.classes);
  const jobs: { name: string; fn: string }[] = [];
  for (const m of modules) for (const fn of await exportsOf(m.name, consumer)) jobs.push({ name: m.name, fn });
  const out: FunctionSize[] = new Array(jobs.length);
  let next = 0;
  // a few builds at a time: esbuild's service runs them in parallel
  const worker = async (): Promise<void> => {
    while (next < jobs.length) {
      const i = next++;
      const { name, fn } = jobs[i];
      const { text, named } = await bundleOne(name, fn, consumer);
      out[i] = { key: `${name}.${fn}`, bytes: Buffer.byteLength(text), gzip: gzipSync(text).length, classes: classNames(named, known) };
    }
  };
  await Promise.all(Array.from({ length: 4 }, worker));
  return out;
}

export function readSizes(): SizeFile {
  return JSON.parse(readFileSync(join(root, SIZES_FILE), 'utf8')) as SizeFile;
}
