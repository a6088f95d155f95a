// replay: publishes the messages of a recording again, each at the step it was recorded in,
// so that learners and tools can be re-run on recorded data without the plugins that
// produced it.
//
// Phase: PostStep every step; a message recorded during step k is republished in the
// PostStep of step k, in its recorded order.
// Parameters:
//   file    string       the recording (relative to the world file's folder)     (required)
//   topics  string list  topics to replay; ["*"] = all in the file            (default ["*"])
//   prefix  string       prepended to every replayed topic name                 (default "")
// Topics out: the recorded topics (with the prefix), of their recorded message types.
#include "engine/bus/message_types.h"
#include "engine/bus/recording.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"

namespace periskin::plugins {

class ReplayPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    plugin::Schema s;
    s.add("file", plugin::ParamType::kString, "recording to replay (JSON Lines)");
    s.add("topics", plugin::ParamType::kStringList, "topics to replay; [\"*\"]: all")
        .def_node(YAML::Load("['*']"));
    s.add("prefix", plugin::ParamType::kString, "prepended to replayed topic names").def("");
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    std::filesystem::path file = ctx.params().get_string("file");
    if (file.is_relative()) file = ctx.world_spec().file.parent_path() / file;
    const auto wanted = ctx.params().get_strings("topics");
    const bool all = wanted.size() == 1 && wanted[0] == "*";
    const std::string prefix = ctx.params().get_string("prefix");
    for (auto& m : bus::read_recording(file)) {
      if (!all && std::find(wanted.begin(), wanted.end(), m.topic) == wanted.end()) continue;
      m.topic = prefix + m.topic;
      messages_.push_back(std::move(m));
    }
    for (const auto& m : messages_) {
      if (!topics_.count(m.topic)) topics_[m.topic] = &ctx.bus().topic_by_type(m.topic, m.type);
    }
    file_ = file.string();
  }

  void post_step(plugin::PostStepContext& ctx) override {
    while (next_ < messages_.size() && messages_[next_].stamp.step <= ctx.step()) {
      const auto& m = messages_[next_++];
      try {
        topics_.at(m.topic)->publish_json(m.msg, ctx.bus().next_stamp());
      } catch (const nlohmann::json::exception& e) {
        throw core::InputError(file_ + ": message seq " + std::to_string(m.stamp.seq) + " on " +
                               m.topic + " does not decode as " + m.type + ": " + e.what());
      }
      ++replayed_;
    }
  }

  nlohmann::json summary() const override {
    return {{"file", file_}, {"messages", messages_.size()}, {"replayed", replayed_}};
  }

 private:
  std::vector<bus::RecordedMessage> messages_;
  std::map<std::string, bus::TopicBase*> topics_;
  size_t next_ = 0;
  uint64_t replayed_ = 0;
  std::string file_;
};

PERISKIN_PLUGIN(ReplayPlugin, "replay", "publishes a recording's messages again")

}  // namespace periskin::plugins
