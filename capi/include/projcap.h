/*
 * projcap.h: the C ABI of projcap (capi/ of the projcap repository).
 *
 * Sampling spherical and distant lights in proportion to projected solid
 * angle (Urena & Georgiev, EGSR 2018): caps from angles, from a sphere and
 * from a distant light, the parallel and radial maps, the map chosen per cap
 * for speed (auto: the radial map on fully visible caps, the cut-disk map
 * on ellipse + lunes, the parallel map on lunes; the one to reach for) and
 * the cone sampler,
 * in float (suffix _f) and double (suffix _d). Directions are in the local
 * frame of the cap (z = the surface normal); projcap_frame_to_world_* maps
 * them to world space.
 *
 * Errors are return codes (PROJCAP_OK = 0); nothing panics or aborts. The
 * state types are opaque, caller-allocated and plain bytes: pass only
 * objects filled by a successful constructor of this library, copy them
 * freely. Null pointers give PROJCAP_ERROR_NULL (or 0 for the functions
 * returning a value).
 *
 * Checked against the Rust side by capi/src/lib.rs's tests: edit both.
 */
#ifndef PROJCAP_H
#define PROJCAP_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PROJCAP_OK 0
#define PROJCAP_ERROR_NOT_FINITE 1
#define PROJCAP_ERROR_APERTURE 2
#define PROJCAP_ERROR_ELEVATION 3
#define PROJCAP_ERROR_DEGENERATE 4
#define PROJCAP_ERROR_INSIDE_LIGHT 5
#define PROJCAP_ERROR_NULL 6
#define PROJCAP_NOTHING 7

/* ---- float (suffix _f) ---- */

typedef struct { float x, y, z; } projcap_vec3f;
typedef struct { projcap_vec3f x, y, z; } projcap_frame_f;
typedef struct { uint64_t opaque[24]; } projcap_cap_f;
typedef struct { uint64_t opaque[32]; } projcap_parallel_f;
typedef struct { uint64_t opaque[64]; } projcap_radial_f;
typedef struct { uint64_t opaque[64]; } projcap_auto_f;
typedef struct { uint64_t opaque[4]; } projcap_cone_f;

int32_t projcap_cap_from_angles_f(float alpha, float beta, projcap_cap_f *out);
int32_t projcap_cap_from_sphere_f(projcap_vec3f point, projcap_vec3f normal, projcap_vec3f centre, float radius, projcap_cap_f *out_cap, projcap_frame_f *out_frame);
int32_t projcap_cap_from_distant_f(projcap_vec3f normal, projcap_vec3f direction, float angular_radius, projcap_cap_f *out_cap, projcap_frame_f *out_frame);
float projcap_cap_projected_solid_angle_f(const projcap_cap_f *cap);
projcap_vec3f projcap_frame_to_world_f(const projcap_frame_f *frame, projcap_vec3f local);

int32_t projcap_parallel_new_f(const projcap_cap_f *cap, projcap_parallel_f *out);
int32_t projcap_parallel_sample_f(const projcap_parallel_f *map, float s, float t, projcap_vec3f *out);
/* n points (s, t) = (st[2i], st[2i + 1]) into out[0..n], each bit for bit the _sample
 * function's; PROJCAP_NOTHING (nothing written) for a hidden cap. The radial map computes a
 * fully visible cap's points 16 at a time, the parallel map a lune's searches side by side. */
int32_t projcap_parallel_sample_batch_f(const projcap_parallel_f *map, const float *st, size_t n, projcap_vec3f *out);
float projcap_parallel_pdf_f(const projcap_parallel_f *map, projcap_vec3f direction);
float projcap_parallel_weight_f(const projcap_parallel_f *map, projcap_vec3f direction);
int32_t projcap_parallel_invert_f(const projcap_parallel_f *map, projcap_vec3f direction, float out_st[2]);

int32_t projcap_radial_new_f(const projcap_cap_f *cap, projcap_radial_f *out);
/* The same map set up for one or a few samples of the cap (no lune set-up evaluations). */
int32_t projcap_radial_new_single_f(const projcap_cap_f *cap, projcap_radial_f *out);
/* The same map set up for many samples of the cap (a lune's inverse fitted at set-up where
 * that holds; it pays from about two dozen samples). */
