/**
 * The package as a git install gives it, before it is published: a clean clone of this repository's
 * HEAD (no dist/) installed into a fresh project by `npm install git+file://<clone>`. npm installs
 * the clone's dependencies and runs its `prepare` script (the build) before packing it, so the
 * installed package has dist/ and imports from Node ESM and CommonJS. Then README's directory
 * install: `npm ci` in the clone (which builds), `npm install <the clone's path>` (a link).
 * Uncommitted changes are not in the clone: the test checks what HEAD holds.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

/** The environment without the variables `npm test` sets for its own script. */
function cleanEnv(): NodeJS.ProcessEnv {
  const env: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) if (!k.startsWith('npm_') && k !== 'NODE_OPTIONS') env[k] = v;
  return env;
}

function mustRun(cmd: string, args: string[], cwd: string): string {
  try {
    return execFileSync(cmd, args, { cwd, env: cleanEnv(), encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 64 << 20 });
  } catch (e) {
    const err = e as { status?: number; stdout?: string; stderr?: string };
    throw new Error(`${cmd} ${args.join(' ')} exited ${err.status}\n${err.stdout ?? ''}\n${err.stderr ?? ''}`);
  }
}

let work: string;
let clone: string;
let consumer: string;

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), 'raymath-git-'));
  clone = join(work, 'raymath');
  mustRun('git', ['clone', '--quiet', root, clone], work);
  consumer = join(work, 'consumer');
  mkdirSync(consumer);
  writeFileSync(join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true, type: 'module' }, null, 2));
  // --prefer-offline: the clone's development dependencies come from npm's cache when it has them
  mustRun('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', `git+${pathToFileURL(clone).href}`], consumer);
}, 300_000);

afterAll(() => {
  if (work !== undefined) rmSync(work, { recursive: true, force: true });
});

describe('npm install git+file://<a clean clone>', () => {
  it('starts from a checkout without dist/ and installs a package with the ESM, CommonJS and type builds (prepare ran)', () => {
    expect(existsSync(join(clone, 'dist'))).toBe(false);
    const pkg = join(consumer, 'node_modules', 'raymath');
    for (const f of [
      'dist/esm/index.js',
      'dist/esm/core/vec3.js',
      'dist/cjs/index.js',
      'dist/cjs/package.json',
      'dist/types/index.d.ts',
      'dist/raymath.iife.min.js',
    ]) {
      expect(existsSync(join(pkg, f)), f).toBe(true);
    }
    const version = (JSON.parse(readFileSync(join(pkg, 'package.json'), 'utf8')) as { version: string }).version;
    expect(version).toBe((JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { version: string }).version);
    // installed as a packed copy (the `files` list), not a link to the clone
    expect(existsSync(join(pkg, 'src'))).toBe(false);
  });

  it("imports from Node ESM: import { Vec3, vec3 } from 'raymath' and import { cross } from 'raymath/vec3'", () => {
    writeFileSync(
      join(consumer, 'esm.mjs'),
      [
        "import { Vec3, vec3 } from 'raymath';",
        "import { cross } from 'raymath/vec3';",
        'const c = cross(new Vec3(), [1, 0, 0], [0, 1, 0]);',
        'console.log(JSON.stringify({ c: Array.from(c), isVec3: c instanceof Vec3, same: vec3.cross === cross }));',
      ].join('\n'),
    );
    expect(JSON.parse(mustRun('node', ['esm.mjs'], consumer))).toEqual({ c: [0, 0, 1], isVec3: true, same: true });
  }, 60_000);

  it("requires from Node CommonJS: require('raymath') and require('raymath/vec3')", () => {
    writeFileSync(
      join(consumer, 'cjs.cjs'),
      [
        "const raymath = require('raymath');",
        "const { cross } = require('raymath/vec3');",
        'const c = cross(new raymath.Vec3(), [1, 0, 0], [0, 1, 0]);',
        'console.log(JSON.stringify({ c: Array.from(c), isVec3: c instanceof raymath.Vec3, same: raymath.vec3.cross === cross }));',
      ].join('\n'),
    );
    expect(JSON.parse(mustRun('node', ['cjs.cjs'], consumer))).toEqual({ c: [0, 0, 1], isVec3: true, same: true });
  }, 60_000);
});

describe('npm install <path of a clone> after npm ci in it (README)', () => {
  it('links the clone, whose build npm ci made, and imports from Node ESM', () => {
    mustRun('npm', ['ci', '--no-audit', '--no-fund', '--prefer-offline'], clone);
    expect(existsSync(join(clone, 'dist', 'esm', 'index.js'))).toBe(true);
    const linked = join(work, 'linked');
    mkdirSync(linked);
    writeFileSync(join(linked, 'package.json'), JSON.stringify({ name: 'linked', version: '1.0.0', private: true, type: 'module' }, null, 2));
    mustRun('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', clone], linked);
    writeFileSync(
      join(linked, 'esm.mjs'),
      "import { cross } from 'raymath/vec3';\nconsole.log(JSON.stringify(Array.from(cross([0, 0, 0], [1, 0, 0], [0, 1, 0]))));\n",
    );
    expect(JSON.parse(mustRun('node', ['esm.mjs'], linked))).toEqual([0, 0, 1]);
  }, 300_000);
});
