#pragma once
// The cluster CSV that drives the renderer from any external physics or a
// host simulator: header x,y,z,sigma,count,diameter (metres, particles,
// metres) and optional r,g,b (linear 0..1).

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "physics/cluster.h"

namespace brownout::tools {

std::vector<physics::Cluster> read_cluster_csv(const std::filesystem::path& path,
                                               const Eigen::Vector3f& default_color);
std::vector<physics::Cluster> parse_cluster_csv(const std::string& text, const std::string& file,
                                                const Eigen::Vector3f& default_color);

}  // namespace brownout::tools
