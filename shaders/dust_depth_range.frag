#version 330 core
// A coarse dust level's terrain distances (dust_pass.cpp): each cell's
// nearest and farthest ray parameter over the full-resolution pixels it
// covers, built from the level below (2 x 2 of its cells) or, for the first
// level, from the frame's distances. Cells carry a border of one cell on
// every side; border cells take the nearest on-screen cells'. A negative
// distance is no surface (the rotor discs' layer where there is no disc):
// left out, and a cell with none is (-1, -1), which no distance reaches.
uniform sampler2D u_source;
uniform int u_source_is_frame;  // 1: R32F frame distances, no border; 0: RG32F level
uniform vec2 u_source_cells;    // on-screen cells (pixels) of the source
out vec2 o_range;

void main() {
  ivec2 cell = ivec2(gl_FragCoord.xy) - 1;  // this level's cell, -1 = the border
  int border = u_source_is_frame != 0 ? 0 : 1;
  vec2 range = vec2(1e38, -1e38);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      ivec2 s = clamp(2 * cell + ivec2(i, j), ivec2(0), ivec2(u_source_cells) - 1) + border;
      vec2 r = u_source_is_frame != 0 ? texelFetch(u_source, s, 0).rr : texelFetch(u_source, s, 0).rg;
      if (r.y < 0.0) continue;
      range = vec2(min(range.x, r.x), max(range.y, r.y));
    }
  o_range = range.y < 0.0 ? vec2(-1.0) : range;
}
