// The C API (capi/brownout.h): every refused call returns its status and a
// message naming the call and the argument, and changes nothing; what it
// hands out is what the C++ core computes, bit for bit.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "brownout.h"
#include "physics/simulation.h"
#include "render/frame_renderer.h"
#include "render/gl_context.h"
#include "tools/job/flight_job.h"
#include "tools/scene/drawn_terrain.h"
#include "tools/scene/scene.h"

namespace {

const std::string kScene = BROWNOUT_TEST_SOURCE_DIR "/tests/data/capi_hover.yaml";

// The message of the last call contains every one of `parts`.
void expect_message(std::initializer_list<const char*> parts) {
  const std::string message = brownout_last_error();
  for (const char* part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
}

brownout_pose hover_pose(double height) {
  brownout_pose pose{};
  pose.position[2] = height;
  return pose;
}

brownout_pose pose_of(const brownout::physics::AircraftState& s) {
  brownout_pose pose{};
  for (int k = 0; k < 3; ++k) {
    pose.position[k] = s.position[k];
    pose.velocity[k] = s.velocity[k];
    pose.acceleration[k] = s.acceleration[k];
  }
  pose.heading_rad = s.heading;
  pose.pitch_rad = s.pitch;
  pose.roll_rad = s.roll;
  return pose;
}

TEST(CApi, StatusNamesAndVersion) {
  EXPECT_STREQ(brownout_status_name(BROWNOUT_OK), "BROWNOUT_OK");
  EXPECT_STREQ(brownout_status_name(BROWNOUT_ERROR_BUFFER_TOO_SMALL),
               "BROWNOUT_ERROR_BUFFER_TOO_SMALL");
  EXPECT_STREQ(brownout_status_name(static_cast<brownout_status>(99)), "unknown brownout_status");
  EXPECT_STREQ(brownout_version(), BROWNOUT_VERSION_STRING);
}

TEST(CApi, DataFolderOfTheBuildTreeIsTheSourceTree) {
  const char* dir = nullptr;
  ASSERT_EQ(brownout_data_dir(&dir), BROWNOUT_OK);
  EXPECT_EQ(std::filesystem::path(dir), std::filesystem::path(BROWNOUT_TEST_SOURCE_DIR));
}

TEST(CApi, PresetsMakeAModelThatFlies) {
  brownout_description d{};
  d.aircraft_preset = "ch-47f";  // any case
  d.ground_cover_preset = "desert_sand";
  d.wind_speed_m_s = 5;
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_OK) << brownout_last_error();
  brownout_state* state = nullptr;
  ASSERT_EQ(brownout_state_create(model, &state), BROWNOUT_OK) << brownout_last_error();
  const brownout_pose pose = hover_pose(20);
  EXPECT_EQ(brownout_update(state, &pose, 20, 1.0 / 60), BROWNOUT_OK) << brownout_last_error();
  EXPECT_EQ(brownout_state_destroy(state), BROWNOUT_OK);
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
}

// A renderer that cannot find its shaders is the machine's problem (an
// installation without its data), reported, not thrown.
TEST(CApi, MissingShadersAreASystemError) {
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_scene(kScene.c_str(), &model), BROWNOUT_OK);
  ASSERT_EQ(setenv("BROWNOUT_SHADER_DIR", "/nonexistent/shaders", 1), 0);
  brownout_renderer* renderer = nullptr;
  EXPECT_EQ(brownout_renderer_create(model, 64, 36, nullptr, &renderer), BROWNOUT_ERROR_SYSTEM);
  expect_message({"brownout_renderer_create", "/nonexistent/shaders", "BROWNOUT_SHADER_DIR"});
  EXPECT_EQ(renderer, nullptr);
  unsetenv("BROWNOUT_SHADER_DIR");
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
}

