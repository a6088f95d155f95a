// Where a skin part sits: a named frame F plus an optional fixed offset X_FP of the part
// frame P (the frame of the position file) in F, e.g. iCub's l_forearm_dh_frame in the
// l_forearm link (icub-skin README offsets).
//
// Frame names resolve to a world body B and a fixed pose X_BF through a FrameResolver:
//   BodyFrameResolver    every body by its world name: an object ("slab") or a robot link
//                        ("<robot>/<link>", the name PhysicsWorld gives links), X_BF = I;
//   ChainFrameResolver   the first of several resolvers that knows the name (robot frames
//                        that are not links, such as "icub/l_forearm_dh_frame", plug in
//                        here once robots load).
// At run time the part's pose and twist follow from the body's:
//   X_WP = X_WB X_BP,  v_WP = v_WB + w_WB × (R_WB p_BP),  w_WP = w_WB.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/world/physics_world.h"

namespace periskin::skin {

/// A frame rigidly attached to a body: body id and X_BF.
struct FrameRef {
  world::BodyId body = -1;
  Pose X_BF = Pose::Identity();
};

class FrameResolver {
 public:
  virtual ~FrameResolver() = default;
  virtual std::optional<FrameRef> resolve(const std::string& frame) const = 0;
  /// A few known names for error messages.
  virtual std::vector<std::string> known_frames() const = 0;
};

class BodyFrameResolver : public FrameResolver {
 public:
  explicit BodyFrameResolver(const world::PhysicsWorld& world) : world_(world) {}
  std::optional<FrameRef> resolve(const std::string& frame) const override;
  std::vector<std::string> known_frames() const override;

 private:
  const world::PhysicsWorld& world_;
};

class ChainFrameResolver : public FrameResolver {
 public:
  void add(std::shared_ptr<const FrameResolver> r) { chain_.push_back(std::move(r)); }
  std::optional<FrameRef> resolve(const std::string& frame) const override;
  std::vector<std::string> known_frames() const override;

 private:
  std::vector<std::shared_ptr<const FrameResolver>> chain_;
};

struct SkinAttachment {
  std::string frame;
  Pose X_FP = Pose::Identity();
};

/// An attachment resolved to a body: X_BP = X_BF X_FP.
struct ResolvedAttachment {
  world::BodyId body = -1;
  Pose X_BP = Pose::Identity();

  Pose X_WP(const world::PhysicsWorld& w) const { return w.pose(body) * X_BP; }
  /// v_WP (origin of P) and w_WP in W.
  void twist_WP(const world::PhysicsWorld& w, Vec3& v_WP, Vec3& w_WP) const {
    const Pose X_WB = w.pose(body);
    w_WP = w.angular_velocity(body);
    v_WP = w.linear_velocity(body) + w_WP.cross(X_WB.linear() * X_BP.translation());
  }
};

/// Resolves; nullopt when the frame is unknown.
std::optional<ResolvedAttachment> resolve_attachment(const SkinAttachment& a, const FrameResolver& r);

}  // namespace periskin::skin
