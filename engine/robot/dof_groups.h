// Named groups of iCub joints used in plugin parameters (`dofs: [arm, torso, l_elbow]`):
// "arm" = the 7 joints of both arms (shoulder pitch/roll/yaw, elbow, wrist prosup/pitch/yaw),
// "torso" = torso pitch/roll/yaw; any other name stands for itself.
#pragma once

#include <string>
#include <vector>

namespace periskin::robot {

inline std::vector<std::string> dof_group_joints(const std::string& name) {
  std::vector<std::string> joints;
  if (name == "arm") {
    for (const char* side : {"l_", "r_"}) {
      for (const char* j : {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                            "wrist_prosup", "wrist_pitch", "wrist_yaw"}) {
        joints.push_back(std::string(side) + j);
      }
    }
  } else if (name == "torso") {
    joints = {"torso_pitch", "torso_roll", "torso_yaw"};
  } else {
    joints = {name};
  }
  return joints;
}

}  // namespace periskin::robot
