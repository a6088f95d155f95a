// Robot frames for skin attachments: "<robot>/<frame>" for any link or merged frame of a
// robot in the world (e.g. "icub/l_forearm_dh_frame"), resolved to the body that carries
// it ("icub/l_forearm") and its fixed pose there from the robot's kinematics. Registered as
// the "robots" frame-resolver factory at load time.
#include "engine/robot/sim_robot.h"
#include "engine/skin/frame_resolver_registry.h"

namespace periskin::skin {
namespace {

class RobotFrameResolver : public FrameResolver {
 public:
  explicit RobotFrameResolver(const world::PhysicsWorld& world) : world_(world) {}

  std::optional<FrameRef> resolve(const std::string& name) const override {
    const size_t slash = name.find('/');
    if (slash == std::string::npos) return std::nullopt;
    const std::string robot_name = name.substr(0, slash), frame = name.substr(slash + 1);
    if (!world_.has_robot(robot_name)) return std::nullopt;
    const robot::Kinematics& kin = world_.robot(robot_name).kinematics();
    if (!kin.has_frame(frame)) return std::nullopt;
    const int body = kin.frame_body(frame);
    const auto id = world_.find(robot_name + "/" + world_.robot(robot_name).model().links[body].name);
    if (!id) return std::nullopt;  // a body without collision geometry is not a world body
    return FrameRef{*id, kin.frame_in_body(frame)};
  }

  std::vector<std::string> known_frames() const override {
    std::vector<std::string> out;
    for (const auto& r : world_.robot_names()) {
      for (const auto& f : world_.robot(r).kinematics().frame_names()) {
        if (f.find("dh_frame") != std::string::npos) out.push_back(r + "/" + f);
      }
    }
    return out;
  }

 private:
  const world::PhysicsWorld& world_;
};

const bool registered = [] {
  register_frame_resolver_factory("robots", [](const world::PhysicsWorld& w) {
    return std::make_shared<RobotFrameResolver>(w);
  });
  return true;
}();

}  // namespace
}  // namespace periskin::skin