TEST(CApi, MissingSceneFileIsBadInput) {
  brownout_model* model = reinterpret_cast<brownout_model*>(&model);  // must be reset to NULL
  EXPECT_EQ(brownout_model_from_scene("/nonexistent/scene.yaml", &model), BROWNOUT_ERROR_BAD_INPUT);
  EXPECT_EQ(model, nullptr);
  expect_message({"brownout_model_from_scene", "/nonexistent/scene.yaml"});
}

TEST(CApi, BadSceneNamesFileLineAndKey) {
  brownout_model* model = nullptr;
  EXPECT_EQ(brownout_model_from_scene(BROWNOUT_TEST_SOURCE_DIR "/tests/bad_inputs/unknown_key.yaml",
                                      &model),
            BROWNOUT_ERROR_BAD_INPUT);
  EXPECT_EQ(model, nullptr);
  expect_message({"unknown_key.yaml:5:", "camera.vertical_fov", "unknown key"});
}

TEST(CApi, SceneWithoutGroundCoverIsBadInput) {
  brownout_model* model = nullptr;
  EXPECT_EQ(
      brownout_model_from_scene(BROWNOUT_TEST_SOURCE_DIR "/tests/golden/terrain_only.yaml", &model),
      BROWNOUT_ERROR_BAD_INPUT);
  expect_message({"terrain_only.yaml", "needs an aircraft and a ground_cover", "no aircraft"});
}

TEST(CApi, NullArgumentsAreNamed) {
  brownout_model* model = nullptr;
  EXPECT_EQ(brownout_model_from_scene(nullptr, &model), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"brownout_model_from_scene", "scene_path is NULL"});
  EXPECT_EQ(brownout_model_from_scene(kScene.c_str(), nullptr), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"model is NULL"});
  EXPECT_EQ(brownout_model_from_description(nullptr, &model), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"description is NULL"});
  brownout_description d{};
  d.ground_cover_preset = "fine_dust";
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"description->aircraft_preset is NULL"});

  brownout_state* state = nullptr;
  EXPECT_EQ(brownout_state_create(nullptr, &state), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"brownout_state_create", "model is NULL"});
  const brownout_pose pose = hover_pose(6);
  EXPECT_EQ(brownout_update(nullptr, &pose, 6, 1.0 / 60), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"brownout_update", "state is NULL"});
  size_t count = 7;
  EXPECT_EQ(brownout_cluster_count(nullptr, &count), BROWNOUT_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(brownout_read_clusters(nullptr, nullptr, 0, &count), BROWNOUT_ERROR_NULL_ARGUMENT);
  double t = 0;
  EXPECT_EQ(brownout_state_time(nullptr, &t), BROWNOUT_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(brownout_data_dir(nullptr), BROWNOUT_ERROR_NULL_ARGUMENT);

  brownout_renderer* renderer = nullptr;
  EXPECT_EQ(brownout_renderer_create(nullptr, 64, 36, nullptr, &renderer),
            BROWNOUT_ERROR_NULL_ARGUMENT);
  unsigned char rgba[16];
  const brownout_camera camera{{0, -10, 2}, {0, 0, 2}, 1.0};
  EXPECT_EQ(brownout_render(nullptr, nullptr, nullptr, &camera, rgba, sizeof rgba),
            BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"brownout_render", "renderer is NULL"});

  // Destroying nothing is not an error.
  EXPECT_EQ(brownout_model_destroy(nullptr), BROWNOUT_OK);
  EXPECT_EQ(brownout_state_destroy(nullptr), BROWNOUT_OK);
  EXPECT_EQ(brownout_renderer_destroy(nullptr), BROWNOUT_OK);
  EXPECT_STREQ(brownout_last_error(), "");
}

