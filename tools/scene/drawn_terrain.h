#pragma once
// The mesh the renderer draws for a scene's terrain: the terrain's own,
// and its ground objects (terrain.objects, render/ground_objects.h) about
// the landing point. Built where a frame is drawn, not when a scene is
// read: the physics' ground is the terrain mesh alone, and the commands
// that only simulate never need the objects.

#include <memory>

#include "render/triangle_mesh.h"
#include "tools/scene/scene.h"

namespace brownout::tools {

// The terrain with its objects (the loaded mesh itself when they are off or
// none stands on it); null without a terrain section.
std::shared_ptr<const render::TriangleMesh> drawn_terrain(const Scene& scene);

// The terrain whose hills cast the sun's shadow (render::FrameRenderer::
// set_terrain_relief): the physics' own ray cast when the scene has one,
// else one built from the loaded mesh; null without a terrain section.
std::shared_ptr<const physics::TerrainRaycast> shadow_relief(const Scene& scene);

}  // namespace brownout::tools
