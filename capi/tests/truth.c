/*
 * The C ABI against the committed truth (tests/data/sample_truth.csv:
 * mpmath's exact images of (s, t) under both maps) and the documented error
 * codes. Usage: truth SAMPLE_TRUTH.csv AREA_TRUTH.csv. Exits non-zero on any
 * failure and prints one summary line.
 */
#include "projcap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0, checks = 0;

#define CHECK(cond, ...)                                                     \
    do {                                                                     \
        checks++;                                                            \
        if (!(cond)) {                                                       \
            if (failures < 20) {                                             \
                fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);         \
                fprintf(stderr, __VA_ARGS__);                                \
                fprintf(stderr, "\n");                                       \
            }                                                                \
            failures++;                                                      \
        }                                                                    \
    } while (0)

/* Largest absolute difference of two directions' components. */
static double dist(double ax, double ay, double az, double bx, double by, double bz) {
    double d = fabs(ax - bx);
    if (fabs(ay - by) > d) d = fabs(ay - by);
    if (fabs(az - bz) > d) d = fabs(az - bz);
    return d;
}

/* Components of the direction within 1e-5 of the exact image in f32
 * (measured 3.9e-6) and 1e-12 in f64; the inverse round trip within 1e-4
 * in f32 (an f32 direction resolves a cap of radius alpha only to about
 * eps/alpha: 2.6e-5 for the sun-sized caps of the table; measured 2.1e-5)
 * and 1e-9 in f64 (measured 4e-14). */
#define TOL_DIR_F 1e-5
#define TOL_DIR_D 1e-12
#define TOL_ST_F 1e-4
#define TOL_ST_D 1e-9

static int rows = 0, f64_skipped = 0;
static double worst_f = 0, worst_d = 0, worst_st_f = 0, worst_st_d = 0;

/* radial: 0 the parallel map, 1 the radial map (_new), 2 the radial map set
 * up for one sample (_new_single), 3 for many samples (_new_many), 4 the
 * auto map (on the rows of the map it chooses for the cap). */