TEST(CApi, BadDescriptionsAreRefused) {
  brownout_model* model = nullptr;
  brownout_description d{};
  d.aircraft_preset = "UH-60M";
  d.ground_cover_preset = "fine_dust";
  d.mass_kg = -1;
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"description->mass_kg", "-1"});
  d.mass_kg = NAN;
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_INVALID_ARGUMENT);
  d.mass_kg = 0;
  d.wind_speed_m_s = 1e3;
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"description->wind_speed_m_s", "1000"});
  d.wind_speed_m_s = 0;
  d.ground_cover_preset = "lava";
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"description->ground_cover_preset", "lava", "fine_dust"});
  d.ground_cover_preset = "fine_dust";
  d.aircraft_preset = "Sikorsky S-1";
  EXPECT_EQ(brownout_model_from_description(&d, &model), BROWNOUT_ERROR_BAD_INPUT);
  expect_message({"description->aircraft_preset", "Sikorsky S-1", "UH-60M"});
  EXPECT_EQ(model, nullptr);
}

TEST(CApi, RefusedUpdatesChangeNothing) {
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_scene(kScene.c_str(), &model), BROWNOUT_OK)
      << brownout_last_error();
  EXPECT_STREQ(brownout_last_error(), "");
  brownout_state* state = nullptr;
  ASSERT_EQ(brownout_state_create(model, &state), BROWNOUT_OK);
  brownout_pose pose = hover_pose(6);
  EXPECT_EQ(brownout_update(state, &pose, 6, 0), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"brownout_update", "dt_s", "> 0"});
  EXPECT_EQ(brownout_update(state, &pose, 6, -1), BROWNOUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(brownout_update(state, &pose, 6, INFINITY), BROWNOUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(brownout_update(state, &pose, 6, 1e6), BROWNOUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(brownout_update(state, &pose, NAN, 1.0 / 60), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"height_above_terrain_m"});
  pose.pitch_rad = NAN;
  EXPECT_EQ(brownout_update(state, &pose, 6, 1.0 / 60), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"pose", "finite"});
  pose = hover_pose(6);
  pose.velocity[0] = 400;
  EXPECT_EQ(brownout_update(state, &pose, 6, 1.0 / 60), BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"pose->velocity", "400"});
  double t = -1;
  ASSERT_EQ(brownout_state_time(state, &t), BROWNOUT_OK);
  EXPECT_EQ(t, 0.0);
  // The model may go first: the state holds what it needs.
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
  pose = hover_pose(6);
  EXPECT_EQ(brownout_update(state, &pose, 6, 1.0 / 60), BROWNOUT_OK);
  ASSERT_EQ(brownout_state_time(state, &t), BROWNOUT_OK);
  EXPECT_DOUBLE_EQ(t, 1.0 / 60);
  EXPECT_EQ(brownout_state_destroy(state), BROWNOUT_OK);
}

// A model of the test scene flown `seconds` in hover through the C API, and
// the same through the C++ core (tools::FlightJob's options).
struct Flown {
  brownout_model* model = nullptr;
  brownout_state* state = nullptr;
  std::unique_ptr<brownout::physics::Simulation> reference;
  brownout::tools::Scene scene;
  ~Flown() {
    brownout_state_destroy(state);
    brownout_model_destroy(model);
  }
};

// Half a second of hover at 6 m has lifted the first clusters: the
// ground cells first release theirs at 0.25 s (the emission interval).
std::unique_ptr<Flown> fly(double seconds) {
  auto f = std::make_unique<Flown>();
  EXPECT_EQ(brownout_model_from_scene(kScene.c_str(), &f->model), BROWNOUT_OK)
      << brownout_last_error();
  EXPECT_EQ(brownout_state_create(f->model, &f->state), BROWNOUT_OK) << brownout_last_error();
  f->scene = brownout::tools::load_scene(kScene);
  const auto& flow = *f->scene.flow;
  f->reference = std::make_unique<brownout::physics::Simulation>(
      flow.aircraft, flow.mass_kg, f->scene.dust->covers,
      brownout::tools::simulation_options(f->scene));
  // The scene's hover: its pitch is the shaft's tilt, so the disk is level.
  const brownout_pose pose = pose_of(flow.state);
  for (int k = 0; k < int(std::lround(seconds * 60)); ++k) {
    EXPECT_EQ(brownout_update(f->state, &pose, 6, 1.0 / 60), BROWNOUT_OK) << brownout_last_error();
    f->reference->update(flow.state, 6, 1.0 / 60);
  }
  return f;
}

