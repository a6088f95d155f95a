// Topic pps/<part>/learning_events (publisher: the PPS learner plugin): what one contact on a
// skin part taught (the paper's learning rule: the touched representatives got their
// buffered stimulus samples as positive examples, the others of the part as negatives).
//
//   t                 s   sim time of the contact onset that trained
//   touched_taxels        physical taxel ids of the qualifying contact(s)
//   positive_taxels       representative ids that received positives
//   negative_taxels       representative ids that received negatives
//   positive_samples      samples counted into the histograms as positives (inside the ranges)
//   negative_samples      likewise negatives
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace periskin::msgs {

struct PpsLearningEvent {
  static constexpr const char* kType = "periskin.msgs.PpsLearningEvent";
  std::string part;
  double t = 0.0;
  std::vector<int> touched_taxels;
  std::vector<int> positive_taxels;
  std::vector<int> negative_taxels;
  uint64_t positive_samples = 0;
  uint64_t negative_samples = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PpsLearningEvent, part, t, touched_taxels, positive_taxels,
                                   negative_taxels, positive_samples, negative_samples)

}  // namespace periskin::msgs
