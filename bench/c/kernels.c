/*
 * The simd family's kernels in C (bench/simd.ts builds this with cc -O3 -march=native): the same
 * float32 storage, double arithmetic, outward rounding, pads and data sizes as raymath's batch kernels, to show the
 * physical limit of the machine beside the JS and WebAssembly figures. Prints ns per element as JSON.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define POINTS 10000
#define BOXES 10000
#define RAYS 1024
#define FAR_PAD (1.0 + 6.0 * 1.1102230246251565e-16 / (1.0 - 3.0 * 1.1102230246251565e-16))
/* the outward rounding of box bounds into float32 (src/geometry/boxbound.ts) */
#define AFFINE_SUM_ERROR (5.0 * 1.1102230246251565e-16 / (1.0 - 5.0 * 1.1102230246251565e-16))
#define FLOAT32_WIDEN (5.960464477539063e-8 * (1.0 + 9.5367431640625e-7))
#define FLOAT32_TINY 1.401298464324817e-45
#define FLOAT32_MAX_D 3.4028234663852886e38
/* the padded p-vertex test of frustum culling (src/geometry/frustum.ts) */
#define CULL_PAD 1.1920928955078125e-7
#define CULL_PAD_FLOOR 8.271806125530277e-25

static uint32_t state = 1414u;
static double rnd(double lo, double hi) {
  state = state * 1664525u + 1013904223u;
  return lo + (hi - lo) * (state >> 8) * (1.0 / 16777216.0);
}

static double now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

static void transform_points(float *restrict out, const float *restrict p, const double *m, int n) {
  if (m[3] == 0 && m[7] == 0 && m[11] == 0 && m[15] == 1) {
    for (int i = 0; i < 3 * n; i += 3) {
      double x = p[i], y = p[i + 1], z = p[i + 2];
      out[i] = (float)(m[0] * x + m[4] * y + m[8] * z + m[12]);
      out[i + 1] = (float)(m[1] * x + m[5] * y + m[9] * z + m[13]);
      out[i + 2] = (float)(m[2] * x + m[6] * y + m[10] * z + m[14]);
    }
  } else {
    for (int i = 0; i < 3 * n; i += 3) {
      double x = p[i], y = p[i + 1], z = p[i + 2];
      double w = m[3] * x + m[7] * y + m[11] * z + m[15];
      double tx = m[0] * x + m[4] * y + m[8] * z + m[12];
      double ty = m[1] * x + m[5] * y + m[9] * z + m[13];
      double tz = m[2] * x + m[6] * y + m[10] * z + m[14];
      double qx = tx / w, qy = ty / w, qz = tz / w;
      if (w == 0) { qx = tx == 0 ? 0 : tx * INFINITY; qy = ty == 0 ? 0 : ty * INFINITY; qz = tz == 0 ? 0 : tz * INFINITY; }
      out[i] = (float)qx; out[i + 1] = (float)qy; out[i + 2] = (float)qz;
    }
  }
}

static void transform_boxes(float *restrict out, const float *restrict b, const double *m, int n) {
  for (int i = 0; i < 6 * n; i += 6) {
    double lo[3] = {b[i], b[i + 1], b[i + 2]}, hi[3] = {b[i + 3], b[i + 4], b[i + 5]};
    double s[3] = {fabs(lo[0]) + fabs(hi[0]), fabs(lo[1]) + fabs(hi[1]), fabs(lo[2]) + fabs(hi[2])};
    for (int r = 0; r < 3; r++) {
      double nr = 0, fr = 0, w = 0;
      for (int c = 0; c < 3; c++) {
        double a = m[4 * c + r] * lo[c], e = m[4 * c + r] * hi[c];
        nr += a < e ? a : e;
        fr += a < e ? e : a;
        w += fabs(m[4 * c + r]) * s[c];
      }
      nr += m[12 + r];
      fr += m[12 + r];
      /* outward: the double sum's error bound, then half a float32 ulp; kept inside the float32 range */
      double e = AFFINE_SUM_ERROR * (w + fabs(m[12 + r])) + FLOAT32_TINY;
      nr -= e + FLOAT32_WIDEN * fabs(nr);
      fr += e + FLOAT32_WIDEN * fabs(fr);
      out[i + r] = (float)(nr > FLOAT32_MAX_D ? FLOAT32_MAX_D : nr);
      out[i + 3 + r] = (float)(fr < -FLOAT32_MAX_D ? -FLOAT32_MAX_D : fr);
    }
  }
}

