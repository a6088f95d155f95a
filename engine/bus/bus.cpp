#include "engine/bus/bus.h"

#include "engine/bus/message_types.h"

namespace periskin::bus {

TopicBase* Bus::find(const std::string& topic) const {
  auto it = topics_.find(topic);
  return it == topics_.end() ? nullptr : it->second.get();
}

std::vector<const TopicBase*> Bus::topics() const {
  std::vector<const TopicBase*> out;
  for (const auto& [name, t] : topics_) out.push_back(t.get());
  return out;
}

TopicBase& Bus::topic_by_type(const std::string& topic, const std::string& type) {
  if (auto* existing = find(topic)) {
    check_type(*existing, type);
    return *existing;
  }
  const auto& types = message_types();
  auto it = types.find(type);
  if (it == types.end()) {
    throw core::InputError("topic '" + topic + "': unknown message type '" + type +
                           "' (is the plugin that defines it loaded?)");
  }
  auto created = it->second(topic);
  auto* raw = created.get();
  topics_.emplace(topic, std::move(created));
  return *raw;
}

void Bus::check_type(const TopicBase& topic, const std::string& type) const {
  if (topic.type() != type) {
    throw core::Error("topic '" + topic.name() + "' carries " + topic.type() + ", not " + type);
  }
}

}  // namespace periskin::bus