TEST(CApi, ClustersAreTheCoresBitForBitAndShortArraysAreRefused) {
  const auto f = fly(1.0);
  size_t count = 0;
  ASSERT_EQ(brownout_cluster_count(f->state, &count), BROWNOUT_OK);
  const std::vector<brownout::physics::ClusterView> expected = f->reference->clusters();
  ASSERT_GT(expected.size(), 0u) << "no dust lifted in 1 s of hover at 6 m: the test needs some";
  ASSERT_EQ(count, expected.size());

  // Too small an array: nothing written, the count says what is needed.
  std::vector<brownout_cluster> clusters(count);
  clusters[0].sigma_m = -1;
  size_t got = 0;
  EXPECT_EQ(brownout_read_clusters(f->state, clusters.data(), count - 1, &got),
            BROWNOUT_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(got, count);
  EXPECT_EQ(clusters[0].sigma_m, -1);
  expect_message({"brownout_read_clusters", "capacity", std::to_string(count).c_str()});
  EXPECT_EQ(brownout_read_clusters(f->state, nullptr, count, &got), BROWNOUT_ERROR_NULL_ARGUMENT);
  expect_message({"clusters is NULL"});

  ASSERT_EQ(brownout_read_clusters(f->state, clusters.data(), count, &got), BROWNOUT_OK);
  ASSERT_EQ(got, count);
  for (size_t i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clusters[i].position[k], expected[i].position[k]);
    EXPECT_EQ(clusters[i].sigma_m, expected[i].sigma);
    EXPECT_EQ(clusters[i].particle_radius_m, expected[i].particle_radius);
    EXPECT_EQ(clusters[i].count, expected[i].count);
    EXPECT_EQ(clusters[i].opacity, expected[i].opacity);
    EXPECT_EQ(clusters[i].id, expected[i].id);
    EXPECT_EQ(clusters[i].age_s, expected[i].age);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clusters[i].origin[k], expected[i].origin[k]);
  }
  // The ids name clusters for life: all different, and a step later the
  // clusters still there carry theirs, one step older.
  std::map<unsigned long long, double> age;
  for (const brownout_cluster& c : clusters) EXPECT_TRUE(age.emplace(c.id, c.age_s).second) << c.id;
  const brownout_pose pose = pose_of(f->scene.flow->state);
  ASSERT_EQ(brownout_update(f->state, &pose, 6, 1.0 / 60), BROWNOUT_OK);
  ASSERT_EQ(brownout_cluster_count(f->state, &count), BROWNOUT_OK);
  clusters.resize(count);
  ASSERT_EQ(brownout_read_clusters(f->state, clusters.data(), count, &got), BROWNOUT_OK);
  size_t still = 0;
  for (const brownout_cluster& c : clusters)
    if (auto it = age.find(c.id); it != age.end()) {
      EXPECT_EQ(c.age_s, it->second + 1.0 / 60);
      ++still;
    }
  EXPECT_GT(still, 0u);
}

