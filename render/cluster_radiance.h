#pragma once
// The light a dust cluster sends to the eye per unit of its optical depth
// (shaders/dust.vert, mirrored): single and multiple scattering of the sun,
// the sky's and the ground's light (render/cluster_lighting.h), before the
// detail's and the airframes' shadows. The dust pass uses it to judge how
// far a relative change of the cluster's light moves a pixel (dust_pass.cpp).

#include <Eigen/Dense>

#include "physics/cluster.h"
#include "render/cluster_lighting.h"
#include "render/render_settings.h"

namespace brownout::render {

// Linear RGB radiance of cluster `c`, lit by `light`, seen from `eye`:
// its colour in unlit frames.
Eigen::Vector3d cluster_radiance(const physics::Cluster& c, const ClusterLight& light,
                                 const RenderSettings& s, const Eigen::Vector3d& eye);

}  // namespace brownout::render
