/* An example host in C: what a flight simulator does with libbrownout
 * (brownout.h). It hovers a UH-60M low over fine dust (or the aircraft and
 * ground of a scene file) at 60 Hz, prints every simulated second the
 * clusters it would hand its image generator, and at the end renders the
 * view from beside the aircraft into its own RGBA buffer, written as a PPM.
 *
 * usage: host [--seconds S] [--height H] [--scene SCENE.yaml] [--frame OUT.ppm] [--size W H]
 *
 * Build it against an installed brownout (examples/CMakeLists.txt):
 *   cmake -S examples -B build-host -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-host
 * or with pkg-config:
 *   cc host.c $(pkg-config --cflags --libs brownout) -o host
 */
#include <brownout.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Every call returns a status; on failure say why (the library's message
 * names the call and what was wrong) and clean up. */
#define CHECK(call)                                                                         \
  do {                                                                                      \
    const brownout_status status_ = (call);                                                 \
    if (status_ != BROWNOUT_OK) {                                                           \
      fprintf(stderr, "host: %s (%s)\n", brownout_last_error(), brownout_status_name(status_)); \
      goto done;                                                                            \
    }                                                                                       \
  } while (0)

static int write_ppm(const char* path, const unsigned char* rgba, int width, int height) {
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  fprintf(f, "P6\n%d %d\n255\n", width, height);
  for (long i = 0; i < (long)width * height; ++i) fwrite(rgba + 4 * i, 1, 3, f);
  return fclose(f) == 0;
}

int main(int argc, char** argv) {
  double seconds = 3.0, height = 6.0;
  const char* scene = NULL;
  const char* frame = NULL;
  int width = 320, image_height = 180;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = atof(argv[++i]);
    else if (!strcmp(argv[i], "--height") && i + 1 < argc) height = atof(argv[++i]);
    else if (!strcmp(argv[i], "--scene") && i + 1 < argc) scene = argv[++i];
    else if (!strcmp(argv[i], "--frame") && i + 1 < argc) frame = argv[++i];
    else if (!strcmp(argv[i], "--size") && i + 2 < argc) {
      width = atoi(argv[++i]);
      image_height = atoi(argv[++i]);
    } else {
      fprintf(stderr, "usage: host [--seconds S] [--height H] [--scene SCENE.yaml] [--frame OUT.ppm] [--size W H]\n");
      return 2;
    }
  }
  int code = 1;
  brownout_model* model = NULL;
  brownout_state* state = NULL;
  brownout_renderer* renderer = NULL;
  brownout_cluster* clusters = NULL;
  unsigned char* rgba = NULL;
  const char* data = NULL;
  CHECK(brownout_data_dir(&data));
  printf("brownout %s (header %s), data in %s\n", brownout_version(), BROWNOUT_VERSION_STRING, data);

  /* init: a model from the scene, or from presets; the state it evolves. */
  if (scene) {
    CHECK(brownout_model_from_scene(scene, &model));
  } else {
    brownout_description description = {0};
    description.aircraft_preset = "UH-60M";
    description.mass_kg = 22000 * 0.45359237; /* 22,000 lb */
    description.ground_cover_preset = "fine_dust";
    CHECK(brownout_model_from_description(&description, &model));
  }
  CHECK(brownout_state_create(model, &state));

  /* update every frame: the host's own flight, here a hover at `height`
   * over flat ground at z = 0, nose north. */
  brownout_pose pose = {{0, 0, height}, {0, 0, 0}, {0, 0, 0}, 0, 0, 0};
  const int frames = (int)lround(seconds * 60);
  size_t count = 0;
  for (int k = 1; k <= frames; ++k) {
    CHECK(brownout_update(state, &pose, pose.position[2], 1.0 / 60));
    if (k % 60 == 0 || k == frames) {
      CHECK(brownout_cluster_count(state, &count));
      printf("t %5.2f s  height %4.1f m  clusters %zu\n", k / 60.0, pose.position[2], count);
    }
  }

  /* clusters: into the host's own array, as an image generator would
   * take them. */
  CHECK(brownout_cluster_count(state, &count));
  clusters = malloc((count ? count : 1) * sizeof *clusters);
  if (!clusters) goto done;
  CHECK(brownout_read_clusters(state, clusters, count, &count));
  double particles = 0, top = 0;
  for (size_t i = 0; i < count; ++i) {
    particles += clusters[i].count;
    if (clusters[i].position[2] > top) top = clusters[i].position[2];
  }
  printf("read %zu clusters: %.3g particles, highest centroid %.1f m\n", count, particles, top);

  /* render: the view from 40 m south, looking at the hub. */
  if (frame) {
    CHECK(brownout_renderer_create(model, width, image_height, NULL, &renderer));
    const size_t size = (size_t)width * image_height * 4;
    rgba = malloc(size);
    if (!rgba) goto done;
    const brownout_camera camera = {{0, -40, 4}, {0, 0, height}, 0.9};
    CHECK(brownout_render(renderer, state, &pose, &camera, rgba, size));
    if (!write_ppm(frame, rgba, width, image_height)) {
      fprintf(stderr, "host: cannot write %s\n", frame);
      goto done;
    }
    printf("wrote %s (%d x %d)\n", frame, width, image_height);
  }
  code = 0;

done:
  free(rgba);
  free(clusters);
  brownout_renderer_destroy(renderer);
  brownout_state_destroy(state);
  brownout_model_destroy(model);
  return code;
}
