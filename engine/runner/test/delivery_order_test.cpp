// Delivery order across priorities, phases and rates, as docs/architecture.md states:
// a subscriber sees a message at its first phase that runs after the publication in the
// fixed order (PreStep by priority, physics, PostStep by priority).
#include <gtest/gtest.h>

#include "engine/plugin/registry.h"
#include "engine/runner/rate_schedule.h"
#include "engine/runner/simulation.h"

namespace periskin {
namespace {

struct Tick {
  static constexpr const char* kType = "periskin.test.Tick";
  int64_t k = 0;
  std::string phase;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Tick, k, phase)

// Publishes Tick{k, "pre"} in PreStep and Tick{k, "post"} in PostStep on "ticks".
class TickSource : public plugin::Plugin {
 public:
  static plugin::Schema schema() { return {}; }
  void configure(plugin::ConfigureContext& ctx) override {
    pub_ = ctx.bus().advertise<Tick>("ticks");
  }
  void pre_step(plugin::PreStepContext& ctx) override { pub_.publish({ctx.step(), "pre"}); }
  void post_step(plugin::PostStepContext& ctx) override { pub_.publish({ctx.step(), "post"}); }
  bus::Publisher<Tick> pub_;
};
PERISKIN_PLUGIN(TickSource, "test_tick_source", "test: publishes ticks")

// Logs, per phase call, what it received: "<phase>@<k>: pre0 post0 ...".
class TickSink : public plugin::Plugin {
 public:
  static plugin::Schema schema() { return {}; }
  static std::map<std::string, std::vector<std::string>>& logs() {
    static std::map<std::string, std::vector<std::string>> l;
    return l;
  }
  void configure(plugin::ConfigureContext& ctx) override {
    sub_ = ctx.bus().subscribe<Tick>("ticks");
    name_ = ctx.instance_name();
  }
  void pre_step(plugin::PreStepContext& ctx) override { log("pre", ctx.step()); }
  void post_step(plugin::PostStepContext& ctx) override { log("post", ctx.step()); }
  void log(const char* phase, int64_t k) {
    std::string line = std::string(phase) + "@" + std::to_string(k) + ":";
    for (const auto& e : sub_.take()) line += " " + e->phase + std::to_string(e->k);
    logs()[name_].push_back(line);
  }
  bus::Subscription<Tick> sub_;
  std::string name_;
};
PERISKIN_PLUGIN(TickSink, "test_tick_sink", "test: logs received ticks")

world::WorldSpec spec_with(std::vector<world::PluginSpec> plugins) {
  world::WorldSpec w;
  w.name = "delivery";
  w.file = "delivery.yaml";
  w.physics.gravity = Vec3::Zero();
  w.plugins = std::move(plugins);
  return w;
}

world::PluginSpec block(const std::string& type, const std::string& name, int priority,
                        double rate_hz = 0.0) {
  world::PluginSpec p;
  p.type = type;
  p.name = name;
  p.priority = priority;
  p.rate_hz = rate_hz;
  return p;
}

TEST(DeliveryOrder, FollowsPriorityPhaseAndRate) {
  TickSink::logs().clear();
  // File order differs from priority order on purpose.
  runner::Simulation sim(
      spec_with({block("test_tick_sink", "late", 5), block("test_tick_sink", "early", -5),
                 block("test_tick_source", "source", 0), block("test_tick_sink", "slow", 5, 250.0)}),
      "/tmp");
  for (int i = 0; i < 5; ++i) sim.step();
  const auto& L = TickSink::logs();
  // early (priority -5) runs before the source in each phase.
  EXPECT_EQ(L.at("early")[0], "pre@0:");
  EXPECT_EQ(L.at("early")[1], "post@0: pre0");
  EXPECT_EQ(L.at("early")[2], "pre@1: post0");
  EXPECT_EQ(L.at("early")[3], "post@1: pre1");
  // late (priority 5) runs after it: it sees the same step's messages of both phases.
  EXPECT_EQ(L.at("late")[0], "pre@0: pre0");
  EXPECT_EQ(L.at("late")[1], "post@0: post0");
  EXPECT_EQ(L.at("late")[2], "pre@1: pre1");
  // slow runs at 250 Hz (steps 0, 4, 8, ...) and receives everything queued meanwhile.
  ASSERT_EQ(L.at("slow").size(), 4u);  // pre@0 post@0 pre@4 post@4
  EXPECT_EQ(L.at("slow")[0], "pre@0: pre0");
  EXPECT_EQ(L.at("slow")[1], "post@0: post0");
  EXPECT_EQ(L.at("slow")[2], "pre@4: pre1 post1 pre2 post2 pre3 post3 pre4");
  EXPECT_EQ(L.at("slow")[3], "post@4: post4");
}

TEST(DeliveryOrder, EqualPrioritiesRunInFileOrder) {
  TickSink::logs().clear();
  runner::Simulation sim(spec_with({block("test_tick_sink", "first", 0),
                                    block("test_tick_source", "source", 0),
                                    block("test_tick_sink", "second", 0)}),
                         "/tmp");
  sim.step();
  EXPECT_EQ(TickSink::logs().at("first")[1], "post@0: pre0");
  EXPECT_EQ(TickSink::logs().at("second")[1], "post@0: post0");
}

TEST(DeliveryOrder, MessagesCarryTheSimClockAndAGlobalSequence) {
  bus::Bus bus;
  auto pub = bus.advertise<Tick>("ticks");
  auto sub = bus.subscribe<Tick>("ticks");
  bus.set_clock(7, 0.008);
  pub.publish({7, "x"});
  pub.publish({7, "y"});
  const auto got = sub.take();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].stamp.step, 7);
  EXPECT_DOUBLE_EQ(got[0].stamp.t, 0.008);
  EXPECT_EQ(got[0].stamp.seq + 1, got[1].stamp.seq);
  EXPECT_TRUE(sub.take().empty());
}

