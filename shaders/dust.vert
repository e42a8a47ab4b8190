#version 330 core
// One instance per cluster: an octagon facing the eye that covers every view
// ray whose impact parameter is below b_max (docs/model.md, Rendering, step 1).
// It also hands the fragment shader the cluster's cross and dot products
// with the unnormalised pixel ray D(ndc) = forward + ndc.x ray_right +
// ndc.y ray_up. Both are linear in NDC, so screen-linear (noperspective)
// interpolation gives every fragment their exact values; that saves the
// fragment a normalize and a cross product (see optical_depth.glsl).
layout(location = 0) in vec4 a_center_sigma;  // centroid (m, world), sigma (m)
layout(location = 1) in vec4 a_color_tau;     // albedo or dust colour, tau(0)
layout(location = 2) in vec4 a_sun;           // the sun's weight per scattering order 0-3
layout(location = 3) in vec4 a_sky;           // the sky's weight, the cloud's extinction there (1/m),
                                              // the ground's light's weight, the sun's transmittance
                                              // to the ground there (render/cluster_lighting.h)
layout(location = 4) in vec4 a_detail0;       // detail: first tile offset, amplitude (render/dust_detail.h)
layout(location = 5) in vec4 a_detail1;       // detail: second tile offset, tile units per metre
layout(location = 6) in vec4 a_weight;        // the weight of its light in the frame's colour (dust.frag);
                                              // a detail increment's window: the optical depths where its
                                              // lumps fade out and are whole; 1: a detail increment

uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_forward;    // the unnormalised pixel ray is
uniform vec3 u_ray_right;  //   D(ndc) = forward + ndc.x ray_right + ndc.y ray_up
uniform vec3 u_ray_up;
uniform vec3 u_camera_up;
uniform vec3 u_camera_right;
uniform float u_epsilon;              // smallest optical depth drawn
uniform float u_near;  // near plane distance, m
uniform float u_far;   // far plane distance, m
uniform int u_lit;
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform float u_phase_g;  // Henyey-Greenstein asymmetry
uniform float u_octave_eccentricity;  // c: order i scatters with asymmetry c^i g
// Where the target lies in the frame's NDC: the full-resolution target
// spans [-1, 1]; a coarse level (dust_pass.cpp) covers a border cell more on
// each side. gl_Position = ndc * scale + offset maps frame NDC to the
// target's own.
uniform vec4 u_target_bounds;     // lo.xy, hi.xy in frame NDC
uniform vec4 u_ndc_to_target;     // scale.xy, offset.zw

noperspective out vec3 v_across;  // (c - eye) x D
noperspective out vec3 v_ray;     // D
noperspective out float v_along;  // (c - eye) . D
flat out vec4 v_radiance_tau;    // radiance L, tau(0)
flat out vec2 v_sigma_terms;     // -log2(e) / (2 sigma^2), 1 / sigma
flat out vec3 v_to_centre;       // c - eye (dust_detail.glsl)
flat out vec4 v_detail0;         // a_detail0 (amplitude 0: no detail, as upload gives without it)
flat out vec4 v_detail1;         // a_detail1
flat out float v_shade;          // the lumps' self-shadowing weight
flat out vec4 v_weight;          // a_weight
flat out vec3 v_sun_direct;      // the single-scattered sun's share of v_radiance_tau.rgb (dust.frag)

const float PI = 3.14159265358979;
// cos(pi/8): an octagon of apothem h has its corners at h / cos(pi/8).
const float OCTAGON_CORNER = 1.0 / 0.92387953251;
const float LOG2E = 1.44269504089;

// Triangle-strip order of the octagon's corners 0..7 going round.
int strip_corner(int i) {
  int table[8] = int[8](0, 1, 7, 2, 6, 3, 5, 4);
  return table[i];
}

