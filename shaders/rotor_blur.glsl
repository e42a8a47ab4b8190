// A turning rotor's blades as the shutter saw them (render/rotor_blur.h,
// blade_coverage; the same arithmetic): the fraction of the open shutter
// a disc point lay under a blade, averaged over the pixel's azimuth
// (the footprint widens the swept arc: exact when either is zero, a
// trapezoid's mean otherwise).
uniform int u_blades;          // 0: not a rotor disc
in vec3 v_from_hub;            // the point from the hub, world axes, m (aircraft.vert)
uniform vec3 u_azimuth_x;      // unit, world: the azimuth origin in the disc's plane
uniform vec3 u_azimuth_y;      // unit, world: a quarter turn on in the rotation's sense
uniform float u_half_chord;    // m
uniform float u_blade_phase;   // blade 0 at the shutter's opening, rad, in [0, 2 pi / blades)
uniform float u_blade_swept;   // rad turned while the shutter is open
uniform float u_rotor_radius;  // m: the blades' tips

// K of blade_coverage: the integral of the blades' box train, from -p/2.
float blade_train_integral(float y, float p, float h) {
  float periods = floor(y / p);
  return periods * 2.0 * h + clamp(y - periods * p - (0.5 * p - h), 0.0, 2.0 * h);
}

float blade_coverage() {
  float x = dot(v_from_hub, u_azimuth_x), y = dot(v_from_hub, u_azimuth_y);
  float r = max(length(vec2(x, y)), 1e-4);
  float psi = atan(y, x);
  float p = 6.28318530718 / float(u_blades);
  float h = min(asin(min(1.0, u_half_chord / r)), 0.5 * p);
  // The pixel's width in azimuth: d psi = (x dy - y dx) / r^2 across it
  // (summed over the screen's two axes, as fwidth sums them).
  float footprint = (abs(x * dFdx(y) - y * dFdx(x)) + abs(x * dFdy(y) - y * dFdy(x))) / (r * r);
  float u = psi - u_blade_phase + 0.5 * p;
  float width = u_blade_swept + footprint;
  if (width <= 1e-12) return abs(psi - u_blade_phase - p * round((psi - u_blade_phase) / p)) < h ? 1.0 : 0.0;
  return clamp((blade_train_integral(u + 0.5 * footprint, p, h) -
                blade_train_integral(u - u_blade_swept - 0.5 * footprint, p, h)) / width, 0.0, 1.0);
}

// The share of the pixel inside the blades' tip circle: the disc's polygon
// reaches past it (aircraft_pass.cpp), and the rim is a straight edge
// across a pixel, covered by the distance to it over the radius's change
// along the screen (a box filter across the edge). 0: discard the fragment.
// The fade is held within the polygon's 5% margin: a disc so small or so
// edge-on that a pixel spans more than a tenth of its radius gets a rim
// sharper than its pixels, not a shrunken one.
float disc_rim() {
  float r = length(vec2(dot(v_from_hub, u_azimuth_x), dot(v_from_hub, u_azimuth_y)));
  float per_pixel = clamp(length(vec2(dFdx(r), dFdy(r))), 1e-6, 0.1 * u_rotor_radius);
  return clamp(0.5 + (u_rotor_radius - r) / per_pixel, 0.0, 1.0);
}
