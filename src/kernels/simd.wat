;; raymath/simd: the batch kernels of src/kernels/batch.ts as WebAssembly SIMD, two elements per
;; step in f64x2 lanes (double arithmetic, rounded once to float32 on store), so each result is
;; bit for bit the JS kernel's. Assembled by scripts/wasm.ts (`npm run build:wasm`) into
;; src/kernels/simd-module.ts; test/kernels/simd.test.ts fails when that module is stale.
;;
;; Every kernel mirrors its batch.ts counterpart ("keep in sync with batch.<name>", marked at the
;; batch.ts end too, each naming its agreement test in test/kernels/simd.test.ts): the same
;; operations in the same order, so the roundings are the same. A JS ternary `a < b ? a : b` is
;; `f64x2.pmin b a` and `a < b ? b : a` is `f64x2.pmax a b` (the pseudo-min/max are exactly those
;; ternaries, NaN and signed zeros included). The steps a change of batch.ts must be mirrored in
;; are isolated and marked: the one rounding per result (`f32x4.demote_f64x2_zero` just before each
;; store, and $storeBox0/1), the tightest rounding of box bounds before it (`(; tightest box ;)`
;; and `(; beyond float32 ;)`, constants written by the caller from geometry/boxbound.ts), the far
;; pad of the slab test (`(; far pad ;)`, on the far distances and on tMax, its value written by
;; the caller from aabb.RAY_FAR_PAD) and the clamp of a hit to tMax, the w = 0 rule ($atInfinity),
;; the empty/unbounded box tests and the NaN-ray test. Small helpers are written out inline in the
;; loops: V8 does not inline calls.
;;
;; Memory (imported, fixed size, never grown): bytes [0, 1024) are the scratch area written by
;; the caller (src/kernels/simd.ts) before each call, elements live from byte 1024 on.
;;   0 .. 127   16 doubles in: the matrix m[0..15], or the ray
;;              (ox oy oz dx dy dz tMax, then RAY_FAR_PAD at double 8)
;;   128 .. 383 16 splats (f64x2) made from them at entry: $S(k) at 128 + 16k
;;   384 ..     constant splats: +Infinity 384, sign mask 400 (normals), far pad 416,
;;              ray splats ox 448 oy 464 oz 480 ix 496 iy 512 iz 528 tMax 544 tMax·pad 560
;;   cullBoxes uses 0..927 its own way (see there)
;;   960 .. 983 the box rounding's constants AFFINE_SUM_ERROR, F32_STEP, FLOAT32_TINY as doubles
;;              (geometry/boxbound.ts's, written by the caller once, at instantiation)
;; V8 rematerializes loop-invariant splats and constants inside loops, so most loops read them
;; from memory; transformBoxes, whose loop needs more of them, keeps them in locals (read from
;; memory in the loop, they were all loaded at its top and spilled each iteration). Pointers are
;; byte offsets; n is the element count.
(module
  (import "env" "memory" (memory 1))
  ;; the JS cold path for one box with an infinite or NaN side (geometry/boxbound.boundUnbounded):
  ;; (input byte offset, output byte offset)
  (import "env" "unbounded" (func $unbounded (param i32 i32)))
  ;; the JS cold path for one box with an undecided bound (geometry/boxbound.boundAffineTight):
  ;; (input byte offset, output byte offset)
  (import "env" "tight" (func $tight (param i32 i32)))

  ;; 16 splats of the 16 doubles at 0..127
  (func $splat16
    (local $k i32)
    (loop $L
      (v128.store offset=128
        (i32.shl (local.get $k) (i32.const 4))
        (v128.load64_splat (i32.shl (local.get $k) (i32.const 3))))
      (br_if $L (i32.lt_u (local.tee $k (i32.add (local.get $k) (i32.const 1))) (i32.const 16)))))

  ;; keep in sync with src/kernels/batch.ts:transformPoints (affine test, w = 0 rule); checked bit for
  ;; bit by test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  (func (export "transformPoints") (param $pa i32) (param $oa i32) (param $n i32)
    (local $pb i32) (local $ob i32) (local $two i32)
    (local $x v128) (local $y v128) (local $z v128) (local $w v128) (local $w0 v128)
    (local $tx v128) (local $ty v128) (local $tz v128)
    (local $fx v128) (local $fy v128) (local $fz v128) (local $f v128)
    (call $splat16)
    (if (i32.eqz (local.get $n)) (then (return)))
    (if (i32.and
          (i32.and (f64.eq (f64.load offset=24 (i32.const 0)) (f64.const 0))
                   (f64.eq (f64.load offset=56 (i32.const 0)) (f64.const 0)))
          (i32.and (f64.eq (f64.load offset=88 (i32.const 0)) (f64.const 0))
                   (f64.eq (f64.load offset=120 (i32.const 0)) (f64.const 1))))
      (then
        (loop $A
          (local.set $two (i32.ge_s (local.get $n) (i32.const 2)))
          (local.set $pb (select (i32.add (local.get $pa) (i32.const 12)) (local.get $pa) (local.get $two)))
          (local.set $ob (select (i32.add (local.get $oa) (i32.const 12)) (local.get $oa) (local.get $two)))
          (local.set $x (f64x2.promote_low_f32x4 (v128.load32_lane 1 (local.get $pb) (v128.load32_zero (local.get $pa)))))
          (local.set $y (f64x2.promote_low_f32x4 (v128.load32_lane offset=4 1 (local.get $pb) (v128.load32_zero offset=4 (local.get $pa)))))
          (local.set $z (f64x2.promote_low_f32x4 (v128.load32_lane offset=8 1 (local.get $pb) (v128.load32_zero offset=8 (local.get $pa)))))
          (local.set $fx (f32x4.demote_f64x2_zero
            (f64x2.add (f64x2.add (f64x2.add
              (f64x2.mul (v128.load offset=128 (i32.const 0)) (local.get $x))
              (f64x2.mul (v128.load offset=192 (i32.const 0)) (local.get $y)))
              (f64x2.mul (v128.load offset=256 (i32.const 0)) (local.get $z)))
              (v128.load offset=320 (i32.const 0)))))
          (local.set $fy (f32x4.demote_f64x2_zero
            (f64x2.add (f64x2.add (f64x2.add
              (f64x2.mul (v128.load offset=144 (i32.const 0)) (local.get $x))
              (f64x2.mul (v128.load offset=208 (i32.const 0)) (local.get $y)))
              (f64x2.mul (v128.load offset=272 (i32.const 0)) (local.get $z)))
              (v128.load offset=336 (i32.const 0)))))
          (local.set $fz (f32x4.demote_f64x2_zero
            (f64x2.add (f64x2.add (f64x2.add
              (f64x2.mul (v128.load offset=160 (i32.const 0)) (local.get $x))
              (f64x2.mul (v128.load offset=224 (i32.const 0)) (local.get $y)))
              (f64x2.mul (v128.load offset=288 (i32.const 0)) (local.get $z)))
              (v128.load offset=352 (i32.const 0)))))
          (v128.store32_lane 0 (local.get $oa) (local.get $fx))
          (v128.store32_lane offset=4 0 (local.get $oa) (local.get $fy))
          (v128.store32_lane offset=8 0 (local.get $oa) (local.get $fz))
          (v128.store32_lane 1 (local.get $ob) (local.get $fx))
          (v128.store32_lane offset=4 1 (local.get $ob) (local.get $fy))
          (v128.store32_lane offset=8 1 (local.get $ob) (local.get $fz))
          (local.set $pa (i32.add (local.get $pa) (i32.const 24)))
          (local.set $oa (i32.add (local.get $oa) (i32.const 24)))
          (br_if $A (i32.gt_s (local.tee $n (i32.sub (local.get $n) (i32.const 2))) (i32.const 0))))
        (return)))
    (loop $P
      (local.set $two (i32.ge_s (local.get $n) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 12)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 12)) (local.get $oa) (local.get $two)))
      (local.set $x (f64x2.promote_low_f32x4 (v128.load32_lane 1 (local.get $pb) (v128.load32_zero (local.get $pa)))))
      (local.set $y (f64x2.promote_low_f32x4 (v128.load32_lane offset=4 1 (local.get $pb) (v128.load32_zero offset=4 (local.get $pa)))))
      (local.set $z (f64x2.promote_low_f32x4 (v128.load32_lane offset=8 1 (local.get $pb) (v128.load32_zero offset=8 (local.get $pa)))))
      (local.set $w
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=176 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=240 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=304 (i32.const 0)) (local.get $z)))
          (v128.load offset=368 (i32.const 0))))
      (local.set $tx
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=128 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=192 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=256 (i32.const 0)) (local.get $z)))
          (v128.load offset=320 (i32.const 0))))
      (local.set $ty
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=144 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=208 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=272 (i32.const 0)) (local.get $z)))
          (v128.load offset=336 (i32.const 0))))
      (local.set $tz
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=160 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=224 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=288 (i32.const 0)) (local.get $z)))
          (v128.load offset=352 (i32.const 0))))
      (local.set $fx (f64x2.div (local.get $tx) (local.get $w)))
      (local.set $fy (f64x2.div (local.get $ty) (local.get $w)))
      (local.set $fz (f64x2.div (local.get $tz) (local.get $w)))
      (local.set $w0 (f64x2.eq (local.get $w) (v128.const f64x2 0 0)))
      (if (v128.any_true (local.get $w0))
        (then
          (local.set $fx (v128.bitselect (call $atInfinity (local.get $tx)) (local.get $fx) (local.get $w0)))
          (local.set $fy (v128.bitselect (call $atInfinity (local.get $ty)) (local.get $fy) (local.get $w0)))
          (local.set $fz (v128.bitselect (call $atInfinity (local.get $tz)) (local.get $fz) (local.get $w0)))))
      (local.set $f (f32x4.demote_f64x2_zero (local.get $fx)))
      (v128.store32_lane 0 (local.get $oa) (local.get $f))
      (v128.store32_lane 1 (local.get $ob) (local.get $f))
      (local.set $f (f32x4.demote_f64x2_zero (local.get $fy)))
      (v128.store32_lane 0 (i32.add (local.get $oa) (i32.const 4)) (local.get $f))
      (v128.store32_lane 1 (i32.add (local.get $ob) (i32.const 4)) (local.get $f))
      (local.set $f (f32x4.demote_f64x2_zero (local.get $fz)))
      (v128.store32_lane 0 (i32.add (local.get $oa) (i32.const 8)) (local.get $f))
      (v128.store32_lane 1 (i32.add (local.get $ob) (i32.const 8)) (local.get $f))
      (local.set $pa (i32.add (local.get $pa) (i32.const 24)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 24)))
      (br_if $P (i32.gt_s (local.tee $n (i32.sub (local.get $n) (i32.const 2))) (i32.const 0)))))

  ;; the w = 0 rule of batch.transformPoints: `t === 0 ? 0 : t * Infinity` (keep in sync)
  (func $atInfinity (param $t v128) (result v128)
    (v128.bitselect
      (v128.const f64x2 0 0)
      (f64x2.mul (local.get $t) (v128.const f64x2 inf inf))
      (f64x2.eq (local.get $t) (v128.const f64x2 0 0))))

  ;; keep in sync with src/kernels/batch.ts:transformVectors; checked bit for bit by
  ;; test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  (func (export "transformVectors") (param $pa i32) (param $oa i32) (param $n i32)
    (local $pb i32) (local $ob i32) (local $two i32)
    (local $x v128) (local $y v128) (local $z v128)
    (local $fx v128) (local $fy v128) (local $fz v128)
    (call $splat16)
    (if (i32.eqz (local.get $n)) (then (return)))
    (loop $V
      (local.set $two (i32.ge_s (local.get $n) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 12)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 12)) (local.get $oa) (local.get $two)))
      (local.set $x (f64x2.promote_low_f32x4 (v128.load32_lane 1 (local.get $pb) (v128.load32_zero (local.get $pa)))))
      (local.set $y (f64x2.promote_low_f32x4 (v128.load32_lane offset=4 1 (local.get $pb) (v128.load32_zero offset=4 (local.get $pa)))))
      (local.set $z (f64x2.promote_low_f32x4 (v128.load32_lane offset=8 1 (local.get $pb) (v128.load32_zero offset=8 (local.get $pa)))))
      (local.set $fx (f32x4.demote_f64x2_zero
        (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=128 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=192 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=256 (i32.const 0)) (local.get $z)))))
      (local.set $fy (f32x4.demote_f64x2_zero
        (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=144 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=208 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=272 (i32.const 0)) (local.get $z)))))
      (local.set $fz (f32x4.demote_f64x2_zero
        (f64x2.add (f64x2.add
          (f64x2.mul (v128.load offset=160 (i32.const 0)) (local.get $x))
          (f64x2.mul (v128.load offset=224 (i32.const 0)) (local.get $y)))
          (f64x2.mul (v128.load offset=288 (i32.const 0)) (local.get $z)))))
      (v128.store32_lane 0 (local.get $oa) (local.get $fx))
      (v128.store32_lane offset=4 0 (local.get $oa) (local.get $fy))
      (v128.store32_lane offset=8 0 (local.get $oa) (local.get $fz))
      (v128.store32_lane 1 (local.get $ob) (local.get $fx))
      (v128.store32_lane offset=4 1 (local.get $ob) (local.get $fy))
      (v128.store32_lane offset=8 1 (local.get $ob) (local.get $fz))
      (local.set $pa (i32.add (local.get $pa) (i32.const 24)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 24)))
      (br_if $V (i32.gt_s (local.tee $n (i32.sub (local.get $n) (i32.const 2))) (i32.const 0)))))

  ;; keep in sync with src/kernels/batch.ts:transformNormals (cofactor columns, sign of det, s > 0
  ;; rule); checked bit for bit by test/kernels/simd.test.ts "simd transforms equal the batch kernels bit for bit"
  (func (export "transformNormals") (param $pa i32) (param $oa i32) (param $n i32)
    (local $pb i32) (local $ob i32) (local $two i32)
    (local $a0 f64) (local $a1 f64) (local $a2 f64) (local $b0 f64) (local $b1 f64) (local $b2 f64)
    (local $c0 f64) (local $c1 f64) (local $c2 f64) (local $k0 f64) (local $k1 f64) (local $k2 f64)
    (local $x v128) (local $y v128) (local $z v128) (local $u v128) (local $v v128) (local $w v128) (local $s v128) (local $f v128)
    (local.set $a0 (f64.load offset=0 (i32.const 0)))
    (local.set $a1 (f64.load offset=8 (i32.const 0)))
    (local.set $a2 (f64.load offset=16 (i32.const 0)))
    (local.set $b0 (f64.load offset=32 (i32.const 0)))
    (local.set $b1 (f64.load offset=40 (i32.const 0)))
    (local.set $b2 (f64.load offset=48 (i32.const 0)))
    (local.set $c0 (f64.load offset=64 (i32.const 0)))
    (local.set $c1 (f64.load offset=72 (i32.const 0)))
    (local.set $c2 (f64.load offset=80 (i32.const 0)))
    ;; columns of the cofactor matrix b×c, c×a, a×b, as splats $S(0..8) = k0 k1 k2 l0 l1 l2 p0 p1 p2
    (local.set $k0 (f64.sub (f64.mul (local.get $b1) (local.get $c2)) (f64.mul (local.get $b2) (local.get $c1))))
    (local.set $k1 (f64.sub (f64.mul (local.get $b2) (local.get $c0)) (f64.mul (local.get $b0) (local.get $c2))))
    (local.set $k2 (f64.sub (f64.mul (local.get $b0) (local.get $c1)) (f64.mul (local.get $b1) (local.get $c0))))
    (v128.store offset=128 (i32.const 0) (f64x2.splat (local.get $k0)))
    (v128.store offset=144 (i32.const 0) (f64x2.splat (local.get $k1)))
    (v128.store offset=160 (i32.const 0) (f64x2.splat (local.get $k2)))
    (v128.store offset=176 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $c1) (local.get $a2)) (f64.mul (local.get $c2) (local.get $a1)))))
    (v128.store offset=192 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $c2) (local.get $a0)) (f64.mul (local.get $c0) (local.get $a2)))))
    (v128.store offset=208 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $c0) (local.get $a1)) (f64.mul (local.get $c1) (local.get $a0)))))
    (v128.store offset=224 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $a1) (local.get $b2)) (f64.mul (local.get $a2) (local.get $b1)))))
    (v128.store offset=240 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $a2) (local.get $b0)) (f64.mul (local.get $a0) (local.get $b2)))))
    (v128.store offset=256 (i32.const 0) (f64x2.splat
      (f64.sub (f64.mul (local.get $a0) (local.get $b1)) (f64.mul (local.get $a1) (local.get $b0)))))
    ;; det < 0: flip the sign of the scale (a sign-bit mask; negation is exact)
    (v128.store offset=400 (i32.const 0)
      (select (v128.const i64x2 0x8000000000000000 0x8000000000000000) (v128.const i64x2 0 0)
        (f64.lt
          (f64.add (f64.add (f64.mul (local.get $a0) (local.get $k0)) (f64.mul (local.get $a1) (local.get $k1)))
            (f64.mul (local.get $a2) (local.get $k2)))
          (f64.const 0))))
    (if (i32.eqz (local.get $n)) (then (return)))
    (loop $N
      (local.set $two (i32.ge_s (local.get $n) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 12)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 12)) (local.get $oa) (local.get $two)))
      (local.set $x (f64x2.promote_low_f32x4 (v128.load32_lane 1 (local.get $pb) (v128.load32_zero (local.get $pa)))))
      (local.set $y (f64x2.promote_low_f32x4 (v128.load32_lane offset=4 1 (local.get $pb) (v128.load32_zero offset=4 (local.get $pa)))))
      (local.set $z (f64x2.promote_low_f32x4 (v128.load32_lane offset=8 1 (local.get $pb) (v128.load32_zero offset=8 (local.get $pa)))))
      (local.set $u (f64x2.add (f64x2.add
        (f64x2.mul (v128.load offset=128 (i32.const 0)) (local.get $x))
        (f64x2.mul (v128.load offset=176 (i32.const 0)) (local.get $y)))
        (f64x2.mul (v128.load offset=224 (i32.const 0)) (local.get $z))))
      (local.set $v (f64x2.add (f64x2.add
        (f64x2.mul (v128.load offset=144 (i32.const 0)) (local.get $x))
        (f64x2.mul (v128.load offset=192 (i32.const 0)) (local.get $y)))
        (f64x2.mul (v128.load offset=240 (i32.const 0)) (local.get $z))))
      (local.set $w (f64x2.add (f64x2.add
        (f64x2.mul (v128.load offset=160 (i32.const 0)) (local.get $x))
        (f64x2.mul (v128.load offset=208 (i32.const 0)) (local.get $y)))
        (f64x2.mul (v128.load offset=256 (i32.const 0)) (local.get $z))))
      (local.set $s (f64x2.add (f64x2.add
        (f64x2.mul (local.get $u) (local.get $u))
        (f64x2.mul (local.get $v) (local.get $v)))
        (f64x2.mul (local.get $w) (local.get $w))))
      ;; s > 0: ±1/sqrt(s); otherwise s itself (0 keeps a zero normal zero)
      (local.set $s (v128.bitselect
        (v128.xor (f64x2.div (v128.const f64x2 1 1) (f64x2.sqrt (local.get $s))) (v128.load offset=400 (i32.const 0)))
        (local.get $s)
        (f64x2.gt (local.get $s) (v128.const f64x2 0 0))))
      (local.set $f (f32x4.demote_f64x2_zero (f64x2.mul (local.get $u) (local.get $s))))
      (v128.store32_lane 0 (local.get $oa) (local.get $f))
      (v128.store32_lane 1 (local.get $ob) (local.get $f))
      (local.set $f (f32x4.demote_f64x2_zero (f64x2.mul (local.get $v) (local.get $s))))
      (v128.store32_lane 0 (i32.add (local.get $oa) (i32.const 4)) (local.get $f))
      (v128.store32_lane 1 (i32.add (local.get $ob) (i32.const 4)) (local.get $f))
      (local.set $f (f32x4.demote_f64x2_zero (f64x2.mul (local.get $w) (local.get $s))))
      (v128.store32_lane 0 (i32.add (local.get $oa) (i32.const 8)) (local.get $f))
      (v128.store32_lane 1 (i32.add (local.get $ob) (i32.const 8)) (local.get $f))
      (local.set $pa (i32.add (local.get $pa) (i32.const 24)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 24)))
      (br_if $N (i32.gt_s (local.tee $n (i32.sub (local.get $n) (i32.const 2))) (i32.const 0)))))

  ;; one box (lane 0 or 1 of the six bound vectors) stored at o, rounded to float32
  (func $storeBox0 (param $o i32) (param $nx v128) (param $ny v128) (param $nz v128) (param $fx v128) (param $fy v128) (param $fz v128)
    (v128.store32_lane 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $nx)))
    (v128.store32_lane offset=4 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $ny)))
    (v128.store32_lane offset=8 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $nz)))
    (v128.store32_lane offset=12 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fx)))
    (v128.store32_lane offset=16 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fy)))
    (v128.store32_lane offset=20 0 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fz))))
  (func $storeBox1 (param $o i32) (param $nx v128) (param $ny v128) (param $nz v128) (param $fx v128) (param $fy v128) (param $fz v128)
    (v128.store32_lane 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $nx)))
    (v128.store32_lane offset=4 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $ny)))
    (v128.store32_lane offset=8 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $nz)))
    (v128.store32_lane offset=12 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fx)))
    (v128.store32_lane offset=16 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fy)))
    (v128.store32_lane offset=20 1 (local.get $o) (f32x4.demote_f64x2_zero (local.get $fz))))

  ;; keep in sync with src/kernels/batch.ts:transformBoxes (affine: Arvo's min/max sums; empty and
  ;; unbounded boxes); checked bit for bit by test/kernels/simd.test.ts "simd transforms equal the batch kernels
  ;; bit for bit" and "simd.transformBoxes rounds to the tightest float32 box as batch does".
  ;; Returns 0, or -1 without touching anything when m is projective (the caller then
  ;; runs the JS kernel for the whole call). A box with an infinite or NaN side calls $unbounded.
  (func (export "transformBoxes") (param $pa i32) (param $oa i32) (param $n i32) (result i32)
    (local $pb i32) (local $ob i32) (local $two i32)
    (local $x0 v128) (local $y0 v128) (local $z0 v128) (local $x1 v128) (local $y1 v128) (local $z1 v128)
    (local $a v128) (local $b v128) (local $empty v128) (local $wild v128)
    (local $nx v128) (local $ny v128) (local $nz v128) (local $fx v128) (local $fy v128) (local $fz v128)
    (local $m0 v128) (local $m1 v128) (local $m2 v128) (local $m4 v128) (local $m5 v128) (local $m6 v128)
    (local $m8 v128) (local $m9 v128) (local $m10 v128) (local $m12 v128) (local $m13 v128) (local $m14 v128)
    (local $inf v128) (local $abs0 v128) (local $abs1 v128) (local $abs2 v128) (local $abs4 v128) (local $abs5 v128)
    (local $abs6 v128) (local $abs8 v128) (local $abs9 v128) (local $abs10 v128) (local $abs12 v128) (local $abs13 v128)
    (local $abs14 v128) (local $sumError v128) (local $step v128) (local $tiny v128)
    (local $sx v128) (local $sy v128) (local $sz v128) (local $e v128) (local $g v128) (local $d v128) (local $cold v128) (local $ok v128) (local $zero v128)
    (if (i32.eqz (i32.and
          (i32.and (f64.eq (f64.load offset=24 (i32.const 0)) (f64.const 0))
                   (f64.eq (f64.load offset=56 (i32.const 0)) (f64.const 0)))
          (i32.and (f64.eq (f64.load offset=88 (i32.const 0)) (f64.const 0))
                   (f64.eq (f64.load offset=120 (i32.const 0)) (f64.const 1)))))
      (then (return (i32.const -1))))
    (call $splat16)
    ;; loop invariants in locals (loads from memory inside the loop were scheduled at its top and
    ;; spilled each iteration): the matrix splats, the rounding's error weights |m_k| and its
    ;; constants (geometry/boxbound.ts's, written by the caller at doubles 120..122)
    (local.set $m0 (v128.load offset=128 (i32.const 0)))
    (local.set $m1 (v128.load offset=144 (i32.const 0)))
    (local.set $m2 (v128.load offset=160 (i32.const 0)))
    (local.set $m4 (v128.load offset=192 (i32.const 0)))
    (local.set $m5 (v128.load offset=208 (i32.const 0)))
    (local.set $m6 (v128.load offset=224 (i32.const 0)))
    (local.set $m8 (v128.load offset=256 (i32.const 0)))
    (local.set $m9 (v128.load offset=272 (i32.const 0)))
    (local.set $m10 (v128.load offset=288 (i32.const 0)))
    (local.set $m12 (v128.load offset=320 (i32.const 0)))
    (local.set $m13 (v128.load offset=336 (i32.const 0)))
    (local.set $m14 (v128.load offset=352 (i32.const 0)))
    (local.set $abs0 (f64x2.abs (local.get $m0)))
    (local.set $abs1 (f64x2.abs (local.get $m1)))
    (local.set $abs2 (f64x2.abs (local.get $m2)))
    (local.set $abs4 (f64x2.abs (local.get $m4)))
    (local.set $abs5 (f64x2.abs (local.get $m5)))
    (local.set $abs6 (f64x2.abs (local.get $m6)))
    (local.set $abs8 (f64x2.abs (local.get $m8)))
    (local.set $abs9 (f64x2.abs (local.get $m9)))
    (local.set $abs10 (f64x2.abs (local.get $m10)))
    (local.set $abs12 (f64x2.abs (local.get $m12)))
    (local.set $abs13 (f64x2.abs (local.get $m13)))
    (local.set $abs14 (f64x2.abs (local.get $m14)))
    (local.set $inf (v128.const f64x2 inf inf))
    (local.set $sumError (v128.load64_splat offset=960 (i32.const 0)))
    (local.set $step (v128.load64_splat offset=968 (i32.const 0)))
    (local.set $tiny (v128.load64_splat offset=976 (i32.const 0)))
    (local.set $zero (v128.const f64x2 0 0))
    (if (i32.eqz (local.get $n)) (then (return (i32.const 0))))
    (loop $B
      (local.set $two (i32.ge_s (local.get $n) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 24)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 24)) (local.get $oa) (local.get $two)))
      ;; three pairs of float32 per box, promoted (exact), then lanes (box A, box B) per component
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $pb))))
      (local.set $x0 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $y0 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $pb))))
      (local.set $z0 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $x1 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero offset=16 (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero offset=16 (local.get $pb))))
      (local.set $y1 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $z1 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      ;; x0 > x1 || y0 > y1 || z0 > z1: the empty box
      (local.set $empty (v128.or (v128.or
        (f64x2.gt (local.get $x0) (local.get $x1))
        (f64x2.gt (local.get $y0) (local.get $y1)))
        (f64x2.gt (local.get $z0) (local.get $z1))))
      ;; !(x1 - x0 + (y1 - y0) + (z1 - z0) < Infinity): an infinite or NaN side
      (local.set $wild (v128.not (f64x2.lt
        (f64x2.add (f64x2.add
          (f64x2.sub (local.get $x1) (local.get $x0))
          (f64x2.sub (local.get $y1) (local.get $y0)))
          (f64x2.sub (local.get $z1) (local.get $z0)))
        (local.get $inf))))
      ;; row x: m0 m4 m8, m12
      (local.set $a (f64x2.mul (local.get $m0) (local.get $x0)))
      (local.set $b (f64x2.mul (local.get $m0) (local.get $x1)))
      (local.set $nx (f64x2.pmin (local.get $b) (local.get $a)))
      (local.set $fx (f64x2.pmax (local.get $a) (local.get $b)))
      (local.set $a (f64x2.mul (local.get $m4) (local.get $y0)))
      (local.set $b (f64x2.mul (local.get $m4) (local.get $y1)))
      (local.set $nx (f64x2.add (local.get $nx) (f64x2.pmin (local.get $b) (local.get $a))))
      (local.set $fx (f64x2.add (local.get $fx) (f64x2.pmax (local.get $a) (local.get $b))))
      (local.set $a (f64x2.mul (local.get $m8) (local.get $z0)))
      (local.set $b (f64x2.mul (local.get $m8) (local.get $z1)))
      (local.set $nx (f64x2.add (f64x2.add (local.get $nx) (f64x2.pmin (local.get $b) (local.get $a))) (local.get $m12)))
      (local.set $fx (f64x2.add (f64x2.add (local.get $fx) (f64x2.pmax (local.get $a) (local.get $b))) (local.get $m12)))
      ;; row y: m1 m5 m9, m13
      (local.set $a (f64x2.mul (local.get $m1) (local.get $x0)))
      (local.set $b (f64x2.mul (local.get $m1) (local.get $x1)))
      (local.set $ny (f64x2.pmin (local.get $b) (local.get $a)))
      (local.set $fy (f64x2.pmax (local.get $a) (local.get $b)))
      (local.set $a (f64x2.mul (local.get $m5) (local.get $y0)))
      (local.set $b (f64x2.mul (local.get $m5) (local.get $y1)))
      (local.set $ny (f64x2.add (local.get $ny) (f64x2.pmin (local.get $b) (local.get $a))))
      (local.set $fy (f64x2.add (local.get $fy) (f64x2.pmax (local.get $a) (local.get $b))))
      (local.set $a (f64x2.mul (local.get $m9) (local.get $z0)))
      (local.set $b (f64x2.mul (local.get $m9) (local.get $z1)))
      (local.set $ny (f64x2.add (f64x2.add (local.get $ny) (f64x2.pmin (local.get $b) (local.get $a))) (local.get $m13)))
      (local.set $fy (f64x2.add (f64x2.add (local.get $fy) (f64x2.pmax (local.get $a) (local.get $b))) (local.get $m13)))
      ;; row z: m2 m6 m10, m14
      (local.set $a (f64x2.mul (local.get $m2) (local.get $x0)))
      (local.set $b (f64x2.mul (local.get $m2) (local.get $x1)))
      (local.set $nz (f64x2.pmin (local.get $b) (local.get $a)))
      (local.set $fz (f64x2.pmax (local.get $a) (local.get $b)))
      (local.set $a (f64x2.mul (local.get $m6) (local.get $y0)))
      (local.set $b (f64x2.mul (local.get $m6) (local.get $y1)))
      (local.set $nz (f64x2.add (local.get $nz) (f64x2.pmin (local.get $b) (local.get $a))))
      (local.set $fz (f64x2.add (local.get $fz) (f64x2.pmax (local.get $a) (local.get $b))))
      (local.set $a (f64x2.mul (local.get $m10) (local.get $z0)))
      (local.set $b (f64x2.mul (local.get $m10) (local.get $z1)))
      (local.set $nz (f64x2.add (f64x2.add (local.get $nz) (f64x2.pmin (local.get $b) (local.get $a))) (local.get $m14)))
      (local.set $fz (f64x2.add (f64x2.add (local.get $fz) (f64x2.pmax (local.get $a) (local.get $b))) (local.get $m14)))
      ;; (; tightest box ;) keep in sync with src/kernels/batch.ts:transformBoxes's `if (f32)` block (the out here
      ;; is always float32): per axis the sum's error bound e = AFFINE_SUM_ERROR·(|m_i0|·sx +
      ;; |m_i4|·sy + |m_i8|·sz + |t_i|) + FLOAT32_TINY with s = |min| + |max| per input axis; per
      ;; bound v its nearest float32 g (demote, promote), d = v − g; a minimum is
      ;; fround(g − max(F32_STEP·|g|, FLOAT32_TINY) masked by d < 0), a maximum fround(g + … masked
      ;; by d > 0) (the JS multiplies by 0 or 1); a lane where some |d| ≤ e, or where a bound is
      ;; ±Infinity or NaN, is cold (the JS path $tight for that box; the JS goes cold alike)
      (local.set $sx (f64x2.add (f64x2.abs (local.get $x0)) (f64x2.abs (local.get $x1))))
      (local.set $sy (f64x2.add (f64x2.abs (local.get $y0)) (f64x2.abs (local.get $y1))))
      (local.set $sz (f64x2.add (f64x2.abs (local.get $z0)) (f64x2.abs (local.get $z1))))
      (local.set $ok (v128.const i64x2 -1 -1))
      (local.set $e (f64x2.add (f64x2.mul (local.get $sumError)
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (local.get $abs0) (local.get $sx))
          (f64x2.mul (local.get $abs4) (local.get $sy)))
          (f64x2.mul (local.get $abs8) (local.get $sz)))
          (local.get $abs12)))
        (local.get $tiny)))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $nx))))
      (local.set $d (f64x2.sub (local.get $nx) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $nx (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.lt (local.get $d) (local.get $zero)))))))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $fx))))
      (local.set $d (f64x2.sub (local.get $fx) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $fx (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.gt (local.get $d) (local.get $zero)))))))
      (local.set $e (f64x2.add (f64x2.mul (local.get $sumError)
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (local.get $abs1) (local.get $sx))
          (f64x2.mul (local.get $abs5) (local.get $sy)))
          (f64x2.mul (local.get $abs9) (local.get $sz)))
          (local.get $abs13)))
        (local.get $tiny)))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $ny))))
      (local.set $d (f64x2.sub (local.get $ny) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $ny (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.lt (local.get $d) (local.get $zero)))))))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $fy))))
      (local.set $d (f64x2.sub (local.get $fy) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $fy (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.gt (local.get $d) (local.get $zero)))))))
      (local.set $e (f64x2.add (f64x2.mul (local.get $sumError)
        (f64x2.add (f64x2.add (f64x2.add
          (f64x2.mul (local.get $abs2) (local.get $sx))
          (f64x2.mul (local.get $abs6) (local.get $sy)))
          (f64x2.mul (local.get $abs10) (local.get $sz)))
          (local.get $abs14)))
        (local.get $tiny)))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $nz))))
      (local.set $d (f64x2.sub (local.get $nz) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $nz (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.sub (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.lt (local.get $d) (local.get $zero)))))))
      (local.set $g (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (local.get $fz))))
      (local.set $d (f64x2.sub (local.get $fz) (local.get $g)))
      (local.set $ok (v128.and (local.get $ok) (f64x2.gt (f64x2.abs (local.get $d)) (local.get $e))))
      (local.set $fz (f64x2.promote_low_f32x4 (f32x4.demote_f64x2_zero (f64x2.add (local.get $g) (v128.and
        (f64x2.pmax (local.get $tiny) (f64x2.mul (local.get $step) (f64x2.abs (local.get $g))))
        (f64x2.gt (local.get $d) (local.get $zero)))))))
      ;; (; beyond float32 ;) a bound at ±Infinity (rounded there unchecked, or NaN from a step off
      ;; it) is cold too: !(fx − nx + (fy − ny) + (fz − nz) < Infinity)
      (local.set $cold (v128.not (v128.and (local.get $ok) (f64x2.lt
        (f64x2.add (f64x2.add
          (f64x2.sub (local.get $fx) (local.get $nx))
          (f64x2.sub (local.get $fy) (local.get $ny)))
          (f64x2.sub (local.get $fz) (local.get $nz)))
        (local.get $inf)))))
      (if (v128.any_true (v128.or (v128.or (local.get $empty) (local.get $wild)) (local.get $cold)))
        (then
          ;; cold: the empty box (+Infinity min, -Infinity max), then per lane the JS path for
          ;; an unbounded box (empty wins, as in batch), then the JS path of an undecided bound
          ;; (after both, as in batch), else the stores
          (local.set $nx (v128.bitselect (local.get $inf) (local.get $nx) (local.get $empty)))
          (local.set $ny (v128.bitselect (local.get $inf) (local.get $ny) (local.get $empty)))
          (local.set $nz (v128.bitselect (local.get $inf) (local.get $nz) (local.get $empty)))
          (local.set $fx (v128.bitselect (f64x2.neg (local.get $inf)) (local.get $fx) (local.get $empty)))
          (local.set $fy (v128.bitselect (f64x2.neg (local.get $inf)) (local.get $fy) (local.get $empty)))
          (local.set $fz (v128.bitselect (f64x2.neg (local.get $inf)) (local.get $fz) (local.get $empty)))
          (local.set $wild (v128.andnot (local.get $wild) (local.get $empty)))
          (local.set $cold (v128.andnot (v128.andnot (local.get $cold) (local.get $empty)) (local.get $wild)))
          (if (i32.wrap_i64 (i64x2.extract_lane 0 (local.get $wild)))
            (then (call $unbounded (local.get $pa) (local.get $oa)))
            (else
              (if (i32.wrap_i64 (i64x2.extract_lane 0 (local.get $cold)))
                (then (call $tight (local.get $pa) (local.get $oa)))
                (else (call $storeBox0 (local.get $oa) (local.get $nx) (local.get $ny) (local.get $nz) (local.get $fx) (local.get $fy) (local.get $fz))))))
          (if (local.get $two)
            (then
              (if (i32.wrap_i64 (i64x2.extract_lane 1 (local.get $wild)))
                (then (call $unbounded (local.get $pb) (local.get $ob)))
                (else
                  (if (i32.wrap_i64 (i64x2.extract_lane 1 (local.get $cold)))
                    (then (call $tight (local.get $pb) (local.get $ob)))
                    (else (call $storeBox1 (local.get $ob)
                            (local.get $nx) (local.get $ny) (local.get $nz) (local.get $fx) (local.get $fy) (local.get $fz)))))))))
        (else
          (if (local.get $two)
            (then
              ;; two whole records, 12 floats from oa: pairs in record order, one rounding each
              ;; (keep the roundings here and in $storeBox0/1 the same)
              (v128.store (local.get $oa) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                (f32x4.demote_f64x2_zero (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $nx) (local.get $ny)))
                (f32x4.demote_f64x2_zero (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $nz) (local.get $fx)))))
              (v128.store offset=16 (local.get $oa) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                (f32x4.demote_f64x2_zero (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $fy) (local.get $fz)))
                (f32x4.demote_f64x2_zero (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $nx) (local.get $ny)))))
              (v128.store offset=32 (local.get $oa) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                (f32x4.demote_f64x2_zero (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $nz) (local.get $fx)))
                (f32x4.demote_f64x2_zero (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $fy) (local.get $fz))))))
            (else (call $storeBox0 (local.get $oa) (local.get $nx) (local.get $ny) (local.get $nz) (local.get $fx) (local.get $fy) (local.get $fz))))))
      (local.set $pa (i32.add (local.get $pa) (i32.const 48)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 48)))
      (br_if $B (i32.gt_s (local.tee $n (i32.sub (local.get $n) (i32.const 2))) (i32.const 0))))
    (i32.const 0))

  ;; keep in sync with src/kernels/batch.ts:intersectRayBoxes (NaN ray, slab planes by direction
  ;; sign, far pad on every far distance and on tMax, t clamped to [0, tMax]); checked bit for bit by
  ;; test/kernels/simd.test.ts "simd.intersectRayBoxes equals batch.intersectRayBoxes bit for bit".
  ;; pa: boxes (float32), oa: distances (float64). Returns the number of hits.
  (func (export "intersectRayBoxes") (param $pa i32) (param $oa i32) (param $n i32) (result i32)
    (local $pb i32) (local $ob i32) (local $two i32) (local $k i32)
    (local $ox f64) (local $oy f64) (local $oz f64) (local $ix f64) (local $iy f64) (local $iz f64)
    (local $nxo i32) (local $fxo i32) (local $nyo i32) (local $fyo i32) (local $nzo i32) (local $fzo i32)
    (local $t0 v128) (local $t1 v128) (local $hit v128) (local $hits v128)
    (local.set $ox (f64.load offset=0 (i32.const 0)))
    (local.set $oy (f64.load offset=8 (i32.const 0)))
    (local.set $oz (f64.load offset=16 (i32.const 0)))
    (local.set $ix (f64.div (f64.const 1) (f64.load offset=24 (i32.const 0))))
    (local.set $iy (f64.div (f64.const 1) (f64.load offset=32 (i32.const 0))))
    (local.set $iz (f64.div (f64.const 1) (f64.load offset=40 (i32.const 0))))
    ;; a NaN in the origin or direction misses every box
    (if (i32.eqz (i32.and (i32.and
          (i32.and (f64.eq (local.get $ix) (local.get $ix)) (f64.eq (local.get $iy) (local.get $iy)))
          (i32.and (f64.eq (local.get $iz) (local.get $iz)) (f64.eq (local.get $ox) (local.get $ox))))
          (i32.and (f64.eq (local.get $oy) (local.get $oy)) (f64.eq (local.get $oz) (local.get $oz)))))
      (then
        (block $filled
          (loop $F
            (br_if $filled (i32.ge_u (local.get $k) (local.get $n)))
            (f64.store (i32.add (local.get $oa) (i32.shl (local.get $k) (i32.const 3))) (f64.const inf))
            (local.set $k (i32.add (local.get $k) (i32.const 1)))
            (br $F)))
        (return (i32.const 0))))
    ;; byte offsets of the near and far plane of each slab in a box record, chosen once
    (local.set $nxo (select (i32.const 0) (i32.const 12) (f64.ge (local.get $ix) (f64.const 0))))
    (local.set $fxo (i32.sub (i32.const 12) (local.get $nxo)))
    (local.set $nyo (select (i32.const 4) (i32.const 16) (f64.ge (local.get $iy) (f64.const 0))))
    (local.set $fyo (i32.sub (i32.const 20) (local.get $nyo)))
    (local.set $nzo (select (i32.const 8) (i32.const 20) (f64.ge (local.get $iz) (f64.const 0))))
    (local.set $fzo (i32.sub (i32.const 28) (local.get $nzo)))
    (v128.store offset=384 (i32.const 0) (v128.const f64x2 inf inf))
    (v128.store offset=416 (i32.const 0) (v128.load64_splat offset=64 (i32.const 0)))
    (v128.store offset=448 (i32.const 0) (f64x2.splat (local.get $ox)))
    (v128.store offset=464 (i32.const 0) (f64x2.splat (local.get $oy)))
    (v128.store offset=480 (i32.const 0) (f64x2.splat (local.get $oz)))
    (v128.store offset=496 (i32.const 0) (f64x2.splat (local.get $ix)))
    (v128.store offset=512 (i32.const 0) (f64x2.splat (local.get $iy)))
    (v128.store offset=528 (i32.const 0) (f64x2.splat (local.get $iz)))
    (v128.store offset=544 (i32.const 0) (v128.load64_splat offset=48 (i32.const 0)))
    ;; tFar = tMax · RAY_FAR_PAD (; far pad ;), the start of t1
    (v128.store offset=560 (i32.const 0) (f64x2.splat (f64.mul (f64.load offset=48 (i32.const 0)) (f64.load offset=64 (i32.const 0)))))
    (if (i32.eqz (local.get $n)) (then (return (i32.const 0))))
    (local.set $k (local.get $n))
    (loop $R
      (local.set $two (i32.ge_s (local.get $k) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 24)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 8)) (local.get $oa) (local.get $two)))
      ;; t0 = tn > t0 ? tn : t0 is pmax(t0, tn); t1 = tf < t1 ? tf : t1 is pmin(t1, tf)
      (local.set $t0 (f64x2.pmax (v128.const f64x2 0 0)
        (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $nxo))
                                                         (v128.load32_zero (i32.add (local.get $pa) (local.get $nxo)))))
                              (v128.load offset=448 (i32.const 0)))
                   (v128.load offset=496 (i32.const 0)))))
      (local.set $t1 (f64x2.pmin (v128.load offset=560 (i32.const 0))
        (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $fxo))
                                                                    (v128.load32_zero (i32.add (local.get $pa) (local.get $fxo)))))
                                            (v128.load offset=448 (i32.const 0)))
                                 (v128.load offset=496 (i32.const 0))) (v128.load offset=416 (i32.const 0)))  (; far pad ;)))
      (local.set $t0 (f64x2.pmax (local.get $t0)
        (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $nyo))
                                                         (v128.load32_zero (i32.add (local.get $pa) (local.get $nyo)))))
                              (v128.load offset=464 (i32.const 0)))
                   (v128.load offset=512 (i32.const 0)))))
      (local.set $t1 (f64x2.pmin (local.get $t1)
        (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $fyo))
                                                                    (v128.load32_zero (i32.add (local.get $pa) (local.get $fyo)))))
                                            (v128.load offset=464 (i32.const 0)))
                                 (v128.load offset=512 (i32.const 0))) (v128.load offset=416 (i32.const 0)))  (; far pad ;)))
      (local.set $t0 (f64x2.pmax (local.get $t0)
        (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $nzo))
                                                         (v128.load32_zero (i32.add (local.get $pa) (local.get $nzo)))))
                              (v128.load offset=480 (i32.const 0)))
                   (v128.load offset=528 (i32.const 0)))))
      (local.set $t1 (f64x2.pmin (local.get $t1)
        (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.promote_low_f32x4 (v128.load32_lane 1 (i32.add (local.get $pb) (local.get $fzo))
                                                                    (v128.load32_zero (i32.add (local.get $pa) (local.get $fzo)))))
                                            (v128.load offset=480 (i32.const 0)))
                                 (v128.load offset=528 (i32.const 0))) (v128.load offset=416 (i32.const 0)))  (; far pad ;)))
      ;; t0 <= t1: a hit at t0 clamped to tMax (`t0 < tMax ? t0 : tMax` is pmin(tMax, t0)), else Infinity
      (local.set $hit (f64x2.le (local.get $t0) (local.get $t1)))
      (local.set $t0 (v128.bitselect (f64x2.pmin (v128.load offset=544 (i32.const 0)) (local.get $t0)) (v128.load offset=384 (i32.const 0)) (local.get $hit)))
      (v128.store64_lane 0 (local.get $oa) (local.get $t0))
      (v128.store64_lane 1 (local.get $ob) (local.get $t0))
      (local.set $hits (i64x2.add (local.get $hits) (local.get $hit)))
      (local.set $pa (i32.add (local.get $pa) (i32.const 48)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 16)))
      (br_if $R (i32.gt_s (local.tee $k (i32.sub (local.get $k) (i32.const 2))) (i32.const 0))))
    ;; lanes hold -1 per hit; an odd count ran its last box in both lanes: count it once
    (i32.wrap_i64 (i64.sub
      (select (i64x2.extract_lane 1 (local.get $hit)) (i64.const 0) (i32.and (local.get $n) (i32.const 1)))
      (i64.add (i64x2.extract_lane 0 (local.get $hits)) (i64x2.extract_lane 1 (local.get $hits))))))

  ;; keep in sync with src/kernels/batch.ts:cullBoxes (checked bit for bit by test/kernels/simd.test.ts
  ;; "simd.cullBoxes equals batch.cullBoxes bit for bit"; the p-vertex test of frustum.intersectsAABB: empty boxes
  ;; culled; per plane the corner chosen by the sign of each normal component, once per call, and
  ;; the padded test `s < 0 && s + CULL_PAD·(|a| + |b| + |c| + |d|) < −CULL_PAD_FLOOR`).
  ;; pa: boxes (float32), oa: the mask (bytes, 1 kept, 0 culled). Returns the number kept.
  ;; Scratch: the 24 plane doubles at 0..191, CULL_PAD at 192 and CULL_PAD_FLOOR at 200 (written by
  ;; the caller); at entry per plane k splats at 224 + 112k: x, y, z, d, then the masks x > 0,
  ;; y > 0, z > 0 (take the box's max on that axis); CULL_PAD splat 896, −CULL_PAD_FLOOR 912.
  ;; After three planes a pair whose boxes are both culled skips the other three (the JS kernel
  ;; stops at the first plane that culls: the same answer).
  (func (export "cullBoxes") (param $pa i32) (param $oa i32) (param $n i32) (result i32)
    (local $p0x v128) (local $p0y v128) (local $p0z v128) (local $p0d v128) (local $p0xMax v128) (local $p0yMax v128)
    (local $p0zMax v128) (local $p1x v128) (local $p1y v128) (local $p1z v128) (local $p1d v128) (local $p1xMax v128)
    (local $p1yMax v128) (local $p1zMax v128) (local $p2x v128) (local $p2y v128) (local $p2z v128) (local $p2d v128)
    (local $p2xMax v128) (local $p2yMax v128) (local $p2zMax v128) (local $p3x v128) (local $p3y v128) (local $p3z v128)
    (local $p3d v128) (local $p3xMax v128) (local $p3yMax v128) (local $p3zMax v128) (local $p4x v128) (local $p4y v128)
    (local $p4z v128) (local $p4d v128) (local $p4xMax v128) (local $p4yMax v128) (local $p4zMax v128) (local $p5x v128)
    (local $p5y v128) (local $p5z v128) (local $p5d v128) (local $p5xMax v128) (local $p5yMax v128) (local $p5zMax v128)
    (local $pad v128) (local $negFloor v128)
    (local $pb i32) (local $ob i32) (local $two i32) (local $k i32)
    (local $x0 v128) (local $y0 v128) (local $z0 v128) (local $x1 v128) (local $y1 v128) (local $z1 v128)
    (local $a v128) (local $b v128) (local $c v128) (local $d v128) (local $s v128)
    (local $out v128) (local $keep v128) (local $kept v128)
    (loop $P
      (v128.store offset=224 (i32.mul (local.get $k) (i32.const 112)) (v128.load64_splat (i32.shl (local.get $k) (i32.const 5))))
      (v128.store offset=240 (i32.mul (local.get $k) (i32.const 112)) (v128.load64_splat offset=8 (i32.shl (local.get $k) (i32.const 5))))
      (v128.store offset=256 (i32.mul (local.get $k) (i32.const 112)) (v128.load64_splat offset=16 (i32.shl (local.get $k) (i32.const 5))))
      (v128.store offset=272 (i32.mul (local.get $k) (i32.const 112)) (v128.load64_splat offset=24 (i32.shl (local.get $k) (i32.const 5))))
      (v128.store offset=288 (i32.mul (local.get $k) (i32.const 112))
        (f64x2.gt (v128.load64_splat (i32.shl (local.get $k) (i32.const 5))) (v128.const f64x2 0 0)))
      (v128.store offset=304 (i32.mul (local.get $k) (i32.const 112))
        (f64x2.gt (v128.load64_splat offset=8 (i32.shl (local.get $k) (i32.const 5))) (v128.const f64x2 0 0)))
      (v128.store offset=320 (i32.mul (local.get $k) (i32.const 112))
        (f64x2.gt (v128.load64_splat offset=16 (i32.shl (local.get $k) (i32.const 5))) (v128.const f64x2 0 0)))
      (br_if $P (i32.lt_u (local.tee $k (i32.add (local.get $k) (i32.const 1))) (i32.const 6))))
    (v128.store offset=896 (i32.const 0) (v128.load64_splat offset=192 (i32.const 0)))
    (v128.store offset=912 (i32.const 0) (f64x2.neg (v128.load64_splat offset=200 (i32.const 0))))
    ;; in locals for the loop (loads from memory inside it were hoisted and spilled every iteration)
    (local.set $p0x (v128.load offset=224 (i32.const 0)))
    (local.set $p0y (v128.load offset=240 (i32.const 0)))
    (local.set $p0z (v128.load offset=256 (i32.const 0)))
    (local.set $p0d (v128.load offset=272 (i32.const 0)))
    (local.set $p0xMax (v128.load offset=288 (i32.const 0)))
    (local.set $p0yMax (v128.load offset=304 (i32.const 0)))
    (local.set $p0zMax (v128.load offset=320 (i32.const 0)))
    (local.set $p1x (v128.load offset=336 (i32.const 0)))
    (local.set $p1y (v128.load offset=352 (i32.const 0)))
    (local.set $p1z (v128.load offset=368 (i32.const 0)))
    (local.set $p1d (v128.load offset=384 (i32.const 0)))
    (local.set $p1xMax (v128.load offset=400 (i32.const 0)))
    (local.set $p1yMax (v128.load offset=416 (i32.const 0)))
    (local.set $p1zMax (v128.load offset=432 (i32.const 0)))
    (local.set $p2x (v128.load offset=448 (i32.const 0)))
    (local.set $p2y (v128.load offset=464 (i32.const 0)))
    (local.set $p2z (v128.load offset=480 (i32.const 0)))
    (local.set $p2d (v128.load offset=496 (i32.const 0)))
    (local.set $p2xMax (v128.load offset=512 (i32.const 0)))
    (local.set $p2yMax (v128.load offset=528 (i32.const 0)))
    (local.set $p2zMax (v128.load offset=544 (i32.const 0)))
    (local.set $p3x (v128.load offset=560 (i32.const 0)))
    (local.set $p3y (v128.load offset=576 (i32.const 0)))
    (local.set $p3z (v128.load offset=592 (i32.const 0)))
    (local.set $p3d (v128.load offset=608 (i32.const 0)))
    (local.set $p3xMax (v128.load offset=624 (i32.const 0)))
    (local.set $p3yMax (v128.load offset=640 (i32.const 0)))
    (local.set $p3zMax (v128.load offset=656 (i32.const 0)))
    (local.set $p4x (v128.load offset=672 (i32.const 0)))
    (local.set $p4y (v128.load offset=688 (i32.const 0)))
    (local.set $p4z (v128.load offset=704 (i32.const 0)))
    (local.set $p4d (v128.load offset=720 (i32.const 0)))
    (local.set $p4xMax (v128.load offset=736 (i32.const 0)))
    (local.set $p4yMax (v128.load offset=752 (i32.const 0)))
    (local.set $p4zMax (v128.load offset=768 (i32.const 0)))
    (local.set $p5x (v128.load offset=784 (i32.const 0)))
    (local.set $p5y (v128.load offset=800 (i32.const 0)))
    (local.set $p5z (v128.load offset=816 (i32.const 0)))
    (local.set $p5d (v128.load offset=832 (i32.const 0)))
    (local.set $p5xMax (v128.load offset=848 (i32.const 0)))
    (local.set $p5yMax (v128.load offset=864 (i32.const 0)))
    (local.set $p5zMax (v128.load offset=880 (i32.const 0)))
    (local.set $pad (v128.load offset=896 (i32.const 0)))
    (local.set $negFloor (v128.load offset=912 (i32.const 0)))
    (if (i32.eqz (local.get $n)) (then (return (i32.const 0))))
    (local.set $k (local.get $n))
    (loop $C
      (local.set $two (i32.ge_s (local.get $k) (i32.const 2)))
      (local.set $pb (select (i32.add (local.get $pa) (i32.const 24)) (local.get $pa) (local.get $two)))
      (local.set $ob (select (i32.add (local.get $oa) (i32.const 1)) (local.get $oa) (local.get $two)))
      ;; lanes (box A, box B) per component, as in transformBoxes
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $pb))))
      (local.set $x0 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $y0 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $pb))))
      (local.set $z0 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $x1 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      (local.set $a (f64x2.promote_low_f32x4 (v128.load64_zero offset=16 (local.get $pa))))
      (local.set $b (f64x2.promote_low_f32x4 (v128.load64_zero offset=16 (local.get $pb))))
      (local.set $y1 (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
      (local.set $z1 (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
      ;; culled: the empty box, or any plane that culls
      (local.set $out (v128.or (v128.or
        (f64x2.gt (local.get $x0) (local.get $x1))
        (f64x2.gt (local.get $y0) (local.get $y1)))
        (f64x2.gt (local.get $z0) (local.get $z1))))
      ;; plane 0
      (local.set $a (f64x2.mul (local.get $p0x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p0xMax))))
      (local.set $b (f64x2.mul (local.get $p0y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p0yMax))))
      (local.set $c (f64x2.mul (local.get $p0z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p0zMax))))
      (local.set $d (local.get $p0d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      ;; plane 1
      (local.set $a (f64x2.mul (local.get $p1x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p1xMax))))
      (local.set $b (f64x2.mul (local.get $p1y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p1yMax))))
      (local.set $c (f64x2.mul (local.get $p1z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p1zMax))))
      (local.set $d (local.get $p1d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      ;; plane 2
      (local.set $a (f64x2.mul (local.get $p2x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p2xMax))))
      (local.set $b (f64x2.mul (local.get $p2y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p2yMax))))
      (local.set $c (f64x2.mul (local.get $p2z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p2zMax))))
      (local.set $d (local.get $p2d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      (block $decided
        ;; both boxes culled already: the remaining planes cannot change the answer
        (br_if $decided (i64x2.all_true (local.get $out)))
      ;; plane 3
      (local.set $a (f64x2.mul (local.get $p3x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p3xMax))))
      (local.set $b (f64x2.mul (local.get $p3y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p3yMax))))
      (local.set $c (f64x2.mul (local.get $p3z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p3zMax))))
      (local.set $d (local.get $p3d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      ;; plane 4
      (local.set $a (f64x2.mul (local.get $p4x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p4xMax))))
      (local.set $b (f64x2.mul (local.get $p4y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p4yMax))))
      (local.set $c (f64x2.mul (local.get $p4z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p4zMax))))
      (local.set $d (local.get $p4d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      ;; plane 5
      (local.set $a (f64x2.mul (local.get $p5x) (v128.bitselect (local.get $x1) (local.get $x0) (local.get $p5xMax))))
      (local.set $b (f64x2.mul (local.get $p5y) (v128.bitselect (local.get $y1) (local.get $y0) (local.get $p5yMax))))
      (local.set $c (f64x2.mul (local.get $p5z) (v128.bitselect (local.get $z1) (local.get $z0) (local.get $p5zMax))))
      (local.set $d (local.get $p5d))
      (local.set $s (f64x2.add (f64x2.add (f64x2.add (local.get $a) (local.get $b)) (local.get $c)) (local.get $d)))
      (local.set $out (v128.or (local.get $out) (v128.and
        (f64x2.lt (local.get $s) (v128.const f64x2 0 0))
        (f64x2.lt
          (f64x2.add (local.get $s) (f64x2.mul (local.get $pad)
            (f64x2.add (f64x2.add (f64x2.add (f64x2.abs (local.get $a)) (f64x2.abs (local.get $b))) (f64x2.abs (local.get $c))) (f64x2.abs (local.get $d)))))
          (local.get $negFloor)))))
      )
      ;; the mask byte of each lane: 1 kept, 0 culled (bytes 0 and 8 of keep & 1)
      (local.set $keep (v128.not (local.get $out)))
      (local.set $a (v128.and (local.get $keep) (v128.const i64x2 1 1)))
      (v128.store8_lane 0 (local.get $oa) (local.get $a))
      (v128.store8_lane 8 (local.get $ob) (local.get $a))
      (local.set $kept (i64x2.add (local.get $kept) (local.get $keep)))
      (local.set $pa (i32.add (local.get $pa) (i32.const 48)))
      (local.set $oa (i32.add (local.get $oa) (i32.const 2)))
      (br_if $C (i32.gt_s (local.tee $k (i32.sub (local.get $k) (i32.const 2))) (i32.const 0))))
    ;; lanes hold -1 per kept box; an odd count ran its last box in both lanes: count it once
    (i32.wrap_i64 (i64.sub
      (select (i64x2.extract_lane 1 (local.get $keep)) (i64.const 0) (i32.and (local.get $n) (i32.const 1)))
      (i64.add (i64x2.extract_lane 0 (local.get $kept)) (i64x2.extract_lane 1 (local.get $kept))))))
)