static void sample_row(int radial, double alpha, double beta, double s, double t,
                       double x, double y, double z) {
    /* f64: the table's inputs are f32 values, and f32's rounded pi/2 is
     * above f64's: that elevation is outside the f64 domain (the documented
     * error), and the row is judged in f32 alone. */
    projcap_cap_d cap_d;
    int rc = projcap_cap_from_angles_d(alpha, beta, &cap_d);
    if (rc == PROJCAP_ERROR_ELEVATION && fabs(beta) > 1.5707963267948966) {
        if (radial < 2) f64_skipped++;
        goto single;
    }
    CHECK(rc == PROJCAP_OK, "cap_d %g %g", alpha, beta);
    projcap_vec3d d;
    double st_d[2];
    int r;
    double pdf, weight;
    if (radial == 4) {
        projcap_auto_d m;
        CHECK(projcap_auto_new_d(&cap_d, &m) == PROJCAP_OK, "auto_new_d");
        r = projcap_auto_sample_d(&m, s, t, &d);
        CHECK(projcap_auto_invert_d(&m, d, st_d) == PROJCAP_OK, "auto_invert_d");
        pdf = projcap_auto_pdf_d(&m, d);
        weight = projcap_auto_weight_d(&m, d);
    } else if (radial) {
        projcap_radial_d m;
        CHECK((radial == 3   ? projcap_radial_new_many_d(&cap_d, &m)
               : radial == 2 ? projcap_radial_new_single_d(&cap_d, &m)
                             : projcap_radial_new_d(&cap_d, &m)) == PROJCAP_OK, "radial_new_d");
        r = projcap_radial_sample_d(&m, s, t, &d);
        CHECK(projcap_radial_invert_d(&m, d, st_d) == PROJCAP_OK, "radial_invert_d");
        pdf = projcap_radial_pdf_d(&m, d);
        weight = projcap_radial_weight_d(&m, d);
    } else {
        projcap_parallel_d m;
        CHECK(projcap_parallel_new_d(&cap_d, &m) == PROJCAP_OK, "parallel_new_d");
        r = projcap_parallel_sample_d(&m, s, t, &d);
        CHECK(projcap_parallel_invert_d(&m, d, st_d) == PROJCAP_OK, "parallel_invert_d");
        pdf = projcap_parallel_pdf_d(&m, d);
        weight = projcap_parallel_weight_d(&m, d);
    }
    /* Every map: pdf = cos(theta) / F and weight = F (section 2). */
    CHECK(r == PROJCAP_OK, "sample_d %d", r);
    double f = projcap_cap_projected_solid_angle_d(&cap_d);
    CHECK(fabs(pdf * f / d.z - 1.0) < 1e-9 || d.z < 1e-300, "pdf_d %g", pdf);
    CHECK(weight == f, "weight_d");
    double e = dist(d.x, d.y, d.z, x, y, z);
    if (e > worst_d) worst_d = e;
    CHECK(e <= TOL_DIR_D, "f64 %s alpha=%.17g beta=%.17g s=%g t=%g: off by %g",
          radial == 4 ? "auto" : radial ? "radial" : "parallel", alpha, beta, s, t, e);
    double est = fmax(fabs(st_d[0] - s), fabs(st_d[1] - t));
    if (est > worst_st_d) worst_st_d = est;
single:;
    /* f32 */
    projcap_cap_f cap_f;
    CHECK(projcap_cap_from_angles_f((float)alpha, (float)beta, &cap_f) == PROJCAP_OK, "cap_f");
    projcap_vec3f v;
    float st_f[2];
    if (radial == 4) {
        projcap_auto_f m;
        CHECK(projcap_auto_new_f(&cap_f, &m) == PROJCAP_OK, "auto_new_f");
        CHECK(projcap_auto_sample_f(&m, (float)s, (float)t, &v) == PROJCAP_OK, "auto_sample_f");
        CHECK(projcap_auto_invert_f(&m, v, st_f) == PROJCAP_OK, "auto_invert_f");
    } else if (radial) {
        projcap_radial_f m;
        CHECK((radial == 3   ? projcap_radial_new_many_f(&cap_f, &m)
               : radial == 2 ? projcap_radial_new_single_f(&cap_f, &m)
                             : projcap_radial_new_f(&cap_f, &m)) == PROJCAP_OK, "radial_new_f");
        CHECK(projcap_radial_sample_f(&m, (float)s, (float)t, &v) == PROJCAP_OK, "radial_sample_f");
        CHECK(projcap_radial_invert_f(&m, v, st_f) == PROJCAP_OK, "radial_invert_f");
    } else {
        projcap_parallel_f m;
        CHECK(projcap_parallel_new_f(&cap_f, &m) == PROJCAP_OK, "parallel_new_f");
        CHECK(projcap_parallel_sample_f(&m, (float)s, (float)t, &v) == PROJCAP_OK, "parallel_sample_f");
        CHECK(projcap_parallel_invert_f(&m, v, st_f) == PROJCAP_OK, "parallel_invert_f");
    }
    e = dist(v.x, v.y, v.z, x, y, z);
    if (e > worst_f) worst_f = e;
    CHECK(e <= TOL_DIR_F, "f32 %s alpha=%.9g beta=%.9g s=%g t=%g: off by %g",
          radial == 4 ? "auto" : radial ? "radial" : "parallel", alpha, beta, s, t, e);
    double est_f = fmax(fabs(st_f[0] - (float)s), fabs(st_f[1] - (float)t));
    if (est_f > worst_st_f) worst_st_f = est_f;
    if (radial < 2) rows++;
}

