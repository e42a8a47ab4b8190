#version 330 core
// Multisampled surfaces to one sample a pixel (render/multisample_resolve.h).
// Colour: the samples' mean, in linear light (before the sRGB encoding).
// Distance and depth: the farthest sample's. The dust is then summed to
// the far surface over the whole pixel: where an airframe or a post edge
// covers part of a pixel, that part gets the dust between it and the far
// surface too (the edge thins a little in dust). The nearest sample's
// would instead leave the far part of the pixel with no dust beyond the
// near surface: a halo of clear ground around every silhouette in the
// cloud, which is worse. The sky (1e30) and the cockpit frame's "no
// surface" (-1) order as they should under max.
uniform sampler2DMS u_color;
uniform sampler2DMS u_distance;
uniform sampler2DMS u_depth;
uniform int u_samples;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_distance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  float distance_m = -1.0, depth = 0.0;
  for (int i = 0; i < u_samples; ++i) {
    sum += texelFetch(u_color, p, i);
    distance_m = max(distance_m, texelFetch(u_distance, p, i).r);
    depth = max(depth, texelFetch(u_depth, p, i).r);
  }
  o_color = sum / float(u_samples);
  o_distance = distance_m;
  gl_FragDepth = depth;
}
