#pragma once
// Ground cover: what lies on the ground for the rotor to lift (docs/model.md,
// Entrainment), its lift-off thresholds, and the presets.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "physics/atmosphere.h"
#include "physics/cluster.h"

namespace brownout::physics {

// Which threshold gates lift-off.
enum class ThresholdModel {
  kEquation1,  // eq. 1: C_D rho_a U^2 / (mu rho_p g D) > 1, no cohesion
  kShaoLu,     // Shao & Lu (2000): u*t = sqrt(A_N (rho_p g D / rho_a + gamma / (rho_a D)))
};

// One particle size of a cover's mixture and its share of the loose mass.
struct SizeBin {
  double diameter;  // m
  double fraction;  // of the surface loading, 0..1
};

struct GroundCover {
  std::string name = "fine_dust";
  double diameter = 10e-6;           // particle diameter D, m
  double particle_density = 2650.0;  // rho_p, kg/m^3 (quartz, docs/sources.md)
  double friction = 1.0;             // static friction coefficient mu of eq. 1
  double displacement_height = 0.3;  // h: where U is taken, m (~1 ft, the seed's canopy height)
  double roughness = 5e-4;           // z_0 of the log law, m
  double surface_loading = 5.0;      // loose material available, kg/m^2
  double vertical_flux_ratio = 1e-2; // F / Q of the lifted size, 1/m (see ground_cover.cpp)
  ThresholdModel threshold = ThresholdModel::kEquation1;
  Eigen::Vector3f albedo = Eigen::Vector3f(0.55f, 0.45f, 0.33f);  // linear
  // How lumpy its clusters look (the renderer's detail, docs/model.md,
  // Rendering: detail): the relative amplitude of the density's
  // fluctuation, in [0, 1], and the size of the largest lumps, m. Looks,
  // not measurements: chosen by eye per cover, with the reasons in
  // ground_cover.cpp.
  double detail_amplitude = kDefaultDetailAmplitude;
  double detail_scale = kDefaultDetailScale;
  // Several sizes (fractions summing to 1); empty: one size, `diameter`.
  std::vector<SizeBin> size_bins;

  // The bins in use: `size_bins`, or the single {diameter, 1}.
  std::vector<SizeBin> bins() const {
    return size_bins.empty() ? std::vector<SizeBin>{{diameter, 1.0}} : size_bins;
  }
  // The same cover for one particle size (threshold and flux per bin).
  GroundCover with_diameter(double d) const {
    GroundCover c = *this;
    c.diameter = d;
    c.size_bins.clear();
    return c;
  }
};

// The presets: desert_sand, fine_dust, disturbed_soil, desert_pavement,
// snow. Returns false for an unknown name.
bool ground_cover_preset(const std::string& name, GroundCover* cover);
const char* ground_cover_preset_names();  // "desert_sand, fine_dust, ..."

// Sphere drag, Schiller & Naumann (1933): C_D = 24/Re (1 + 0.15 Re^0.687),
// valid below Re ~ 800 (above, C_D -> 0.44, Newton's regime).
double sphere_drag_coefficient(double reynolds);

// Eq. 1's threshold air speed at the displacement height: the U at which
// C_D(Re) rho_a U^2 = mu rho_p g D, Re = U D / nu (solved by iteration).
double equation1_threshold_speed(const GroundCover& cover, const Atmosphere& air);

// Shao & Lu (2000) threshold friction velocity, A_N = 0.0123, gamma = 3e-4 kg/s^2.
double shao_lu_threshold_friction_velocity(double diameter, double particle_density,
                                           const Atmosphere& air);

// Friction velocity u* from the air speed U at height z by the log law
// U = (u*/kappa) ln((z + z0)/z0), kappa = 0.41.
double friction_velocity(double speed, double height, double roughness);

// The cover's threshold friction velocity, whichever model it uses (eq. 1's
// U threshold converted through the log law at the displacement height).
double threshold_friction_velocity(const GroundCover& cover, const Atmosphere& air);

// Vertical mass flux of lifted particles (kg m^-2 s^-1) for friction
// velocity u*: Owen's saltation flux with White's (1979) coefficient,
// Q = C rho_a u*^3 / g (1 + u*t/u*)(1 - u*t^2/u*^2), C = 2.61, times the
// cover's vertical-to-horizontal ratio. Zero below the threshold.
double vertical_dust_flux(const GroundCover& cover, const Atmosphere& air, double u_star);
// The same with the threshold u*t already known (threshold_friction_velocity).
double vertical_dust_flux(const GroundCover& cover, const Atmosphere& air, double u_star, double u_star_threshold);

}  // namespace brownout::physics