TEST(CApi, RendererRefusesBadSizesBuffersAndCameras) {
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_scene(kScene.c_str(), &model), BROWNOUT_OK);
  brownout_renderer* renderer = nullptr;
  EXPECT_EQ(brownout_renderer_create(model, 0, 36, nullptr, &renderer),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"width x height", "0 x 36"});
  EXPECT_EQ(brownout_renderer_create(model, 100000, 100000, nullptr, &renderer),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(brownout_renderer_create(model, 64, 36, "vulkan", &renderer),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"gl_backend", "vulkan"});
  EXPECT_EQ(renderer, nullptr);

  ASSERT_EQ(brownout_renderer_create(model, 64, 36, "osmesa", &renderer), BROWNOUT_OK)
      << brownout_last_error();
  std::vector<unsigned char> rgba(64 * 36 * 4, 7);
  const brownout_camera camera{{0, -40, 4}, {0, 0, 5}, 50 * M_PI / 180};
  EXPECT_EQ(brownout_render(renderer, nullptr, nullptr, &camera, rgba.data(), rgba.size() - 1),
            BROWNOUT_ERROR_BUFFER_TOO_SMALL);
  expect_message(
      {"rgba_size", std::to_string(rgba.size() - 1).c_str(), std::to_string(rgba.size()).c_str()});
  EXPECT_EQ(rgba[0], 7);
  brownout_camera bad = camera;
  bad.vertical_fov_rad = 4;
  EXPECT_EQ(brownout_render(renderer, nullptr, nullptr, &bad, rgba.data(), rgba.size()),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"camera->vertical_fov_rad"});
  bad = camera;
  for (int k = 0; k < 3; ++k) bad.look_at[k] = bad.position[k];
  EXPECT_EQ(brownout_render(renderer, nullptr, nullptr, &bad, rgba.data(), rgba.size()),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  expect_message({"camera->look_at"});
  bad = camera;
  bad.position[1] = NAN;
  EXPECT_EQ(brownout_render(renderer, nullptr, nullptr, &bad, rgba.data(), rgba.size()),
            BROWNOUT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(rgba[0], 7);
  EXPECT_EQ(brownout_renderer_destroy(renderer), BROWNOUT_OK);
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
}

// The frame the C API draws is the renderer's own for the same clusters,
// camera and aircraft, and two renderers used in turn (each call makes its
// own context current) draw the same frames as one alone.
TEST(CApi, RenderedFrameIsTheRenderersAndRenderersDoNotInterfere) {
  const auto f = fly(0.5);
  const int width = 64, height = 36;
  const brownout_camera camera{{0, -40, 4}, {0, 0, 5}, 50 * M_PI / 180};
  const brownout_pose pose = pose_of(f->scene.flow->state);
  brownout_renderer* first = nullptr;
  brownout_renderer* second = nullptr;
  ASSERT_EQ(brownout_renderer_create(f->model, width, height, nullptr, &first), BROWNOUT_OK)
      << brownout_last_error();
  ASSERT_EQ(brownout_renderer_create(f->model, width, height, nullptr, &second), BROWNOUT_OK)
      << brownout_last_error();
  std::vector<unsigned char> a(width * height * 4), b(a.size()), clear(a.size());
  ASSERT_EQ(brownout_render(first, f->state, &pose, &camera, a.data(), a.size()), BROWNOUT_OK)
      << brownout_last_error();
  ASSERT_EQ(brownout_render(second, nullptr, nullptr, &camera, clear.data(), clear.size()),
            BROWNOUT_OK);
  ASSERT_EQ(brownout_render(first, f->state, &pose, &camera, b.data(), b.size()), BROWNOUT_OK);
  EXPECT_EQ(a, b) << "the first renderer's frame changed after the second drew";
  EXPECT_NE(a, clear) << "dust and aircraft drew nothing";
  EXPECT_EQ(brownout_renderer_destroy(second), BROWNOUT_OK);
  EXPECT_EQ(brownout_renderer_destroy(first), BROWNOUT_OK);

  // The same frame straight from the C++ renderer.
  auto context = brownout::render::create_gl_context(brownout::render::GlBackend::kOsmesa);
  brownout::render::FrameRenderer frames(*context, BROWNOUT_TEST_SOURCE_DIR "/shaders", width,
                                         height, nullptr);
  const int id = frames.add_aircraft(f->scene.flow->aircraft, f->scene.flow->airframe);
  brownout::render::Camera view = brownout::render::look_at({0, -40, 4}, {0, 0, 5});
  view.vertical_fov_rad = camera.vertical_fov_rad;
  view.width = width;
  view.height = height;
  brownout::render::AircraftPose aircraft{id, f->scene.flow->state, f->reference->time()};
  const std::vector<brownout::render::AircraftPose> poses{aircraft};
  const brownout::render::Image expected =
      frames.render(view, f->scene.settings, f->reference->render_clusters(), poses);
  EXPECT_EQ(a, expected.rgba);
}

// A host draws a scene's terrain as `brownout render` does: with the
// ground objects about its landing point (terrain.objects, on by default).
TEST(CApi, TheRendererDrawsTheScenesGroundObjects) {
  const std::string path = BROWNOUT_TEST_SOURCE_DIR "/tests/data/capi_ground_objects.yaml";
  const int width = 96, height = 54;
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_scene(path.c_str(), &model), BROWNOUT_OK) << brownout_last_error();
  brownout_renderer* renderer = nullptr;
  ASSERT_EQ(brownout_renderer_create(model, width, height, "osmesa", &renderer), BROWNOUT_OK)
      << brownout_last_error();
  const brownout_camera camera{{0, -30, 6}, {0, 0, 2}, 50 * M_PI / 180};
  std::vector<unsigned char> host(width * height * 4);
  ASSERT_EQ(brownout_render(renderer, nullptr, nullptr, &camera, host.data(), host.size()), BROWNOUT_OK)
      << brownout_last_error();
  EXPECT_EQ(brownout_renderer_destroy(renderer), BROWNOUT_OK);
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
  const brownout::tools::Scene scene = brownout::tools::load_scene(path);
  auto draw = [&](const brownout::render::TriangleMesh* terrain) {
    auto context = brownout::render::create_gl_context(brownout::render::GlBackend::kOsmesa);
    brownout::render::FrameRenderer frames(*context, BROWNOUT_TEST_SOURCE_DIR "/shaders", width, height, terrain);
    brownout::render::Camera view = brownout::render::look_at({0, -30, 6}, {0, 0, 2});
    view.vertical_fov_rad = camera.vertical_fov_rad;
    view.width = width;
    view.height = height;
    return frames.render(view, scene.settings, {}, {}).rgba;
  };
  EXPECT_EQ(host, draw(brownout::tools::drawn_terrain(scene).get()));
  EXPECT_NE(host, draw(scene.terrain->loaded.get())) << "no ground object in view";
}

