/* brownout's C API: the brownout physics and its off-screen renderer for
 * programs in any language (README.md, Using brownout as a library).
 *
 *   brownout_model* model;      once: a scene file, or presets
 *   brownout_model_from_scene("scene.yaml", &model);
 *   brownout_state* state;      the evolving simulation of that model
 *   brownout_state_create(model, &state);
 *   every frame (60 Hz):
 *     brownout_update(state, &pose, height_above_terrain_m, dt_s);
 *     brownout_read_clusters(state, clusters, capacity, &count);  draw them,
 *     or brownout_render(renderer, state, &pose, &camera, rgba, size);
 *
 * Every call that can fail returns a brownout_status; on failure
 * brownout_last_error() says why, naming the file, line and key for bad
 * input. No C++ exception leaves the library. Handles are opaque; a model
 * may be shared by many states and renderers and destroyed in any order
 * (each holds what it needs). A state or renderer is used by one thread at
 * a time; different ones may run on different threads. Units are SI:
 * metres, seconds, kilograms, radians. World frame: x east, y north, z up.
 */
#ifndef BROWNOUT_H
#define BROWNOUT_H

#include <stddef.h>

#include "brownout_version.h"

#if defined(__GNUC__)
#define BROWNOUT_API __attribute__((visibility("default")))
#else
#define BROWNOUT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum brownout_status {
  BROWNOUT_OK = 0,
  BROWNOUT_ERROR_NULL_ARGUMENT = 1,    /* a pointer the call needs is NULL */
  BROWNOUT_ERROR_INVALID_ARGUMENT = 2, /* a value out of its range: dt <= 0, a NaN, a size <= 0 */
  BROWNOUT_ERROR_BAD_INPUT = 3,        /* a scene, preset or file the model cannot use ("file:line: key: ...") */
  BROWNOUT_ERROR_BUFFER_TOO_SMALL = 4, /* the caller's array is smaller than the call needs */
  BROWNOUT_ERROR_SYSTEM = 5,           /* the machine cannot: no GL context, no shaders, the wake diverged */
  BROWNOUT_ERROR_INTERNAL = 6          /* out of memory, or a bug in brownout */
} brownout_status;

/* These three cannot fail; the strings stay valid (the last error until the
 * thread's next brownout call). */
BROWNOUT_API const char* brownout_version(void); /* "MAJOR.MINOR.PATCH" of the library */
/* Why the calling thread's last call failed; "" after a call that succeeded. */
BROWNOUT_API const char* brownout_last_error(void);
BROWNOUT_API const char* brownout_status_name(brownout_status status); /* "BROWNOUT_OK", ... */

/* Where the library reads its shaders and aircraft presets: PREFIX/share/brownout
 * of its installation, or the source tree it was built from (scenes/ beside them). */
BROWNOUT_API brownout_status brownout_data_dir(const char** dir);

/* ---- The model: what flies over what (immutable) ---- */

typedef struct brownout_model brownout_model;

/* A scene file (docs/scene-format.md) with an `aircraft` and a
 * `ground_cover`: their physics, and for the renderer its terrain, sun and
 * sky, and any clusters of its own. */
BROWNOUT_API brownout_status brownout_model_from_scene(const char* scene_path, brownout_model** model);

typedef struct brownout_description {
  const char* aircraft_preset;     /* "UH-60M", "CH-47F", "Bell-407" or "ARH-70" (any case) */
  double mass_kg;                  /* operating mass, kg; 0: the preset's maximum gross weight */
  const char* ground_cover_preset; /* "desert_sand", "fine_dust", ... (docs/scene-format.md) */
  double wind_speed_m_s;           /* at 10 m above the ground, m/s (log law below) */
  double wind_from_rad;            /* where the wind blows from, clockwise from north, rad */
} brownout_description;

/* Presets over flat ground: no terrain mesh, so the renderer draws sky and dust. */
BROWNOUT_API brownout_status brownout_model_from_description(const brownout_description* description,
                                                             brownout_model** model);
/* NULL is accepted (nothing to do). */
BROWNOUT_API brownout_status brownout_model_destroy(brownout_model* model);

