/**
 * raymath: the mathematics of 3D rendering — vectors, points, normals, rays, bounding boxes,
 * transforms and quaternions. Float32Array storage, double arithmetic, rounded once on store.
 *
 * This entry exports the classes and every module as a namespace. A bundle that imports from
 * here keeps every function of each namespace it touches; import from the subpaths
 * (`raymath/vec3`, `raymath/mat4`, …) to ship only the functions you call.
 *
 * Generated from src/modules.json by scripts/modules.ts (`npm run sync`): do not edit.
 * @module raymath
 */
export { Vec3 } from './core/vec3.js';
export { Mat3 } from './core/mat3.js';
export { Mat4 } from './core/mat4.js';
export { Quat } from './core/quat.js';
export { Ray } from './geometry/ray.js';
export { AABB } from './geometry/aabb.js';
export { OBB } from './geometry/obb.js';
export { Sphere } from './geometry/sphere.js';
export { Frustum } from './geometry/frustum.js';
export { AnimatedTransform } from './motion/animate.js';
export { MeshBVH, BoxBVH } from './accel/bvh.js';

export type { NumArray, ReadonlyNumArray } from './core/scalar.js';
export type { JSONNumber } from './core/serialize.js';
export type { DepthConvention } from './core/mat4.js';
export type { EulerOrder } from './core/quat.js';
export type { NormalWeighting } from './geometry/meshnormals.js';
export type { RayLike, MutableRayLike, RayDifferentialLike, MutableRayDifferentialLike, PinholeCamera } from './geometry/ray.js';
export type { AABBLike, MutableAABBLike } from './geometry/aabb.js';
export type { OBBLike, MutableOBBLike } from './geometry/obb.js';
export type { SphereLike, MutableSphereLike, SphereJSON } from './geometry/sphere.js';
export type { FrustumLike, MutableFrustumLike, FrustumJSON } from './geometry/frustum.js';
export type { SimdArena } from './kernels/simd.js';
export type { BVHOptions, BVHData } from './accel/bvh.js';
export { EPSILON, approxEquals, toRadians, toDegrees } from './core/scalar.js';

export * as vec3 from './core/vec3.js';
export * as mat3 from './core/mat3.js';
export * as mat4 from './core/mat4.js';
export * as quat from './core/quat.js';
export * as coords from './core/coords.js';
export * as vec4 from './core/vec4.js';
export * as normals from './geometry/meshnormals.js';
export * as ray from './geometry/ray.js';
export * as aabb from './geometry/aabb.js';
export * as obb from './geometry/obb.js';
export * as triangle from './geometry/triangle.js';
export * as plane from './geometry/plane.js';
export * as sphere from './geometry/sphere.js';
export * as frustum from './geometry/frustum.js';
export * as animate from './motion/animate.js';
export * as batch from './kernels/batch.js';
export * as simd from './kernels/simd.js';
export * as bvh from './accel/bvh.js';
export * as chapter from './chapter/chapter.js';
