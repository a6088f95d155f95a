// Skin messages: JSON round trips (infinite TTC as null) and registration for replay.
#include <gtest/gtest.h>

#include "engine/bus/message_types.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/bus/msgs/skin_stimuli.h"

namespace periskin::msgs {
namespace {

template <class M>
M round_trip(const M& m) {
  return nlohmann::json::parse(nlohmann::json(m).dump()).get<M>();
}

TEST(skin_messages, StimuliRoundTripWithInfinity) {
  SkinStimuli s;
  s.part = "l_forearm";
  TaxelStimulus t;
  t.taxel = 3;
  t.representative = 3;
  t.object = "ball";
  t.body = 4;
  t.p_TS = Eigen::Vector3d(0.01, 0.02, 0.1);
  t.v_TS_T = Eigen::Vector3d(0, 0, -0.1);
  t.D = 0.1025;
  t.TTC = std::numeric_limits<double>::infinity();
  s.stimuli.push_back(t);
  const auto j = nlohmann::json(s);
  EXPECT_TRUE(j["stimuli"][0]["TTC"].is_null());
  EXPECT_TRUE(j["stimuli"][0]["ray_distance"].is_null());
  const auto back = round_trip(s);
  ASSERT_EQ(back.stimuli.size(), 1u);
  EXPECT_TRUE(std::isinf(back.stimuli[0].TTC));
  EXPECT_EQ(back.stimuli[0].p_TS, t.p_TS);
  EXPECT_EQ(back.stimuli[0].object, "ball");
}

TEST(skin_messages, OthersRoundTrip) {
  SkinProximity p{"slab", 0.2, 1, {{12, 0.05, "ball", 2}}};
  EXPECT_EQ(round_trip(p).hits[0].distance, 0.05);
  SkinPressure q{"slab", {0, 12, 255}};
  EXPECT_EQ(round_trip(q).values, q.values);
  SkinContacts c;
  c.part = "slab";
  c.frame = "slab";
  SkinContact e;
  e.taxels = {7, 12};
  e.cop_W = Eigen::Vector3d(1, 2, 3);
  e.objects = {"ball"};
  c.contacts.push_back(e);
  EXPECT_EQ(round_trip(c).contacts[0].cop_W, e.cop_W);
}

TEST(skin_messages, RegisteredForReplay) {
  for (const char* type : {SkinProximity::kType, SkinStimuli::kType, SkinPressure::kType, SkinContacts::kType}) {
    EXPECT_EQ(bus::message_types().count(type), 1u) << type;
  }
}

}  // namespace
}  // namespace periskin::msgs
