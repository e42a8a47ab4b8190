#version 330 core
// Depth only: the aircraft's shadow map (render/aircraft_shadow_map.cpp).
void main() {}
