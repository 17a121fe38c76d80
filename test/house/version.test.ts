import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { root } from '../../scripts/modules.js';

describe('the version', () => {
  it("package.json's version is the one the CHANGELOG's newest section names (`## 0.3.0` or `## Unreleased (0.3.0)`)", () => {
    const changelog = readFileSync(join(root, 'CHANGELOG.md'), 'utf8');
    const heading = /^## (?:Unreleased \((\d+\.\d+\.\d+)\)|(\d+\.\d+\.\d+))\s*$/m.exec(changelog);
    expect(heading, 'CHANGELOG.md has no version heading').not.toBeNull();
    const version = (JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { version: string }).version;
    expect(version).toBe(heading?.[1] ?? heading?.[2]);
  });
});
