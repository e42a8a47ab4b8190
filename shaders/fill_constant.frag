#version 330 core
// Benchmark helper: the cheapest possible fragment, to measure the fill
// bound of the rasteriser with the dust pass's own billboards and target.
out vec4 o_accumulation;
void main() { o_accumulation = vec4(0.001, 0.001, 0.001, 0.001); }
