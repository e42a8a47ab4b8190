#version 330 core
// Benchmark helper: the cheapest possible fragment, to measure the fill
// bound of the rasteriser with the dust pass's own billboards and target.
flat in vec4 v_radiance_tau;
out vec4 o_accumulation;
void main() { o_accumulation = v_radiance_tau; }