int32_t projcap_radial_new_many_f(const projcap_cap_f *cap, projcap_radial_f *out);
int32_t projcap_radial_sample_f(const projcap_radial_f *map, float s, float t, projcap_vec3f *out);
int32_t projcap_radial_sample_batch_f(const projcap_radial_f *map, const float *st, size_t n, projcap_vec3f *out);
float projcap_radial_pdf_f(const projcap_radial_f *map, projcap_vec3f direction);
float projcap_radial_weight_f(const projcap_radial_f *map, projcap_vec3f direction);
int32_t projcap_radial_invert_f(const projcap_radial_f *map, projcap_vec3f direction, float out_st[2]);

/* The radial map or, on a lune, the parallel map: the cheaper exact map for the cap's case. */
int32_t projcap_auto_new_f(const projcap_cap_f *cap, projcap_auto_f *out);
/* The same map from the angles (radians), bit for bit that of projcap_cap_from_angles_f and
 * projcap_auto_new_f, without the cap built and copied on its own: the constructor for one
 * sample a cap. For angles the cap constructor refuses, its error code, and nothing written. */
int32_t projcap_auto_from_angles_f(float alpha, float beta, projcap_auto_f *out);
/* The same map of a sphere light or a distant light, with the cap's frame: bit for bit those of
 * projcap_cap_from_sphere_f / projcap_cap_from_distant_f and projcap_auto_new_f, without
 * the cap built and copied on its own. For a scene the cap constructor refuses, its error code,
 * and nothing written. */
int32_t projcap_auto_from_sphere_f(projcap_vec3f point, projcap_vec3f normal, projcap_vec3f centre, float radius, projcap_auto_f *out_map, projcap_frame_f *out_frame);
int32_t projcap_auto_from_distant_f(projcap_vec3f normal, projcap_vec3f direction, float angular_radius, projcap_auto_f *out_map, projcap_frame_f *out_frame);
int32_t projcap_auto_sample_f(const projcap_auto_f *map, float s, float t, projcap_vec3f *out);
int32_t projcap_auto_sample_batch_f(const projcap_auto_f *map, const float *st, size_t n, projcap_vec3f *out);
float projcap_auto_pdf_f(const projcap_auto_f *map, projcap_vec3f direction);
float projcap_auto_weight_f(const projcap_auto_f *map, projcap_vec3f direction);
int32_t projcap_auto_invert_f(const projcap_auto_f *map, projcap_vec3f direction, float out_st[2]);

int32_t projcap_cone_new_f(const projcap_cap_f *cap, projcap_cone_f *out);
int32_t projcap_cone_sample_f(const projcap_cone_f *map, float s, float t, projcap_vec3f *out);
int32_t projcap_cone_sample_batch_f(const projcap_cone_f *map, const float *st, size_t n, projcap_vec3f *out);
float projcap_cone_pdf_f(const projcap_cone_f *map, projcap_vec3f direction);
float projcap_cone_weight_f(const projcap_cone_f *map, projcap_vec3f direction);
int32_t projcap_cone_invert_f(const projcap_cone_f *map, projcap_vec3f direction, float out_st[2]);

/* ---- double (suffix _d) ---- */

typedef struct { double x, y, z; } projcap_vec3d;
typedef struct { projcap_vec3d x, y, z; } projcap_frame_d;
typedef struct { uint64_t opaque[48]; } projcap_cap_d;
typedef struct { uint64_t opaque[64]; } projcap_parallel_d;
typedef struct { uint64_t opaque[128]; } projcap_radial_d;
typedef struct { uint64_t opaque[128]; } projcap_auto_d;
typedef struct { uint64_t opaque[8]; } projcap_cone_d;

int32_t projcap_cap_from_angles_d(double alpha, double beta, projcap_cap_d *out);
int32_t projcap_cap_from_sphere_d(projcap_vec3d point, projcap_vec3d normal, projcap_vec3d centre, double radius, projcap_cap_d *out_cap, projcap_frame_d *out_frame);
int32_t projcap_cap_from_distant_d(projcap_vec3d normal, projcap_vec3d direction, double angular_radius, projcap_cap_d *out_cap, projcap_frame_d *out_frame);
double projcap_cap_projected_solid_angle_d(const projcap_cap_d *cap);
projcap_vec3d projcap_frame_to_world_d(const projcap_frame_d *frame, projcap_vec3d local);

