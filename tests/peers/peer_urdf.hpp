#pragma once
// URDF text helpers shared by the KDL and MuJoCo harnesses (tests and peer benchmarks).

#include <string>
#include <vector>

namespace rodyn {
namespace peers {

/// Whole file as a string (throws std::runtime_error when it cannot be read).
std::string read_text(const std::string& path);

/// Writes `text` to a fresh file under the temp directory; returns its path.
std::string write_temp(const std::string& text, const std::string& stem, const std::string& ext);

/// The URDF without <visual> and <collision> elements (meshes are absent from models/).
std::string strip_visual_collision(std::string xml);

/// The URDF without the named links and the joints whose child is one of them.
std::string remove_links(std::string xml, const std::vector<std::string>& links);

/// The URDF with a `world` link and a floating joint `root_joint` from it to `root_link`
/// (MuJoCo then creates a free joint).
std::string add_floating_root(std::string xml, const std::string& root_link);

}  // namespace peers
}  // namespace rodyn
