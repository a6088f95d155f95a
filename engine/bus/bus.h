// The event bus: the only way plugins talk to each other.
//
// Topics are created on first advertise() or subscribe() and carry exactly one message type;
// using a topic with another type is an error naming both types. The runner advances the
// bus clock (set_clock) before each phase, so every message is stamped with the sim step
// and time at which it was published plus a global sequence number.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/bus/topic.h"
#include "engine/core/error.h"

namespace periskin::bus {

class Bus {
 public:
  static constexpr size_t kDefaultDepth = 10000;

  template <class M>
  Publisher<M> advertise(const std::string& topic) {
    return Publisher<M>(this, &topic_for<M>(topic));
  }
  template <class M>
  Subscription<M> subscribe(const std::string& topic, size_t depth = kDefaultDepth) {
    return Subscription<M>(topic_for<M>(topic).subscribe(depth));
  }

  /// Type-erased access (recorder, replayer, tools). nullptr when the topic does not exist.
  TopicBase* find(const std::string& topic) const;
  /// All topics, sorted by name.
  std::vector<const TopicBase*> topics() const;
  /// Creates a topic of a registered message type by its type name (replayer).
  TopicBase& topic_by_type(const std::string& topic, const std::string& type);

  void set_clock(int64_t step, double t) {
    step_ = step;
    t_ = t;
  }
  Stamp next_stamp() { return Stamp{step_, t_, ++seq_}; }
  uint64_t published() const { return seq_; }

 private:
  template <class M>
  Topic<M>& topic_for(const std::string& name) {
    auto it = topics_.find(name);
    if (it == topics_.end()) {
      auto topic = std::make_unique<Topic<M>>(name);
      auto* raw = topic.get();
      topics_.emplace(name, std::move(topic));
      return *raw;
    }
    check_type(*it->second, M::kType);
    return static_cast<Topic<M>&>(*it->second);
  }
  void check_type(const TopicBase& topic, const std::string& type) const;

  std::map<std::string, std::unique_ptr<TopicBase>> topics_;
  int64_t step_ = 0;
  double t_ = 0.0;
  uint64_t seq_ = 0;
};

template <class M>
Stamp Publisher<M>::publish(M msg) {
  const Stamp stamp = bus_->next_stamp();
  topic_->publish(std::make_shared<const M>(std::move(msg)), stamp);
  return stamp;
}

}  // namespace periskin::bus