TEST(Bus, SubscriptionQueuesAreBoundedAndCountDrops) {
  bus::Bus bus;
  auto pub = bus.advertise<Tick>("ticks");
  auto sub = bus.subscribe<Tick>("ticks", 3);
  for (int i = 0; i < 5; ++i) pub.publish({i, "p"});
  const auto got = sub.take();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got.front()->k, 2);  // the two oldest were dropped
  EXPECT_EQ(sub.dropped(), 2u);
}

TEST(Bus, LateSubscribersSeeOnlyLaterMessagesAndLatestDropsOlder) {
  bus::Bus bus;
  auto pub = bus.advertise<Tick>("ticks");
  pub.publish({0, "before"});
  auto sub = bus.subscribe<Tick>("ticks");
  pub.publish({1, "a"});
  pub.publish({2, "b"});
  auto latest = sub.take_latest();
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->k, 2);
  EXPECT_EQ(sub.pending(), 0u);
}

struct Other {
  static constexpr const char* kType = "periskin.test.Other";
  int x = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Other, x)

TEST(Bus, ATopicCarriesOneType) {
  bus::Bus bus;
  bus.advertise<Tick>("ticks");
  try {
    bus.subscribe<Other>("ticks");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "topic 'ticks' carries periskin.test.Tick, not periskin.test.Other");
  }
}

TEST(RateSchedule, RunsOnAverageAtItsRateWithoutDrift) {
  const runner::RateSchedule every(0.0, 0.001), fifty(50.0, 0.001), thirty(30.0, 0.001);
  int n_every = 0, n_fifty = 0, n_thirty = 0;
  std::vector<int64_t> thirty_steps;
  for (int64_t k = 0; k < 3000; ++k) {
    n_every += every.due(k);
    n_fifty += fifty.due(k);
    if (thirty.due(k)) {
      ++n_thirty;
      if (thirty_steps.size() < 4) thirty_steps.push_back(k);
    }
  }
  EXPECT_EQ(n_every, 3000);
  EXPECT_EQ(n_fifty, 150);
  EXPECT_EQ(n_thirty, 90);
  EXPECT_EQ(thirty_steps, (std::vector<int64_t>{0, 34, 67, 100}));
  EXPECT_TRUE(fifty.due(20));
  EXPECT_FALSE(fifty.due(21));
}

}  // namespace
}  // namespace periskin