/* ---- The state: the simulation the host advances ---- */

typedef struct brownout_state brownout_state;

/* Where the aircraft is at the end of a frame (the host owns it). */
typedef struct brownout_pose {
  double position[3];     /* body origin, world frame, m */
  double velocity[3];     /* world, m/s */
  double acceleration[3]; /* world, m/s^2: the rotors carry the weight plus this */
  double heading_rad;     /* clockwise from north */
  double pitch_rad;       /* nose up + */
  double roll_rad;        /* right side down + */
} brownout_pose;

/* One Gaussian dust cluster: what an image generator draws as a billboard. */
typedef struct brownout_cluster {
  double position[3];       /* centroid, world frame, m */
  double sigma_m;           /* Gaussian spread, m */
  double particle_radius_m; /* a = D / 2, m */
  double count;             /* particles */
  double opacity;           /* 1 - exp(-tau(0)): alpha through the centre */
  unsigned long long id;    /* the cluster's name for life, from 1 in the order of release, never
                               reused in the state: track clusters by it */
  double age_s;             /* s since lift-off */
  double origin[3];         /* where it was released, world frame, m: brownout's renderer reads its
                               detail noise at x - position + origin, so lumps move with the dust */
} brownout_cluster;

BROWNOUT_API brownout_status brownout_state_create(const brownout_model* model, brownout_state** state);
BROWNOUT_API brownout_status brownout_state_destroy(brownout_state* state); /* NULL accepted */

/* Advances the wake and the dust by dt (> 0, s) to the aircraft's `pose`
 * at `height_above_terrain_m` (body origin above the ground below it). A
 * call refused for its arguments changes nothing. */
BROWNOUT_API brownout_status brownout_update(brownout_state* state, const brownout_pose* pose,
                                             double height_above_terrain_m, double dt_s);
BROWNOUT_API brownout_status brownout_state_time(const brownout_state* state, double* time_s);
BROWNOUT_API brownout_status brownout_cluster_count(const brownout_state* state, size_t* count);
/* Copies the clusters into clusters[0 .. *count). With capacity below the
 * number of clusters nothing is copied, *count says how many there are and
 * the call returns BROWNOUT_ERROR_BUFFER_TOO_SMALL; `clusters` may be NULL
 * when capacity is 0. */
BROWNOUT_API brownout_status brownout_read_clusters(const brownout_state* state, brownout_cluster* clusters,
                                                    size_t capacity, size_t* count);

/* ---- The off-screen renderer (OSMesa or EGL, no GPU, no window) ---- */

typedef struct brownout_renderer brownout_renderer;

typedef struct brownout_camera {
  double position[3];      /* eye, world frame, m */
  double look_at[3];       /* a point it looks at, world frame, m */
  double vertical_fov_rad; /* full vertical angle, (0, pi) */
} brownout_camera;

/* A renderer of width x height pixels for the model's terrain, sky and
 * aircraft. gl_backend: "osmesa", "egl" (Mesa >= 25.1 has no OSMesa) or
 * NULL for "osmesa". */
BROWNOUT_API brownout_status brownout_renderer_create(const brownout_model* model, int width, int height,
                                                      const char* gl_backend, brownout_renderer** renderer);
BROWNOUT_API brownout_status brownout_renderer_destroy(brownout_renderer* renderer); /* NULL accepted */

/* Draws one frame into rgba (8 bits a channel, top row first, width * height
 * * 4 bytes; rgba_size says how many the caller has): the dust of `state`
 * (NULL: none), the aircraft at `aircraft` (NULL: not drawn) with its
 * blades where they are at the state's time (t = 0 without one), seen from
 * `camera`. How it is drawn (lighting, the shutter's time, samples a
 * pixel, the dust's detail) is the model's scene's, or the defaults
 * (docs/scene-format.md) for a model without one. */
BROWNOUT_API brownout_status brownout_render(brownout_renderer* renderer, const brownout_state* state,
                                             const brownout_pose* aircraft, const brownout_camera* camera,
                                             unsigned char* rgba, size_t rgba_size);

#ifdef __cplusplus
}
#endif

#endif /* BROWNOUT_H */