static int ray_boxes(double *restrict t, const float *restrict b, const double *o, const double *d, double tmax, int n) {
  double ix = 1 / d[0], iy = 1 / d[1], iz = 1 / d[2];
  int nx = ix >= 0 ? 0 : 3, ny = iy >= 0 ? 1 : 4, nz = iz >= 0 ? 2 : 5;
  int fx = 3 - nx, fy = 5 - ny, fz = 7 - nz, hits = 0;
  for (int j = 0; j < n; j++) {
    const float *q = b + 6 * j;
    double t0 = 0, t1 = tmax * FAR_PAD, tn, tf;
    tn = (q[nx] - o[0]) * ix; tf = (q[fx] - o[0]) * ix * FAR_PAD;
    t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
    tn = (q[ny] - o[1]) * iy; tf = (q[fy] - o[1]) * iy * FAR_PAD;
    t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
    tn = (q[nz] - o[2]) * iz; tf = (q[fz] - o[2]) * iz * FAR_PAD;
    t0 = tn > t0 ? tn : t0; t1 = tf < t1 ? tf : t1;
    int h = t0 <= t1;
    t[j] = h ? (t0 < tmax ? t0 : tmax) : INFINITY;
    hits += h;
  }
  return hits;
}

static int cull_boxes(unsigned char *restrict mask, const double *p, const float *restrict b, int n) {
  int kept = 0;
  for (int j = 0; j < n; j++) {
    const float *q = b + 6 * j;
    int keep = !(q[0] > q[3] || q[1] > q[4] || q[2] > q[5]);
    for (int k = 0; k < 6 && keep; k++) {
      const double *P = p + 4 * k;
      double a = P[0] * q[P[0] > 0 ? 3 : 0], c = P[1] * q[P[1] > 0 ? 4 : 1], e = P[2] * q[P[2] > 0 ? 5 : 2];
      double s = a + c + e + P[3];
      if (s < 0 && s + CULL_PAD * (fabs(a) + fabs(c) + fabs(e) + fabs(P[3])) < -CULL_PAD_FLOOR) keep = 0;
    }
    mask[j] = (unsigned char)keep;
    kept += keep;
  }
  return kept;
}

static volatile double sink;

/* median over 7 runs of the time per element of `reps` calls */
#define TIME(label, reps, elements, call)                                    \
  do {                                                                       \
    double runs[7];                                                          \
    for (int r = 0; r < 7; r++) {                                            \
      double t0 = now_ns();                                                  \
      for (int rep_ = 0; rep_ < (reps); rep_++) { call; }                             \
      runs[r] = (now_ns() - t0) / ((double)(reps) * (elements));             \
    }                                                                        \
    for (int a = 0; a < 7; a++)                                              \
      for (int c = a + 1; c < 7; c++)                                        \
        if (runs[c] < runs[a]) { double s = runs[a]; runs[a] = runs[c]; runs[c] = s; } \
    printf("%s\"%s\": %.4f", first ? "" : ", ", label, runs[3]);           \
    first = 0;                                                               \
  } while (0)

