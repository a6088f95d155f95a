// Where the skin plugin looks up attachment frames: every registered FrameResolver factory
// (robot code registers one that knows its robots' named frames, e.g.
// "icub/l_forearm_dh_frame"), then every body by name (BodyFrameResolver: objects and
// robot links "<robot>/<link>").
//
//   register_frame_resolver_factory("robots", [](const world::PhysicsWorld& w) {
//     return std::make_shared<MyRobotFrames>(w);   // a FrameResolver
//   });
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/skin/skin_attachment.h"

namespace periskin::skin {

using FrameResolverFactory =
    std::function<std::shared_ptr<const FrameResolver>(const world::PhysicsWorld& world)>;

/// Registers (or replaces) a factory under a name; call from static initialisation or
/// before the simulation is built.
void register_frame_resolver_factory(const std::string& name, FrameResolverFactory factory);

/// The registered resolvers (by name order), then the body-name resolver.
std::shared_ptr<const FrameResolver> make_frame_resolver(const world::PhysicsWorld& world);

}  // namespace periskin::skin
