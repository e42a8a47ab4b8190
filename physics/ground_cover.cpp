#include "physics/ground_cover.h"

#include <algorithm>
#include <cmath>

#include "physics/deterministic_math.h"

namespace brownout::physics {
namespace {

constexpr double kKarman = 0.41;         // von Karman constant (docs/sources.md)
constexpr double kShaoLuAN = 0.0123;     // Shao & Lu 2000
constexpr double kShaoLuGamma = 3.0e-4;  // kg/s^2, Shao & Lu 2000
constexpr double kWhiteC = 2.61;         // White 1979, Owen-type saltation flux

}  // namespace

// Presets. Particle sizes and densities are typical of each surface;
// vertical-to-horizontal flux ratios lie in the range measured for wind
// erosion, 1e-5 to 1e-2 1/m (Gillette 1977; Marticorena & Bergametti 1995),
// higher for finer, looser material. Loadings are the loose layer a rotor can
// strip (mm of silt, a pavement's sparse fines). All unverified as
// presets: they are starting points, and every value can be set in a scene.
bool ground_cover_preset(const std::string& name, GroundCover* c) {
  GroundCover g;
  g.name = name;
  if (name == "fine_dust") {
    // Silt, 10 um: the brownout case (docs/sources.md: 1-10 g/m^3 of 5-10 um
    // dust). Eq. 1, the seed method's criterion: fines lift easily.
    g.diameter = 10e-6;
    g.friction = 1.0;
    g.roughness = 5e-4;
    g.surface_loading = 5.0;
    g.vertical_flux_ratio = 1e-2;
    g.threshold = ThresholdModel::kEquation1;
    g.albedo = {0.55f, 0.45f, 0.33f};
    // Silt follows the air: its clouds billow with the eddies that carry
    // them, lumps the size of the wall jet's eddies (its half-width,
    // ~1-2 m at two radii for the presets' rotors).
    g.detail_amplitude = 0.8;
    g.detail_scale = 1.5;
  } else if (name == "desert_sand") {
    // Fine sand, 200 um: saltates, little stays up. Shao-Lu.
    g.diameter = 200e-6;
    g.friction = 1.0;
    g.roughness = 1e-4;
    g.surface_loading = 50.0;
    g.vertical_flux_ratio = 1e-4;
    g.threshold = ThresholdModel::kShaoLu;
    g.albedo = {0.58f, 0.46f, 0.28f};
    // Sand grains fall out of the eddies within a second: what stays up
    // is patchy and streaky, in the smaller eddies near the ground.
    g.detail_amplitude = 1.0;
    g.detail_scale = 0.8;
  } else if (name == "disturbed_soil") {
    // Churned soil, 50 um, cohesion broken: Shao-Lu with a loose layer.
    g.diameter = 50e-6;
    g.friction = 1.0;
    g.roughness = 1e-3;
    g.surface_loading = 2.0;
    g.vertical_flux_ratio = 3e-3;
    g.threshold = ThresholdModel::kShaoLu;
    g.albedo = {0.42f, 0.34f, 0.25f};
    g.detail_amplitude = 0.9;  // between silt and sand
    g.detail_scale = 1.2;
  } else if (name == "desert_pavement") {
    // Gravel armour over fines: little loose material, rough. Shao-Lu.
    g.diameter = 100e-6;
    g.friction = 1.0;
    g.roughness = 5e-3;
    g.surface_loading = 0.05;
    g.vertical_flux_ratio = 1e-5;
    g.threshold = ThresholdModel::kShaoLu;
    g.albedo = {0.35f, 0.28f, 0.22f};
    // Sparse fines between the gravel: thin, patchy plumes.
    g.detail_amplitude = 1.0;
    g.detail_scale = 1.0;
  } else if (name == "snow") {
    // Fresh snow, 200 um grains of ice (917 kg/m^3): whiteout. Eq. 1.
    g.diameter = 200e-6;
    g.particle_density = 917.0;
    g.friction = 0.5;
    g.roughness = 1e-4;
    g.surface_loading = 10.0;
    g.vertical_flux_ratio = 1e-3;
    g.threshold = ThresholdModel::kEquation1;
    g.albedo = {0.90f, 0.92f, 0.95f};
    // Whiteout is known for having no features: bright, even, shadowless.
    g.detail_amplitude = 0.5;
    g.detail_scale = 2.0;
  } else {
    return false;
  }
  *c = g;
  return true;
}

const char* ground_cover_preset_names() {
  return "desert_sand, fine_dust, disturbed_soil, desert_pavement, snow";
}

double sphere_drag_coefficient(double re) {
  re = std::max(re, 1e-12);
  if (re > 1000.0) return 0.44;  // Newton's regime
  return 24.0 / re * (1.0 + 0.15 * dmath::pow(re, 0.687));
}

double equation1_threshold_speed(const GroundCover& c, const Atmosphere& air) {
  // Fixed point on U: U = sqrt(mu rho_p g D / (C_D(U D/nu) rho_a)). Start in
  // the Stokes regime, where it is exact: U = mu rho_p g D^2 / (24 mu_air).
  const double weight = c.friction * c.particle_density * kGravity * c.diameter;
  double u = weight * c.diameter / (24.0 * air.dynamic_viscosity);
  for (int i = 0; i < 200; ++i) {
    const double cd = sphere_drag_coefficient(u * c.diameter / air.kinematic_viscosity());
    const double next = std::sqrt(weight / (cd * air.density));
    if (std::abs(next - u) < 1e-12 * next) return next;
    u = 0.5 * (u + next);  // damped: the map is monotone
  }
  return u;
}

double shao_lu_threshold_friction_velocity(double d, double rho_p, const Atmosphere& air) {
  return std::sqrt(kShaoLuAN * (rho_p * kGravity * d / air.density + kShaoLuGamma / (air.density * d)));
}

double friction_velocity(double speed, double height, double roughness) {
  return kKarman * speed / dmath::log((height + roughness) / roughness);
}

double threshold_friction_velocity(const GroundCover& c, const Atmosphere& air) {
  if (c.threshold == ThresholdModel::kShaoLu)
    return shao_lu_threshold_friction_velocity(c.diameter, c.particle_density, air);
  return friction_velocity(equation1_threshold_speed(c, air), c.displacement_height, c.roughness);
}

double vertical_dust_flux(const GroundCover& c, const Atmosphere& air, double u_star) {
  return vertical_dust_flux(c, air, u_star, threshold_friction_velocity(c, air));
}

double vertical_dust_flux(const GroundCover& c, const Atmosphere& air, double u_star, double ut) {
  if (!(u_star > ut)) return 0.0;
  const double q = kWhiteC * air.density * u_star * u_star * u_star / kGravity * (1.0 + ut / u_star) *
                   (1.0 - ut * ut / (u_star * u_star));
  return c.vertical_flux_ratio * q;
}

}  // namespace brownout::physics
