#pragma once
// What the C API's opaque handles hold. A model's data is shared (not
// copied) by the states and renderers made from it, so the host may destroy
// them in any order.

#include <memory>

#include "capi/brownout.h"
#include "physics/simulation.h"
#include "render/airframe.h"
#include "render/frame_renderer.h"
#include "render/gl_context.h"
#include "tools/scene/scene.h"

namespace brownout::capi {

struct ModelData {
  physics::AircraftSpec aircraft;
  render::Airframe airframe;  // what the renderer draws of it
  double mass_kg = 0;
  physics::GroundCoverMap covers;  // which cover lies where (may read the scene's terrain)
  physics::SimulationOptions options;  // `external` points into `scene`
  // The scene a model was read from (terrain, lighting, its own clusters);
  // null for a model made from presets.
  std::shared_ptr<const tools::Scene> scene;
};

}  // namespace brownout::capi

struct brownout_model {
  std::shared_ptr<const brownout::capi::ModelData> data;
};

struct brownout_state {
  std::shared_ptr<const brownout::capi::ModelData> model;
  brownout::physics::Simulation simulation;
};

struct brownout_renderer {
  std::shared_ptr<const brownout::capi::ModelData> model;
  std::unique_ptr<brownout::render::GlContext> context;
  std::unique_ptr<brownout::render::FrameRenderer> frames;
  int aircraft_id = -1;
  int width = 0, height = 0;
};
