// The structural pass over a URDF with TinyXML, before urdfdom reads it: well-formed XML
// with a <robot> root, finite and sensible numbers in links, joints whose parent and child
// exist, one tree (no loop, one root). Gives line numbers and the file order of joints.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace periskin::robot {

/// A <joint> element as the structural pass found it.
struct UrdfJointElement {
  std::string name, type, parent, child;
  int line = 0;
};

struct UrdfStructure {
  std::map<std::string, int> link_lines;    // link name -> line
  std::vector<UrdfJointElement> joints;     // file order
  std::string root;                         // the one root link
};

/// Throws core::InputError naming the file, the line and the element for what it rejects.
UrdfStructure check_urdf_structure(const std::filesystem::path& file);

}  // namespace periskin::robot