int main(void) {
  float *p = malloc(sizeof(float) * 3 * POINTS), *po = malloc(sizeof(float) * 3 * POINTS);
  float *b = malloc(sizeof(float) * 6 * BOXES), *bo = malloc(sizeof(float) * 6 * BOXES);
  float *scene = malloc(sizeof(float) * 6 * 100000);
  double *t = malloc(sizeof(double) * 100000);
  unsigned char *mask = malloc(BOXES);
  double rays[RAYS][6];
  for (int i = 0; i < 3 * POINTS; i++) p[i] = (float)rnd(-10, 10);
  for (int i = 0; i < BOXES; i++)
    for (int k = 0; k < 3; k++) { double c = rnd(-10, 10), h = rnd(0.01, 10); b[6 * i + k] = (float)(c - h); b[6 * i + 3 + k] = (float)(c + h); }
  for (int i = 0; i < 100000; i++)
    for (int k = 0; k < 3; k++) { double c = rnd(-20, 20), h = rnd(0.1, 1); scene[6 * i + k] = (float)(c - h); scene[6 * i + 3 + k] = (float)(c + h); }
  for (int r = 0; r < RAYS; r++) {
    rays[r][0] = (float)rnd(-25, 25); rays[r][1] = (float)rnd(-25, 25); rays[r][2] = -30;
    rays[r][3] = (float)rnd(-0.6, 0.6); rays[r][4] = (float)rnd(-0.6, 0.6); rays[r][5] = 1;
  }
  double affine[16] = {0.8, 0.3, -0.5, 0, -0.4, 0.9, 0.1, 0, 0.45, 0.2, 0.85, 0, 3, -7, 12, 1};
  double proj[16] = {1.2, 0.1, 0.3, 0.3, -0.2, 1.6, 0.2, 0.2, 0.3, -0.1, -1.0, -1.0, 2, 3, 5, 6};
  /* Gribb–Hartmann planes (w ± x, w ± y, w ± z) of a perspective view, normalized */
  double view[16] = {1.1, 0, 0, 0, 0, 1.6, 0, 0, 0, 0, -1.002, -1, 0, 0, -0.2002, 0};
  double planes[24];
  for (int k2 = 0; k2 < 6; k2++) {
    double l = 0;
    for (int c = 0; c < 4; c++) planes[4 * k2 + c] = view[4 * c + 3] + (k2 & 1 ? -1 : 1) * view[4 * c + (k2 >> 1)];
    for (int c = 0; c < 3; c++) l += planes[4 * k2 + c] * planes[4 * k2 + c];
    for (int c = 0; c < 4; c++) planes[4 * k2 + c] = (float)(planes[4 * k2 + c] / sqrt(l));
  }
  /* boxes along the view direction (-z), half of them inside the frustum */
  float *cb = malloc(sizeof(float) * 6 * BOXES);
  for (int i = 0; i < BOXES; i++) {
    double c[3] = {rnd(-30, 30), rnd(-20, 20), rnd(-50, 0)}, h = rnd(0.05, 2);
    for (int k2 = 0; k2 < 3; k2++) { cb[6 * i + k2] = (float)(c[k2] - h); cb[6 * i + 3 + k2] = (float)(c[k2] + h); }
  }
  int first = 1, k = 0;
  printf("{");
  TIME("transformPoints affine 10^4", 2000, POINTS, transform_points(po, p, affine, POINTS); sink = po[k++ % POINTS]);
  TIME("transformPoints projective 10^4", 1000, POINTS, transform_points(po, p, proj, POINTS); sink = po[k++ % POINTS]);
  TIME("transformBoxes affine 10^4", 1000, BOXES, transform_boxes(bo, b, affine, BOXES); sink = bo[k++ % BOXES]);
  TIME("intersectRayBoxes 10^3 boxes, one fixed ray", 20000, 1000, sink = ray_boxes(t, scene, rays[0], rays[0] + 3, INFINITY, 1000));
  TIME("intersectRayBoxes 10^3 boxes, rays changing", 20000, 1000, k = (k + 1) & (RAYS - 1); sink = ray_boxes(t, scene, rays[k], rays[k] + 3, INFINITY, 1000));
  TIME("intersectRayBoxes 10^5 boxes, one fixed ray", 200, 100000, sink = ray_boxes(t, scene, rays[0], rays[0] + 3, INFINITY, 100000));
  TIME("intersectRayBoxes 10^5 boxes, rays changing", 200, 100000,
       k = (k + 1) & (RAYS - 1); sink = ray_boxes(t, scene, rays[k], rays[k] + 3, INFINITY, 100000));
  TIME("cullBoxes 10^4 boxes", 2000, BOXES, sink = cull_boxes(mask, planes, cb, BOXES));
  printf("}\n");
  free(mask); free(cb);
  free(p); free(po); free(b); free(bo); free(scene); free(t);
  return 0;
}
