// recorder: logs chosen bus topics to a JSON Lines file in the output folder (format:
// engine/bus/recording.h). Subscribes in Reset, after every plugin has advertised its
// topics, so it records everything published from step 0 on.
//
// Phase: PostStep every step (set no rate_hz: a lower rate only batches the writes).
// Parameters:
//   topics  string list  topics to record; ["*"] = every topic that exists at Reset
//   file    string       file name inside the output folder         (default topics.jsonl)
// Output: <out>/<file>, written as <file>.partial and renamed at the end of the run.
#include <algorithm>

#include "engine/bus/recording.h"
#include "engine/plugin/registry.h"

namespace periskin::plugins {

class RecorderPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    plugin::Schema s;
    s.add("topics", plugin::ParamType::kStringList, "topics to record; [\"*\"]: all")
        .def_node(YAML::Load("['*']"));
    s.add("file", plugin::ParamType::kString, "file name inside the output folder")
        .def("topics.jsonl");
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    topics_ = ctx.params().get_strings("topics");
    file_ = ctx.params().get_string("file");
    if (file_.empty() || file_.find('/') != std::string::npos) {
      ctx.params().fail("file", "a plain file name");
    }
    path_ = ctx.output_dir() / file_;
    world_name_ = ctx.world_spec().name;
    seed_ = ctx.world_spec().seed;
    params_ = &ctx.params();
  }

  void reset(plugin::ResetContext& ctx) override {
    queues_.clear();
    std::vector<std::string> names;
    if (topics_.size() == 1 && topics_[0] == "*") {
      for (const auto* t : ctx.bus().topics()) names.push_back(t->name());
    } else {
      names = topics_;
    }
    for (const auto& n : names) {
      bus::TopicBase* t = ctx.bus().find(n);
      if (!t) {
        std::string known;
        for (const auto* k : ctx.bus().topics()) known += (known.empty() ? "" : ", ") + k->name();
        params_->fail("topics", "topics that some plugin publishes ('" + n +
                                    "' is not; known: " + (known.empty() ? "none" : known) + ")");
      }
      queues_.push_back({t->type(), t->subscribe_erased(1u << 20)});
    }
    writer_ = std::make_unique<bus::RecordWriter>(path_, world_name_, seed_);
  }

  void post_step(plugin::PostStepContext&) override { drain(); }

  void finish(plugin::FinishContext&) override {
    drain();
    writer_->close();
  }

  nlohmann::json summary() const override {
    return {{"file", file_}, {"messages", writer_ ? writer_->written() : 0}};
  }

 private:
  void drain() {
    std::vector<bus::RecordedMessage> batch;
    for (auto& [type, q] : queues_) {
      for (auto& e : q->take_json()) batch.push_back({e.stamp, e.topic, type, std::move(e.msg)});
    }
    std::sort(batch.begin(), batch.end(),
              [](const auto& a, const auto& b) { return a.stamp.seq < b.stamp.seq; });
    for (const auto& m : batch) writer_->write(m);
  }

  std::vector<std::string> topics_;
  std::string file_;
  std::filesystem::path path_;
  std::string world_name_;
  uint64_t seed_ = 0;
  const plugin::Params* params_ = nullptr;
  std::vector<std::pair<std::string, std::shared_ptr<bus::QueueBase>>> queues_;
  std::unique_ptr<bus::RecordWriter> writer_;
};

PERISKIN_PLUGIN(RecorderPlugin, "recorder", "records bus topics to a JSON Lines file")

}  // namespace periskin::plugins
