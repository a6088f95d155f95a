// Typed topics, publishers and subscriptions of the event bus.
//
// A message type M is a plain struct with
//   static constexpr const char* kType = "periskin.msgs.Name";
// and nlohmann::json to_json/from_json (found by ADL) for recording and replay.
//
// Delivery: publishing appends one shared, immutable copy of the message to the queue of
// every subscription of the topic, immediately. A subscriber sees everything published
// since its last take(), in publication order. Since plugins run one at a time in a fixed
// order (see runner/scheduler.h), who sees a message when is fully determined by that
// order; nothing depends on threads or wall time. Each subscription queue is bounded
// (depth, default 10000 messages); when full the oldest message is dropped and counted.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/bus/stamp.h"

namespace periskin::bus {

class Bus;

/// A received message: its stamp and a shared read-only payload.
template <class M>
struct Envelope {
  Stamp stamp;
  std::shared_ptr<const M> msg;
  const M& operator*() const { return *msg; }
  const M* operator->() const { return msg.get(); }
};

/// A type-erased received message, as the recorder sees it.
struct ErasedEnvelope {
  Stamp stamp;
  std::string topic;
  nlohmann::json msg;
};

/// The type-erased part of a subscription queue (for the recorder and drop accounting).
class QueueBase {
 public:
  explicit QueueBase(size_t depth) : depth_(depth) {}
  virtual ~QueueBase() = default;
  uint64_t dropped() const { return dropped_; }
  size_t depth() const { return depth_; }
  virtual size_t size() const = 0;
  /// Pops all queued messages as JSON (for the recorder).
  virtual std::vector<ErasedEnvelope> take_json() = 0;

 protected:
  size_t depth_;
  uint64_t dropped_ = 0;
};

template <class M>
class Queue : public QueueBase {
 public:
  Queue(std::string topic, size_t depth) : QueueBase(depth), topic_(std::move(topic)) {}
  void push(const Envelope<M>& e) {
    if (items_.size() >= depth_) {
      items_.pop_front();
      ++dropped_;
    }
    items_.push_back(e);
  }
  std::vector<Envelope<M>> take() {
    std::vector<Envelope<M>> out(items_.begin(), items_.end());
    items_.clear();
    return out;
  }
  size_t size() const override { return items_.size(); }
  std::vector<ErasedEnvelope> take_json() override {
    std::vector<ErasedEnvelope> out;
    out.reserve(items_.size());
    for (const auto& e : items_) out.push_back({e.stamp, topic_, nlohmann::json(*e.msg)});
    items_.clear();
    return out;
  }

 private:
  std::string topic_;
  std::deque<Envelope<M>> items_;
};

/// The type-erased part of a topic.
class TopicBase {
 public:
  TopicBase(std::string name, std::string type) : name_(std::move(name)), type_(std::move(type)) {}
  virtual ~TopicBase() = default;
  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  uint64_t published() const { return published_; }
  size_t num_subscriptions() const { return queues_.size(); }
  /// A queue that receives every message as JSON-convertible payload (recorder).
  virtual std::shared_ptr<QueueBase> subscribe_erased(size_t depth) = 0;
  /// Publishes a message decoded from JSON (replayer); throws on a malformed payload.
  virtual void publish_json(const nlohmann::json& msg, const Stamp& stamp) = 0;

 protected:
  std::string name_;
  std::string type_;
  uint64_t published_ = 0;
  std::vector<std::shared_ptr<QueueBase>> queues_;
};

template <class M>
class Topic : public TopicBase {
 public:
  explicit Topic(std::string name) : TopicBase(std::move(name), M::kType) {}

  void publish(std::shared_ptr<const M> msg, const Stamp& stamp) {
    ++published_;
    const Envelope<M> e{stamp, std::move(msg)};
    for (auto& q : queues_) static_cast<Queue<M>*>(q.get())->push(e);
  }
  std::shared_ptr<Queue<M>> subscribe(size_t depth) {
    auto q = std::make_shared<Queue<M>>(name_, depth);
    queues_.push_back(q);
    return q;
  }
  std::shared_ptr<QueueBase> subscribe_erased(size_t depth) override { return subscribe(depth); }
  void publish_json(const nlohmann::json& j, const Stamp& stamp) override {
    publish(std::make_shared<const M>(j.get<M>()), stamp);
  }
};

/// Publishes messages of type M on one topic; cheap to copy.
template <class M>
class Publisher {
 public:
  Publisher() = default;
  Publisher(Bus* bus, Topic<M>* topic) : bus_(bus), topic_(topic) {}
  /// Publishes with the bus's current stamp. Returns the stamp given to the message.
  Stamp publish(M msg);
  bool valid() const { return topic_ != nullptr; }
  const std::string& topic() const { return topic_->name(); }

 private:
  Bus* bus_ = nullptr;
  Topic<M>* topic_ = nullptr;
};

/// Receives the messages of one topic published after the subscription was made.
template <class M>
class Subscription {
 public:
  Subscription() = default;
  explicit Subscription(std::shared_ptr<Queue<M>> q) : queue_(std::move(q)) {}
  /// All messages since the last take(), oldest first.
  std::vector<Envelope<M>> take() { return queue_->take(); }
  /// The newest message since the last take() (older ones are discarded), or nullptr.
  std::shared_ptr<const M> take_latest() {
    auto all = queue_->take();
    return all.empty() ? nullptr : all.back().msg;
  }
  size_t pending() const { return queue_->size(); }
  uint64_t dropped() const { return queue_->dropped(); }
  bool valid() const { return queue_ != nullptr; }

 private:
  std::shared_ptr<Queue<M>> queue_;
};

}  // namespace periskin::bus
