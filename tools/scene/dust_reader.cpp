// The scene's dust section: clusters from a CSV file (docs/scene-format.md).

#include "render/input_file.h"
#include "tools/scene/cluster_csv.h"
#include "tools/scene/section_readers.h"

namespace brownout::tools::scene_reader {

void read_dust(YamlMap& root, Scene& scene, const std::filesystem::path& dir) {
  if (!root.has("dust")) return;
  YamlMap d = root.map("dust");
  render::RenderSettings& s = scene.settings;
  s.epsilon = float(d.number("epsilon", s.epsilon));
  if (!(s.epsilon > 0.0f && s.epsilon < 1.0f))
    d.fail("epsilon", "must be in (0, 1) (got " + format_number(s.epsilon) + ")");
  s.phase_g = float(d.number("phase_g", s.phase_g));
  if (!(s.phase_g > -1.0f && s.phase_g < 1.0f))
    d.fail("phase_g", "must be in (-1, 1) (got " + format_number(s.phase_g) + ")");
  s.exact_dust = d.boolean("exact", s.exact_dust);
  // Lumps inside the clusters, lit frames only (docs/model.md, Rendering: detail).
  if (d.has("detail"))
    s.detail = d.boolean("detail", true) ? render::DustDetail::kLit : render::DustDetail::kOff;
  const Eigen::Vector3f color = d.color("color", Eigen::Vector3f(0.62f, 0.52f, 0.40f));
  if (d.has("clusters")) {
    const std::filesystem::path csv = dir / d.string("clusters");
    if (const std::string why = render::unreadable_reason(csv); !why.empty() && why != "not a regular file")
      d.fail("clusters", why + ": " + csv.string());
    try {
      scene.clusters = read_cluster_csv(csv, color);
    } catch (const InputError& err) {
      throw InputError(d.loc("clusters"), d.name("clusters"), err.what());
    }
  }
  d.finish();
}

}  // namespace brownout::tools::scene_reader