int32_t projcap_parallel_new_d(const projcap_cap_d *cap, projcap_parallel_d *out);
int32_t projcap_parallel_sample_d(const projcap_parallel_d *map, double s, double t, projcap_vec3d *out);
int32_t projcap_parallel_sample_batch_d(const projcap_parallel_d *map, const double *st, size_t n, projcap_vec3d *out);
double projcap_parallel_pdf_d(const projcap_parallel_d *map, projcap_vec3d direction);
double projcap_parallel_weight_d(const projcap_parallel_d *map, projcap_vec3d direction);
int32_t projcap_parallel_invert_d(const projcap_parallel_d *map, projcap_vec3d direction, double out_st[2]);

int32_t projcap_radial_new_d(const projcap_cap_d *cap, projcap_radial_d *out);
/* The same map set up for one or a few samples of the cap (no lune set-up evaluations). */
int32_t projcap_radial_new_single_d(const projcap_cap_d *cap, projcap_radial_d *out);
/* The same map set up for many samples of the cap (a lune's inverse fitted at set-up where
 * that holds; it pays from about two dozen samples). */
int32_t projcap_radial_new_many_d(const projcap_cap_d *cap, projcap_radial_d *out);
int32_t projcap_radial_sample_d(const projcap_radial_d *map, double s, double t, projcap_vec3d *out);
int32_t projcap_radial_sample_batch_d(const projcap_radial_d *map, const double *st, size_t n, projcap_vec3d *out);
double projcap_radial_pdf_d(const projcap_radial_d *map, projcap_vec3d direction);
double projcap_radial_weight_d(const projcap_radial_d *map, projcap_vec3d direction);
int32_t projcap_radial_invert_d(const projcap_radial_d *map, projcap_vec3d direction, double out_st[2]);

/* The radial map or, on a lune, the parallel map: the cheaper exact map for the cap's case. */
int32_t projcap_auto_new_d(const projcap_cap_d *cap, projcap_auto_d *out);
/* The same map from the angles (radians), bit for bit that of projcap_cap_from_angles_d and
 * projcap_auto_new_d, without the cap built and copied on its own: the constructor for one
 * sample a cap. For angles the cap constructor refuses, its error code, and nothing written. */
int32_t projcap_auto_from_angles_d(double alpha, double beta, projcap_auto_d *out);
/* The same map of a sphere light or a distant light, with the cap's frame: bit for bit those of
 * projcap_cap_from_sphere_d / projcap_cap_from_distant_d and projcap_auto_new_d, without
 * the cap built and copied on its own. For a scene the cap constructor refuses, its error code,
 * and nothing written. */
int32_t projcap_auto_from_sphere_d(projcap_vec3d point, projcap_vec3d normal, projcap_vec3d centre, double radius, projcap_auto_d *out_map, projcap_frame_d *out_frame);
int32_t projcap_auto_from_distant_d(projcap_vec3d normal, projcap_vec3d direction, double angular_radius, projcap_auto_d *out_map, projcap_frame_d *out_frame);
int32_t projcap_auto_sample_d(const projcap_auto_d *map, double s, double t, projcap_vec3d *out);
int32_t projcap_auto_sample_batch_d(const projcap_auto_d *map, const double *st, size_t n, projcap_vec3d *out);
double projcap_auto_pdf_d(const projcap_auto_d *map, projcap_vec3d direction);
double projcap_auto_weight_d(const projcap_auto_d *map, projcap_vec3d direction);
int32_t projcap_auto_invert_d(const projcap_auto_d *map, projcap_vec3d direction, double out_st[2]);

int32_t projcap_cone_new_d(const projcap_cap_d *cap, projcap_cone_d *out);
int32_t projcap_cone_sample_d(const projcap_cone_d *map, double s, double t, projcap_vec3d *out);
int32_t projcap_cone_sample_batch_d(const projcap_cone_d *map, const double *st, size_t n, projcap_vec3d *out);
double projcap_cone_pdf_d(const projcap_cone_d *map, projcap_vec3d direction);
double projcap_cone_weight_d(const projcap_cone_d *map, projcap_vec3d direction);
int32_t projcap_cone_invert_d(const projcap_cone_d *map, projcap_vec3d direction, double out_st[2]);

#ifdef __cplusplus
}
#endif

#endif /* PROJCAP_H */
