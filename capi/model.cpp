// The C API's models: a scene file, or presets (capi/brownout.h).
#include <cmath>
#include <string>

#include "capi/handles.h"
#include "capi/status.h"
#include "common/error.h"
#include "tools/scene/aircraft_file.h"
#include "tools/scene/data_dirs.h"
#include "tools/job/flight_job.h"
#include "tools/scene/value_limits.h"
#include "tools/scene/yaml_reader.h"

using namespace brownout;
using capi::require_argument;
using capi::require_pointer;

extern "C" {

brownout_status brownout_data_dir(const char** dir) {
  static const char* kFunction = "brownout_data_dir";
  return capi::guarded(kFunction, [&] {
    require_pointer(dir, kFunction, "dir");
    // Found once: the library does not move while it is loaded.
    static const std::string found = tools::data_dir().string();
    *dir = found.c_str();
  });
}

brownout_status brownout_model_from_scene(const char* scene_path, brownout_model** model) {
  static const char* kFunction = "brownout_model_from_scene";
  return capi::guarded(kFunction, [&] {
    require_pointer(model, kFunction, "model");
    *model = nullptr;
    require_pointer(scene_path, kFunction, "scene_path");
    auto scene = std::make_shared<const tools::Scene>(tools::load_scene(scene_path));
    if (!scene->flow || !scene->dust)
      throw InputError({scene_path, 0}, "",
                       "a model needs an aircraft and a ground_cover (the scene has " +
                           std::string(scene->flow ? "no ground_cover" : "no aircraft") + ")");
    auto data = std::make_shared<capi::ModelData>();
    data->aircraft = scene->flow->aircraft;
    data->airframe = scene->flow->airframe;
    data->mass_kg = scene->flow->mass_kg;
    data->covers = scene->dust->covers;
    data->options = tools::simulation_options(*scene);
    data->scene = std::move(scene);
    *model = new brownout_model{std::move(data)};
  });
}

brownout_status brownout_model_from_description(const brownout_description* description,
                                                brownout_model** model) {
  static const char* kFunction = "brownout_model_from_description";
  return capi::guarded(kFunction, [&] {
    require_pointer(model, kFunction, "model");
    *model = nullptr;
    require_pointer(description, kFunction, "description");
    const brownout_description& d = *description;
    require_pointer(d.aircraft_preset, kFunction, "description->aircraft_preset");
    require_pointer(d.ground_cover_preset, kFunction, "description->ground_cover_preset");
    // The same bounds as a scene's weight and wind (tools/scene/value_limits.h).
    require_argument(
        std::isfinite(d.mass_kg) && d.mass_kg >= 0 && d.mass_kg <= tools::kMaxMassKg, kFunction,
        "description->mass_kg: must be 0 (the preset's maximum gross weight) or > 0 and at most " +
            tools::format_number(tools::kMaxMassKg) + " kg (got " +
            tools::format_number(d.mass_kg) + ")");
    require_argument(std::isfinite(d.wind_speed_m_s) && d.wind_speed_m_s >= 0 &&
                         d.wind_speed_m_s <= tools::kMaxWindSpeed,
                     kFunction,
                     "description->wind_speed_m_s: must be 0 to " +
                         tools::format_number(tools::kMaxWindSpeed) + " m/s (got " +
                         tools::format_number(d.wind_speed_m_s) + ")");
    require_argument(std::isfinite(d.wind_from_rad), kFunction,
                     "description->wind_from_rad: must be finite");
    auto data = std::make_shared<capi::ModelData>();
    physics::GroundCover cover;
    require_argument(physics::ground_cover_preset(d.ground_cover_preset, &cover), kFunction,
                     "description->ground_cover_preset: unknown '" +
                         std::string(d.ground_cover_preset) +
                         "' (known: " + physics::ground_cover_preset_names() + ")");
    data->covers = physics::GroundCoverMap(std::move(cover));
    tools::AircraftDefinition definition = tools::load_aircraft_definition(
        d.aircraft_preset, tools::default_assets_dir(), {"", 0}, "description->aircraft_preset");
    data->aircraft = std::move(definition.spec);
    data->airframe = definition.airframe;
    data->mass_kg = d.mass_kg > 0 ? d.mass_kg : data->aircraft.max_gross_weight_kg;
    data->options.wind.speed = d.wind_speed_m_s;
    data->options.wind.from_rad = d.wind_from_rad;
    *model = new brownout_model{std::move(data)};
  });
}

brownout_status brownout_model_destroy(brownout_model* model) {
  return capi::guarded("brownout_model_destroy", [&] { delete model; });
}

}  // extern "C"