static void error_codes(void) {
    projcap_cap_f cap;
    projcap_frame_f frame;
    CHECK(projcap_cap_from_angles_f(NAN, 0.1f, &cap) == PROJCAP_ERROR_NOT_FINITE, "NaN alpha");
    CHECK(projcap_cap_from_angles_f(2.0f, 0.1f, &cap) == PROJCAP_ERROR_APERTURE, "alpha 2");
    CHECK(projcap_cap_from_angles_f(0.3f, 2.0f, &cap) == PROJCAP_ERROR_ELEVATION, "beta 2");
    CHECK(projcap_cap_from_angles_f(0.3f, 0.1f, NULL) == PROJCAP_ERROR_NULL, "null out");
    projcap_vec3f o = {0, 0, 0}, n = {0, 0, 1}, c = {0.5f, 0, 0}, zero = {0, 0, 0};
    CHECK(projcap_cap_from_sphere_f(o, n, c, 1.0f, &cap, &frame) == PROJCAP_ERROR_INSIDE_LIGHT, "inside");
    CHECK(projcap_cap_from_sphere_f(o, zero, c, 0.1f, &cap, &frame) == PROJCAP_ERROR_DEGENERATE, "zero normal");
    CHECK(projcap_cap_from_distant_f(n, c, 0.01f, &cap, &frame) == PROJCAP_OK, "distant");
    /* A hidden cap: nothing to sample. */
    projcap_cap_d hidden;
    CHECK(projcap_cap_from_angles_d(0.1, -0.2, &hidden) == PROJCAP_OK, "hidden cap");
    projcap_parallel_d pm;
    CHECK(projcap_parallel_new_d(&hidden, &pm) == PROJCAP_OK, "hidden map");
    projcap_vec3d d;
    CHECK(projcap_parallel_sample_d(&pm, 0.5, 0.5, &d) == PROJCAP_NOTHING, "hidden sample");
    CHECK(projcap_cap_projected_solid_angle_d(&hidden) == 0.0, "hidden F");
    CHECK(projcap_parallel_sample_d(NULL, 0.5, 0.5, &d) == PROJCAP_ERROR_NULL, "null map");
    CHECK(projcap_parallel_pdf_d(NULL, d) == 0.0, "null pdf");
    projcap_radial_d rm;
    CHECK(projcap_radial_new_many_d(NULL, &rm) == PROJCAP_ERROR_NULL, "null cap, many");
    CHECK(projcap_radial_new_many_d(&hidden, NULL) == PROJCAP_ERROR_NULL, "null out, many");
    CHECK(projcap_radial_new_many_d(&hidden, &rm) == PROJCAP_OK, "hidden map, many");
    CHECK(projcap_radial_sample_d(&rm, 0.5, 0.5, &d) == PROJCAP_NOTHING, "hidden sample, many");
    /* A sphere light: the frame takes a local direction to world space,
     * towards the light. */
    projcap_vec3d od = {0, 0, 0}, nd = {0, 0, 1}, cd = {3, 1, 0.5};
    projcap_cap_d sc;
    projcap_frame_d fr;
    CHECK(projcap_cap_from_sphere_d(od, nd, cd, 1.0, &sc, &fr) == PROJCAP_OK, "sphere");
    projcap_cone_d cone;
    CHECK(projcap_cone_new_d(&sc, &cone) == PROJCAP_OK, "cone");
    CHECK(projcap_cone_sample_d(&cone, 0.0, 0.0, &d) == PROJCAP_OK, "cone sample");
    projcap_vec3d w = projcap_frame_to_world_d(&fr, d);
    double len = sqrt(cd.x * cd.x + cd.y * cd.y + cd.z * cd.z);
    double cosang = (w.x * cd.x + w.y * cd.y + w.z * cd.z) / len;
    /* s = 0 is the cone's centre: the direction to the light's centre. */
    CHECK(fabs(cosang - 1.0) < 1e-12, "cone centre %g", cosang);
}

/* 37 points (s, t) of the unit square in both precisions, from seed. */
static void points(float st_f[74], double st_d[74], unsigned long long x) {
    for (int i = 0; i < 74; i++) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        st_d[i] = (double)(x >> 11) / 9007199254740992.0;
        st_f[i] = (float)st_d[i];
    }
}

/* The batch functions against the single-sample ones, bit for bit, for
 * every sampler and precision on a fully visible cap (the radial map's
 * batches of 16, and a tail), an ellipse + lune, a lune and a thin lune
 * (the parallel map's batches of 16); their error
 * codes; a hidden cap writes nothing. */
