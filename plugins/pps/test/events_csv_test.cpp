// The events CSV reader: clear, located errors; offline learning; histogram CSV.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "plugins/pps/events_csv.h"

namespace periskin::pps {
namespace {

const char* kHeader = "event,t,x,y,z,vx,vy,vz,touched\n";

std::string csv_error(const std::string& text) {
  try {
    parse_events_csv(text, "ev.csv");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(EventsCsv, ParsesEventsInAnyColumnOrder) {
  const auto ev = parse_events_csv(
      "touched,event,t,x,y,z,vx,vy,vz\n1,7,0,0,0,0.1,0,0,-0.1\n1,7,0.05,0,0,0.095,0,0,-0.1\n"
      "0,8,0,0.05,0,0.1,0,0,-0.1\n",
      "ev.csv");
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].id, 7);
  EXPECT_TRUE(ev[0].touched);
  EXPECT_EQ(ev[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(ev[0].samples[1].p_TS.z(), 0.095);
  EXPECT_FALSE(ev[1].touched);
}

TEST(EventsCsv, BadInputNamesTheLine) {
  const std::string h = kHeader;
  EXPECT_NE(csv_error("event,t,x,y,z,vx,vy,touched\n").find("missing column(s) vz"), std::string::npos);
  EXPECT_NE(csv_error("event,t,x,y,z,vx,vy,vz,touched,colour\n").find("unknown column 'colour'"), std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,0.1,0,0,-0.1,1\n1,0.05,0,0,nan,0,0,-0.1,1\n").find("ev.csv:3: column 'z': expected a finite number"),
            std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,abc,0,0,-0.1,1\n").find("ev.csv:2: column 'z': expected a number, found 'abc'"),
            std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,0.1,0,0,-0.1\n").find("ev.csv:2: expected 9 fields, found 8"), std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,0.1,0,0,-0.1,2\n").find("'touched': expected 0 or 1"), std::string::npos);
  EXPECT_NE(csv_error(h + "1.5,0,0,0,0.1,0,0,-0.1,1\n").find("integer id"), std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,0.1,0,0,-0.1,1\n1,0.1,0,0,0.1,0,0,-0.1,0\n").find("changes within event"), std::string::npos);
  EXPECT_NE(csv_error(h + "1,0.1,0,0,0.1,0,0,-0.1,1\n1,0.0,0,0,0.1,0,0,-0.1,1\n").find("time goes backwards"), std::string::npos);
  EXPECT_NE(csv_error(h + "1,0,0,0,0.1,0,0,-0.1,1\n2,0,0,0,0.1,0,0,-0.1,1\n1,1,0,0,0.1,0,0,-0.1,1\n").find("contiguous"),
            std::string::npos);
  EXPECT_NE(csv_error("").find("empty file"), std::string::npos);
}

TEST(EventsCsv, OfflineLearningAndHistogramCsv) {
  // Event 1 ends on the taxel, event 2 elsewhere on the part.
  std::string text = kHeader;
  for (int k = 0; k < 20; ++k) text += "1," + std::to_string(0.05 * k) + ",0,0," + std::to_string(0.1 - 0.005 * k) + ",0,0,-0.1,1\n";
  for (int k = 0; k < 20; ++k) text += "2," + std::to_string(0.05 * k) + ",0.03,0," + std::to_string(0.1 - 0.005 * k) + ",0,0,-0.1,0\n";
  PpsModel m = make_single_taxel_model();
  const auto st = learn_events(m, parse_events_csv(text, "x.csv"));
  EXPECT_EQ(st.events, 2);
  EXPECT_EQ(st.positive_events, 1);
  EXPECT_EQ(st.negative_events, 1);
  EXPECT_EQ(st.positive_samples, 20u);
  EXPECT_EQ(st.negative_samples, 20u);
  const std::string csv = histograms_csv(m);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "taxel,d_bin,ttc_bin,d_lo,d_hi,ttc_lo,ttc_hi,positive,negative");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 33);
  EXPECT_NE(csv.find("\n0,2,0,-0.025,0.0125,0,0.75,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace periskin::pps
