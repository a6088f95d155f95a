#include "engine/skin/frame_resolver_registry.h"

#include <map>

namespace periskin::skin {
namespace {

std::map<std::string, FrameResolverFactory>& factories() {
  static std::map<std::string, FrameResolverFactory> f;
  return f;
}

}  // namespace

void register_frame_resolver_factory(const std::string& name, FrameResolverFactory factory) {
  factories()[name] = std::move(factory);
}

std::shared_ptr<const FrameResolver> make_frame_resolver(const world::PhysicsWorld& world) {
  auto chain = std::make_shared<ChainFrameResolver>();
  for (const auto& [name, f] : factories()) {
    if (auto r = f(world)) chain->add(std::move(r));
  }
  chain->add(std::make_shared<BodyFrameResolver>(world));
  return chain;
}

}  // namespace periskin::skin