#define BATCH_CASE(T, V, MAP, NEW, SAMPLE, BATCHFN, CAP)                          \
    do {                                                                       \
        MAP m;                                                                 \
        CHECK(NEW(&(CAP), &m) == PROJCAP_OK, #NEW);                            \
        V out[37];                                                             \
        CHECK(BATCHFN(&m, st_##T, 37, out) == PROJCAP_OK, #BATCHFN);           \
        for (int i = 0; i < 37; i++) {                                         \
            V one;                                                             \
            CHECK(SAMPLE(&m, st_##T[2 * i], st_##T[2 * i + 1], &one) == PROJCAP_OK, #SAMPLE); \
            CHECK(memcmp(&one, &out[i], sizeof one) == 0, "%s point %d", #BATCHFN, i);     \
        }                                                                      \
        CHECK(BATCHFN(&m, NULL, 0, NULL) == PROJCAP_OK, "%s empty", #BATCHFN);  \
        CHECK(BATCHFN(&m, NULL, 3, out) == PROJCAP_ERROR_NULL, "%s null st", #BATCHFN); \
        CHECK(BATCHFN(&m, st_##T, 3, NULL) == PROJCAP_ERROR_NULL, "%s null out", #BATCHFN); \
        CHECK(BATCHFN(NULL, st_##T, 3, out) == PROJCAP_ERROR_NULL, "%s null map", #BATCHFN); \
    } while (0)

static void batches(void) {
    float st_f[74];
    double st_d[74];
    points(st_f, st_d, 18);
    const double angles[4][2] = {{0.3, 1.0}, {0.3, 0.1}, {0.3, -0.1}, {0.3, -0.2999}};
    for (int k = 0; k < 4; k++) {
        projcap_cap_f cf;
        projcap_cap_d cd;
        CHECK(projcap_cap_from_angles_f((float)angles[k][0], (float)angles[k][1], &cf) == PROJCAP_OK, "batch cap_f");
        CHECK(projcap_cap_from_angles_d(angles[k][0], angles[k][1], &cd) == PROJCAP_OK, "batch cap_d");
        BATCH_CASE(f, projcap_vec3f, projcap_parallel_f, projcap_parallel_new_f, projcap_parallel_sample_f, projcap_parallel_sample_batch_f, cf);
        BATCH_CASE(f, projcap_vec3f, projcap_radial_f, projcap_radial_new_f, projcap_radial_sample_f, projcap_radial_sample_batch_f, cf);
        BATCH_CASE(f, projcap_vec3f, projcap_auto_f, projcap_auto_new_f, projcap_auto_sample_f, projcap_auto_sample_batch_f, cf);
        BATCH_CASE(f, projcap_vec3f, projcap_cone_f, projcap_cone_new_f, projcap_cone_sample_f, projcap_cone_sample_batch_f, cf);
        BATCH_CASE(d, projcap_vec3d, projcap_parallel_d, projcap_parallel_new_d, projcap_parallel_sample_d, projcap_parallel_sample_batch_d, cd);
        BATCH_CASE(d, projcap_vec3d, projcap_radial_d, projcap_radial_new_d, projcap_radial_sample_d, projcap_radial_sample_batch_d, cd);
        BATCH_CASE(d, projcap_vec3d, projcap_auto_d, projcap_auto_new_d, projcap_auto_sample_d, projcap_auto_sample_batch_d, cd);
        BATCH_CASE(d, projcap_vec3d, projcap_cone_d, projcap_cone_new_d, projcap_cone_sample_d, projcap_cone_sample_batch_d, cd);
    }
    /* A hidden cap: nothing to sample, nothing written. */
    projcap_cap_f hidden;
    CHECK(projcap_cap_from_angles_f(0.1f, -0.2f, &hidden) == PROJCAP_OK, "batch hidden cap");
    projcap_radial_f rm;
    CHECK(projcap_radial_new_f(&hidden, &rm) == PROJCAP_OK, "batch hidden map");
    projcap_vec3f marker[2] = {{9, 9, 9}, {9, 9, 9}};
    CHECK(projcap_radial_sample_batch_f(&rm, st_f, 2, marker) == PROJCAP_NOTHING, "batch hidden");
    CHECK(marker[0].x == 9 && marker[1].z == 9, "batch hidden wrote");
    projcap_auto_f am;
    CHECK(projcap_auto_new_f(&hidden, &am) == PROJCAP_OK, "batch hidden auto map");
    CHECK(projcap_auto_sample_batch_f(&am, st_f, 2, marker) == PROJCAP_NOTHING, "batch hidden auto");
    CHECK(marker[0].x == 9 && marker[1].z == 9, "batch hidden auto wrote");
}

/* The auto map from the angles: the same samples, bit for bit, as the cap
 * from the angles and auto_new's map (each case, the edges, tiny caps), by
 * _sample and by _sample_batch; for refused angles the cap constructor's
 * error code and nothing written; a null output is an error. */
#define FROM_ANGLES_CASE(T, V, CAP, MAP, CAPFN, NEWFN, FAFN, SAMPLE, BATCHFN, A, B)       \
    do {                                                                                 \
        CAP cap;                                                                         \
        MAP want, got;                                                                   \
        memset(&got, 0xA5, sizeof got);                                                  \
        MAP untouched = got;                                                             \
        int rc = CAPFN(A, B, &cap);                                                      \
        int rc_fa = FAFN(A, B, &got);                                                    \
        CHECK(rc == rc_fa, "%s(%g, %g): %d against %d", #FAFN, (double)(A), (double)(B), \
              rc_fa, rc);                                                                \
        if (rc != PROJCAP_OK) {                                                          \
            CHECK(memcmp(&got, &untouched, sizeof got) == 0, "%s wrote on error", #FAFN); \
            break;                                                                       \
        }                                                                                \
        CHECK(NEWFN(&cap, &want) == PROJCAP_OK, #NEWFN);                                 \
        V bw[37], bg[37];                                                                \
        for (int i = 0; i < 37; i++) {                                                   \
            V vw, vg;                                                                    \
            int rw = SAMPLE(&want, st_##T[2 * i], st_##T[2 * i + 1], &vw);               \
            int rg = SAMPLE(&got, st_##T[2 * i], st_##T[2 * i + 1], &vg);                \
            CHECK(rw == rg && (rw != PROJCAP_OK || memcmp(&vw, &vg, sizeof vw) == 0),    \
                  "%s(%g, %g) point %d", #FAFN, (double)(A), (double)(B), i);            \
        }                                                                                \
        int rbw = BATCHFN(&want, st_##T, 37, bw);                                        \
        int rbg = BATCHFN(&got, st_##T, 37, bg);                                         \
        CHECK(rbw == rbg && (rbw != PROJCAP_OK || memcmp(bw, bg, sizeof bw) == 0),       \
              "%s(%g, %g) batch", #FAFN, (double)(A), (double)(B));                      \
    } while (0)

static void from_angles(void) {
    float st_f[74];
    double st_d[74];
    points(st_f, st_d, 24);
    st_f[0] = st_f[1] = 0.0f;
    st_d[2] = st_d[3] = 1.0;
    const double angles[][2] = {
        {0.3, 1.0}, {0.3, 0.3}, {0.3, 1.5707963267948966}, {0.3, 0.1}, {0.3, 0.0},
        {0.3, -0.1}, {0.3, -0.2999}, {0.3, -0.3}, {0.1, -0.2}, {1e-30, 0.5},
        {1.5707963267948966, 0.2}, {1.5707963267948966, -1.5707963267948966},
        {0.0, 0.5}, {-0.1, 0.5}, {2.0, 0.5}, {0.3, 2.0}, {NAN, 0.5}, {0.3, INFINITY}};
    for (size_t k = 0; k < sizeof angles / sizeof angles[0]; k++) {
        double a = angles[k][0], b = angles[k][1];
        FROM_ANGLES_CASE(f, projcap_vec3f, projcap_cap_f, projcap_auto_f, projcap_cap_from_angles_f,
                         projcap_auto_new_f, projcap_auto_from_angles_f, projcap_auto_sample_f,
                         projcap_auto_sample_batch_f, (float)a, (float)b);
        FROM_ANGLES_CASE(d, projcap_vec3d, projcap_cap_d, projcap_auto_d, projcap_cap_from_angles_d,
                         projcap_auto_new_d, projcap_auto_from_angles_d, projcap_auto_sample_d,
                         projcap_auto_sample_batch_d, a, b);
    }
    CHECK(projcap_auto_from_angles_f(0.3f, 0.1f, NULL) == PROJCAP_ERROR_NULL, "from angles null f");
    CHECK(projcap_auto_from_angles_d(0.3, 0.1, NULL) == PROJCAP_ERROR_NULL, "from angles null d");
}

/* The auto map from a scene: its map and frame those of the cap constructor
 * and auto_new, the samples bit for bit; for refused input the cap
 * constructor's error code and nothing written (map nor frame). */
#define SCENE_CASE(T, V, CAP, MAP, FRAME, RC_CAP, RC_FA, SAMPLE, NEWFN, AT)               \
    do {                                                                                 \
        CAP cap;                                                                         \
        FRAME fw, fg;                                                                    \
        MAP want, got;                                                                   \
        memset(&got, 0xA5, sizeof got);                                                  \
        memset(&fg, 0xA5, sizeof fg);                                                    \
        MAP untouched = got;                                                             \
        FRAME frame_untouched = fg;                                                      \
        int rc = RC_CAP;                                                                 \
        int rc_fa = RC_FA;                                                               \
        CHECK(rc == rc_fa, "%s: %d against %d", AT, rc_fa, rc);                          \
        if (rc != PROJCAP_OK) {                                                          \
            CHECK(memcmp(&got, &untouched, sizeof got) == 0 &&                           \
                  memcmp(&fg, &frame_untouched, sizeof fg) == 0, "%s wrote on error", AT); \
            break;                                                                       \
        }                                                                                \
        CHECK(memcmp(&fw, &fg, sizeof fw) == 0, "%s frame", AT);                         \
        CHECK(NEWFN(&cap, &want) == PROJCAP_OK, #NEWFN);                                 \
        for (int i = 0; i < 37; i++) {                                                   \
            V vw, vg;                                                                    \
            int rw = SAMPLE(&want, st_##T[2 * i], st_##T[2 * i + 1], &vw);               \
            int rg = SAMPLE(&got, st_##T[2 * i], st_##T[2 * i + 1], &vg);                \
            CHECK(rw == rg && (rw != PROJCAP_OK || memcmp(&vw, &vg, sizeof vw) == 0),    \
                  "%s point %d", AT, i);                                                 \
        }                                                                                \
    } while (0)

static void from_scenes(void) {
    float st_f[74];
    double st_d[74];
    points(st_f, st_d, 25);
    /* Light centres (or directions) above, across and below the horizon of
     * a tilted normal, a point inside the light, a zero normal, bad radii. */
    const double scenes[][8] = {
        /* nx, ny, nz, cx, cy, cz, radius, angular radius */
        {0.1, 0.2, 1.0, 1.0, 2.0, 5.0, 1.0, 0.3},   {0.1, 0.2, 1.0, 3.0, 1.0, 0.3, 1.0, 0.3},
        {0.0, 0.0, 1.0, 2.0, 1.0, -0.3, 1.0, 0.4},  {0.0, 0.0, 1.0, 2.0, 0.0, -3.0, 1.0, 0.4},
        {0.0, 0.0, 1.0, 0.0, 0.0, 4.0, 1.0, 1.5707963267948966},
        {0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 1.0, 0.0},   {0.0, 0.0, 0.0, 3.0, 0.0, 1.0, 1.0, 0.3},
        {0.0, 0.0, 1.0, 3.0, 0.0, 1.0, -1.0, 2.0},  {0.0, 0.0, 1.0, 3.0, 0.0, 1.0, NAN, NAN},
        {0.0, 0.0, 1.0, INFINITY, 0.0, 1.0, 1.0, INFINITY}, {0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.3}};
    char at[64];
    for (size_t k = 0; k < sizeof scenes / sizeof scenes[0]; k++) {
        const double *q = scenes[k];
        projcap_vec3f pf = {0.5f, -0.25f, 0.0f}, nf = {(float)q[0], (float)q[1], (float)q[2]};
        projcap_vec3f cf = {pf.x + (float)q[3], pf.y + (float)q[4], pf.z + (float)q[5]};
        projcap_vec3d pd = {0.5, -0.25, 0.0}, nd = {q[0], q[1], q[2]};
        projcap_vec3d cd = {pd.x + q[3], pd.y + q[4], pd.z + q[5]};
        projcap_vec3d ld = {q[3], q[4], q[5]};
        projcap_vec3f lf = {(float)q[3], (float)q[4], (float)q[5]};
        snprintf(at, sizeof at, "sphere scene %d", (int)k);
        SCENE_CASE(f, projcap_vec3f, projcap_cap_f, projcap_auto_f, projcap_frame_f,
                   projcap_cap_from_sphere_f(pf, nf, cf, (float)q[6], &cap, &fw),
                   projcap_auto_from_sphere_f(pf, nf, cf, (float)q[6], &got, &fg),
                   projcap_auto_sample_f, projcap_auto_new_f, at);
        SCENE_CASE(d, projcap_vec3d, projcap_cap_d, projcap_auto_d, projcap_frame_d,
                   projcap_cap_from_sphere_d(pd, nd, cd, q[6], &cap, &fw),
                   projcap_auto_from_sphere_d(pd, nd, cd, q[6], &got, &fg),
                   projcap_auto_sample_d, projcap_auto_new_d, at);
        snprintf(at, sizeof at, "distant scene %d", (int)k);
        SCENE_CASE(f, projcap_vec3f, projcap_cap_f, projcap_auto_f, projcap_frame_f,
                   projcap_cap_from_distant_f(nf, lf, (float)q[7], &cap, &fw),
                   projcap_auto_from_distant_f(nf, lf, (float)q[7], &got, &fg),
                   projcap_auto_sample_f, projcap_auto_new_f, at);
        SCENE_CASE(d, projcap_vec3d, projcap_cap_d, projcap_auto_d, projcap_frame_d,
                   projcap_cap_from_distant_d(nd, ld, q[7], &cap, &fw),
                   projcap_auto_from_distant_d(nd, ld, q[7], &got, &fg),
                   projcap_auto_sample_d, projcap_auto_new_d, at);
    }
    projcap_vec3f o = {0, 0, 0}, up = {0, 0, 1}, c = {3, 0, 1};
    projcap_auto_f m;
    projcap_frame_f fr;
    CHECK(projcap_auto_from_sphere_f(o, up, c, 1.0f, NULL, &fr) == PROJCAP_ERROR_NULL, "sphere null map");
    CHECK(projcap_auto_from_sphere_f(o, up, c, 1.0f, &m, NULL) == PROJCAP_ERROR_NULL, "sphere null frame");
    CHECK(projcap_auto_from_distant_f(up, c, 0.1f, NULL, &fr) == PROJCAP_ERROR_NULL, "distant null map");
    CHECK(projcap_auto_from_distant_f(up, c, 0.1f, &m, NULL) == PROJCAP_ERROR_NULL, "distant null frame");
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s SAMPLE_TRUTH.csv\n", argv[0]);
        return 2;
    }
    FILE *f = fopen(argv[1], "r");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    char line[1024];
    if (!fgets(line, sizeof line, f)) return 2; /* header */
    while (fgets(line, sizeof line, f)) {
        char map[16];
        double a, b, s, t, x, y, z;
        if (sscanf(line, "%15[^,],%lf,%lf,%lf,%lf,%lf,%lf,%lf", map, &a, &b, &s, &t, &x, &y, &z) != 8) {
            CHECK(0, "unreadable row: %s", line);
            continue;
        }
        /* The auto map on the rows of the map it chooses (section 19 of
         * docs/math.md: a lune, the parallel map; an ellipse + lune, the
         * cut-disk map, which the C ABI has only through it; else the
         * radial map). */
        if (strcmp(map, "cutdisk") == 0) {
            if (b < a) sample_row(4, a, b, s, t, x, y, z);
            continue;
        }
        int radial = strcmp(map, "radial") == 0;
        sample_row(radial, a, b, s, t, x, y, z);
        /* The radial rows again, with the one-sample and many-sample set-ups. */
        if (radial) {
            sample_row(2, a, b, s, t, x, y, z);
            sample_row(3, a, b, s, t, x, y, z);
        }
        if (radial ? b >= a : b < 0.0) sample_row(4, a, b, s, t, x, y, z);
    }
    fclose(f);
    error_codes();
    batches();
    from_angles();
    from_scenes();
    CHECK(worst_st_f <= TOL_ST_F && worst_st_d <= TOL_ST_D, "round trip");
    CHECK(rows > 5000 && f64_skipped <= 180, "%d rows, %d outside f64's domain", rows, f64_skipped);
    printf("capi: %d truth rows (%d in f32 alone); worst direction error %.2e (f32) %.2e (f64), "
           "worst round trip %.2e (f32) %.2e (f64)\n",
           rows, f64_skipped, worst_f, worst_d, worst_st_f, worst_st_d);
    printf("%d passed, %d failed\n", checks - failures, failures);
    return failures == 0 ? 0 : 1;
}
