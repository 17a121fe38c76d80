/** Every benchmark family, in the order the table and the chart show them. */
import type { Family } from './family.js';
import { vec3Family } from './vec3.js';
import { basisFamily } from './basis.js';
import { mat4Family } from './mat4.js';
import { normalFamily } from './normal.js';
import { quatFamily } from './quat.js';
import { aabbFamily } from './aabb.js';
import { obbFamily } from './obb.js';
import { animateFamily } from './animate.js';
import { batchFamily } from './batch.js';
import { eulerFamily } from './euler.js';
import { depthFamily } from './depth.js';
import { largeWorldFamily } from './largeworld.js';
import { triangleFamily } from './triangle.js';
import { simdFamily } from './simd.js';
import { cullingFamily } from './culling.js';
import { bvhFamily } from './bvh.js';

export const FAMILIES: readonly Family[] = [
  vec3Family,
  mat4Family,
  quatFamily,
  aabbFamily,
  obbFamily,
  batchFamily,
  simdFamily,
  basisFamily,
  normalFamily,
  eulerFamily,
  animateFamily,
  depthFamily,
  largeWorldFamily,
  cullingFamily,
  triangleFamily,
  bvhFamily,
];