void main() {
  vec3 c = a_center_sigma.xyz;
  float sigma = a_center_sigma.w;
  float tau0 = a_color_tau.w;

  vec3 to_centre = c - u_eye;
  float L = length(to_centre);
  vec3 w = to_centre / max(L, 1e-20);

  v_sigma_terms = vec2(-0.5 * LOG2E / (sigma * sigma), 1.0 / sigma);

  // Radiance: albedo x (ambient x sky weight + sun x sum over scattering
  // orders of 4 pi p_HG(c^i g) x the order's weight), 4 pi p = 1 when
  // isotropic (render/cluster_lighting.h). The cluster's colour is the
  // dust's bulk colour R, the reflectance of a deep layer of it (the ground
  // cover's colour); scattering in the air needs the single-scattering
  // albedo, for isotropic scatterers R = (1 - y) / (1 + y), y = sqrt(1 - w)
  // (Hapke 1981), so w = 1 - ((1 - R) / (1 + R))^2: soil of R = 0.55 is dust
  // of w = 0.92, as measured for mineral dust (docs/sources.md).
  vec3 radiance = a_color_tau.rgb;
  if (u_lit != 0) {
    vec3 bulk = clamp(a_color_tau.rgb, 0.0, 1.0);
    vec3 albedo = 1.0 - (1.0 - bulk) * (1.0 - bulk) / ((1.0 + bulk) * (1.0 + bulk));
    float g = u_phase_g;
    float cos_theta = dot(w, u_sun_direction);
    float sun = 0.0, direct = 0.0;
    for (int i = 0; i < 4; ++i) {
      float phase4pi = (1.0 - g * g) / pow(1.0 + g * g - 2.0 * g * cos_theta, 1.5);
      sun += phase4pi * a_sun[i];
      if (i == 0) direct = phase4pi * a_sun[0];
      g *= u_octave_eccentricity;
    }
    // The ground's light: the ground under the cloud, of the dust's own
    // bulk colour (the cover it rose from), lit as terrain.frag lights
    // level ground (the sky, and the sun through the cloud's shadow),
    // seen over the lower hemisphere as the sky is over the upper.
    vec3 ground = bulk * (u_ambient + u_sun_color * max(u_sun_direction.z, 0.0) * a_sky.w);
    radiance = albedo * (u_ambient * a_sky.x + ground * a_sky.z + u_sun_color * sun);
    v_sun_direct = albedo * u_sun_color * direct;
  } else {
    v_sun_direct = vec3(0.0);
  }
  v_radiance_tau = vec4(radiance, tau0);

  v_to_centre = to_centre;
  v_detail0 = a_detail0;
  v_detail1 = a_detail1;
  v_weight = a_weight;
  // A lump's excess optical depth toward the sun per unit of the noise's
  // gradient along it (in lumps): a n times the cloud's optical depth
  // across one lump, its extinction there times the lump's size
  // l = 1 / (4 a_detail1.w) (render/dust_detail.cpp), at most 1, past which
  // a lump's far side is dark whatever its depth. The lumps are the cloud's
  // (every cluster carried with it reads the same ones), so its extinction,
  // not the cluster's own. Unlit: no light to shade.
  float lump_tau = a_detail1.w > 0.0 ? a_sky.y / (4.0 * a_detail1.w) : 0.0;
  v_shade = u_lit != 0 ? v_detail0.w * min(lump_tau, 1.0) : 0.0;

  // A detail increment is drawn only where its lumps can show: out to
  // where tau(b) falls to its window's low end (dust.frag).
  float b_max = sigma * sqrt(2.0 * log(tau0 / (a_weight.w > 0.0 ? max(u_epsilon, a_weight.y) : u_epsilon)));
  int corner = strip_corner(gl_VertexID);
  float angle = (float(corner) + 0.5) * (PI / 4.0);
  vec2 unit = vec2(cos(angle), sin(angle)) * OCTAGON_CORNER;

  // The tangent cone from the eye to the b_max sphere meets the plane through
  // the centroid facing the eye in a circle of radius b_max L / sqrt(L^2 - b_max^2).
  float h = b_max * L / sqrt(max(L * L - b_max * b_max, 1e-30));
  vec3 u = cross(w, u_camera_up);
  if (dot(u, u) < 1e-8) u = cross(w, u_camera_right);
  u = normalize(u);
  vec3 v = cross(u, w);
  // Every vertex of the instance makes the same choice from the same
  // inputs. The octagon is drawn as it is only when it lies on screen;
  // otherwise a rectangle is: its bounding box clipped to the screen, or the
  // whole screen when the eye is within b_max of the centroid. Any cover of
  // the right pixels gives the same result, since the outputs below are
  // exact functions of the vertex's NDC. Triangles that reach far off screen
  // must not be drawn: llvmpipe (Mesa 22.3) interpolates noperspective
  // outputs across them with errors of up to 2x in the optical depth, in
  // straight-edged seams (and NaN when w != 1). Every vertex is emitted
  // already divided by w (w = 1), which keeps screen-linear interpolation
  // exact.
  bool eye_outside = L > b_max * 1.0001;
  bool in_front = eye_outside;
  vec4 q[8];
  for (int k = 0; k < 8; ++k) {
    float a = (float(k) + 0.5) * (PI / 4.0);
    q[k] = u_view_projection * vec4(c + h * OCTAGON_CORNER * (cos(a) * u + sin(a) * v), 1.0);
    in_front = in_front && q[k].w > u_near && q[k].w < u_far;
  }
  // An octagon that reaches behind the eye's plane (a cluster beside or
  // behind the eye, whose cone of rays straddles that plane): forward rays
  // meet the octagon's plane only where the view depth w > 0, and every
  // point of that plane is at least L from the eye, so a point of it on the
  // target (|x| <= k_x w tan_x, |y| <= k_y w tan_y, k the target's NDC
  // half-extent: 1 for the frame, a border cell more for a coarse level)
  // has w >= L / sqrt(1 + (k_x tan_x)^2 + (k_y tan_y)^2). Clipped to half
  // that depth, the octagon's projection holds every pixel it covers, and
  // its bounding box is finite. (Drawing the whole screen for it instead
  // cost the demo's in-cloud frame two thirds of its time: hundreds of
  // clusters beside the cockpit.)
  vec2 extent = max(abs(u_target_bounds.xy), abs(u_target_bounds.zw));  // k above
  float min_depth = 0.5 * L * length(u_forward) /
                    sqrt(dot(u_forward, u_forward) + extent.x * extent.x * dot(u_ray_right, u_ray_right) +
                         extent.y * extent.y * dot(u_ray_up, u_ray_up));
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  for (int k = 0; k < 8; ++k) {
    vec4 a = q[k], b = q[(k + 1) % 8];
    if (a.w >= min_depth) {
      lo = min(lo, a.xy / a.w);
      hi = max(hi, a.xy / a.w);
    }
    if ((a.w - min_depth) * (b.w - min_depth) < 0.0) {
      vec4 p = mix(a, b, (min_depth - a.w) / (b.w - a.w));
      lo = min(lo, p.xy / p.w);
      hi = max(hi, p.xy / p.w);
    }
  }
  vec2 target_lo = u_target_bounds.xy, target_hi = u_target_bounds.zw;
  bool on_screen = in_front && all(greaterThanEqual(lo, target_lo)) && all(lessThanEqual(hi, target_hi));
  vec2 ndc;
  if (on_screen) {
    vec4 p = u_view_projection * vec4(c + h * (unit.x * u + unit.y * v), 1.0);
    ndc = p.xy / p.w;
  } else {
    if (!eye_outside) {
      lo = target_lo;
      hi = target_hi;
    }
    lo = clamp(lo, target_lo, target_hi);
    hi = clamp(hi, target_lo, target_hi);
    hi = max(hi, lo);  // nothing on screen: an empty rectangle
    // Strip vertices 0-3 make the rectangle; 4-7 repeat the last corner
    // (degenerate triangles, no fragments).
    int i = min(gl_VertexID, 3);
    ndc = vec2((i & 1) != 0 ? hi.x : lo.x, (i & 2) != 0 ? hi.y : lo.y);
  }
  gl_Position = vec4(ndc * u_ndc_to_target.xy + u_ndc_to_target.zw, 0.0, 1.0);
  v_ray = u_forward + ndc.x * u_ray_right + ndc.y * u_ray_up;
  v_across = cross(to_centre, v_ray);
  v_along = dot(to_centre, v_ray);
}