// The EGL backend (the one Mesa >= 25.1 leaves) draws through the same
// llvmpipe: the same frame as OSMesa, also with the two renderers in turn.
TEST(CApi, EglRendererDrawsTheOsmesaFrame) {
  brownout_model* model = nullptr;
  ASSERT_EQ(brownout_model_from_scene(kScene.c_str(), &model), BROWNOUT_OK);
  brownout_renderer* osmesa = nullptr;
  brownout_renderer* egl = nullptr;
  ASSERT_EQ(brownout_renderer_create(model, 64, 36, "osmesa", &osmesa), BROWNOUT_OK);
  ASSERT_EQ(brownout_renderer_create(model, 64, 36, "egl", &egl), BROWNOUT_OK) << brownout_last_error();
  const brownout_camera camera{{0, -40, 4}, {0, 0, 5}, 50 * M_PI / 180};
  const brownout_pose pose = hover_pose(6);
  std::vector<unsigned char> a(64 * 36 * 4), b(a.size());
  ASSERT_EQ(brownout_render(egl, nullptr, &pose, &camera, b.data(), b.size()), BROWNOUT_OK)
      << brownout_last_error();
  ASSERT_EQ(brownout_render(osmesa, nullptr, &pose, &camera, a.data(), a.size()), BROWNOUT_OK);
  EXPECT_EQ(a, b);
  EXPECT_EQ(brownout_renderer_destroy(egl), BROWNOUT_OK);
  EXPECT_EQ(brownout_renderer_destroy(osmesa), BROWNOUT_OK);
  EXPECT_EQ(brownout_model_destroy(model), BROWNOUT_OK);
}

}  // namespace
