#include "engine/skin/skin_attachment.h"

namespace periskin::skin {

std::optional<FrameRef> BodyFrameResolver::resolve(const std::string& frame) const {
  const auto id = world_.find(frame);
  if (!id) return std::nullopt;
  return FrameRef{*id, Pose::Identity()};
}

std::vector<std::string> BodyFrameResolver::known_frames() const {
  std::vector<std::string> out;
  for (const auto id : world_.body_ids()) out.push_back(world_.info(id).name);
  return out;
}

std::optional<FrameRef> ChainFrameResolver::resolve(const std::string& frame) const {
  for (const auto& r : chain_) {
    if (auto f = r->resolve(frame)) return f;
  }
  return std::nullopt;
}

std::vector<std::string> ChainFrameResolver::known_frames() const {
  std::vector<std::string> out;
  for (const auto& r : chain_) {
    auto k = r->known_frames();
    out.insert(out.end(), k.begin(), k.end());
  }
  return out;
}

std::optional<ResolvedAttachment> resolve_attachment(const SkinAttachment& a, const FrameResolver& r) {
  const auto f = r.resolve(a.frame);
  if (!f) return std::nullopt;
  return ResolvedAttachment{f->body, f->X_BF * a.X_FP};
}

}  // namespace periskin::skin
