#pragma once
// How a frame is lit and how the dust is drawn. Plain values, built once
// from the scene file. Colours are linear (0..1); lit frames are written
// sRGB-encoded, unlit frames linear.

#include <Eigen/Dense>

namespace brownout::render {

// Sub-cluster detail (render/dust_detail.h): where the dust is drawn lumpy.
enum class DustDetail {
  kOff,  // smooth Gaussians everywhere
  kLit,  // lit frames only: unlit frames measure the exact transmittance (the default)
  kAll,  // unlit frames too: what tests use to measure the detail's effect on the transmittance
};

struct RenderSettings {
  // false: unlit mode for tests: no lighting anywhere, flat background, and
  // pixel = background T + dust colour (1 - T) in linear 8-bit.
  bool lit = true;
  Eigen::Vector3f background = Eigen::Vector3f::Zero();               // unlit sky colour
  Eigen::Vector3f sky_zenith = Eigen::Vector3f(0.16f, 0.32f, 0.66f);  // linear radiance
  Eigen::Vector3f sky_horizon = Eigen::Vector3f(0.62f, 0.68f, 0.76f);  // linear radiance
  Eigen::Vector3f sun_direction = Eigen::Vector3f(0.0f, -0.5f, 0.866f);  // unit, towards the sun
  Eigen::Vector3f sun_color = Eigen::Vector3f(1.0f, 0.95f, 0.88f);  // irradiance scale
  Eigen::Vector3f ambient = Eigen::Vector3f(0.30f, 0.33f, 0.38f);    // sky light scale
  bool sun_disc = true;
  float sun_angular_radius_rad = 0.0047f;  // the real sun: 0.27 deg
  float haze_visual_range_m = 20000.0f;    // 2% contrast distance of the clear air
  // A painted landing marking on the terrain (terrain.frag), lit frames
  // only: a white H 4 m long and 3 m wide in strokes of 0.75 m, its long
  // strokes along `pad_forward` (the approach), in a 1 m ring of 5 m inner
  // radius. At 100 m from the cockpit's 0.08 degrees a pixel (1280 px over
  // 100 degrees) the H spans 30 pixels: a pilot picks it out on short final.
  bool pad_marking = false;
  // Lit frames: the terrain's albedo varied at metre scale (terrain.frag,
  // docs/model.md, Rendering: the ground's texture); false: the mesh's own.
  bool terrain_texture = true;
  bool cockpit_frame = true;  // with a cockpit pose (FrameRenderer::render): draw its frame in lit frames
  bool cockpit_shadow = true;  // ... and the own aircraft casts its shadow (false: a frame without it)
  Eigen::Vector2f pad_centre = Eigen::Vector2f::Zero();     // world x, y of its centre, m
  Eigen::Vector2f pad_forward = Eigen::Vector2f(0.0f, 1.0f);  // unit, the approach direction
  // How long the shutter stays open, s: the rotor blades turn through
  // Omega x this in a frame (render/rotor_blur.h). A film camera's 180
  // degree shutter at 30 fps by default; the scene's frames.shutter_angle
  // sets it from the frame rate.
  double shutter_s = 0.5 / 30.0;
  // Lit frames: the sky, terrain and aircraft drawn at this many samples a
  // pixel (render/multisample_resolve.h), so that edges cover pixels in
  // proportion and the horizon does not crawl. 1: one sample. Unlit frames
  // always take one (they measure the transmittance pixel by pixel).
  int samples = 4;
  bool dither = true;  // lit frames: ordered dithering before the 8-bit write (resolve.frag); unlit never
  // Dust.
  DustDetail detail = DustDetail::kLit;
  // The fast pass's tolerance on the dust's lumps, in 8-bit levels: each
  // cluster is shaded at cells fine enough that its lumps lose at most this
  // much of what they could move a pixel by (its weight in the colour, its
  // optical depth, the display's contrast at its light: dust_pass.cpp;
  // the octaves held: dust_detail.h). A numerical parameter: the look
  // converges on the exact pass's as it falls (tests/render/
  // dust_detail_test.cpp; docs/model.md, Rendering: detail, for the
  // figures and the cost). Not a scene key: a render setting for tests and
  // hosts.
  double detail_tolerance_levels = 4.0;
  // The finest cells the lumps are drawn at: level 2, 4 x 4 pixels (0 for
  // every pixel). What finer cells would add is the distant clusters'
  // small lumps, at four times the fragments a level (docs/model.md).
  int detail_finest_level = 2;
  bool exact_dust = false;  // true: every cluster shaded at full resolution (the reference); false:
                            // each at the resolution its footprint needs (dust_pass.h)
  float epsilon = 1e-3f;  // optical depth below which a ray is not drawn; 1e-3 changes T by 0.1%,
                          // a quarter of one 8-bit level
  int lighting_cells = 32;  // the lighting grid's cells along the cloud's longest side (cluster_lighting.h);
                            // 0: single scattering, the dust unshadowed (by the clouds or the
                            // airframes; the ground keeps the airframes' shadow)
  float phase_g = 0.5f;   // Henyey-Greenstein asymmetry; single-scatter g of mineral dust is ~0.7,
                          // multiple scattering in thick clouds makes it more isotropic
};

}  // namespace brownout::render
