#include "plugins/pps/events_csv.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"

namespace periskin::pps {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? "" : s.substr(a, b - a + 1);
  }
  return out;
}

const std::array<const char*, 9> kColumns = {"event", "t", "x", "y", "z", "vx", "vy", "vz", "touched"};

}  // namespace

std::vector<StimulusEvent> parse_events_csv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  std::array<int, 9> col{};
  col.fill(-1);
  size_t ncols = 0;
  bool have_header = false;
  std::vector<StimulusEvent> events;
  std::map<int64_t, bool> seen;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string loc = core::location_prefix(where, ln);
    const auto f = split(line);
    if (!have_header) {
      ncols = f.size();
      for (size_t i = 0; i < f.size(); ++i) {
        int k = -1;
        for (size_t c = 0; c < kColumns.size(); ++c)
          if (f[i] == kColumns[c]) k = static_cast<int>(c);
        if (k < 0)
          throw core::InputError(loc + "unknown column '" + f[i] +
                                 "' (expected event,t,x,y,z,vx,vy,vz,touched)");
        if (col[k] >= 0) throw core::InputError(loc + "duplicate column '" + f[i] + "'");
        col[k] = static_cast<int>(i);
      }
      std::string missing;
      for (size_t c = 0; c < kColumns.size(); ++c)
        if (col[c] < 0) missing += std::string(missing.empty() ? "" : ",") + kColumns[c];
      if (!missing.empty())
        throw core::InputError(loc + "missing column(s) " + missing +
                               " (expected header event,t,x,y,z,vx,vy,vz,touched)");
      have_header = true;
      continue;
    }
    if (f.size() != ncols)
      throw core::InputError(loc + "expected " + std::to_string(ncols) + " fields, found " +
                             std::to_string(f.size()));
    double v[9];
    for (size_t c = 0; c < kColumns.size(); ++c) {
      const std::string& s = f[col[c]];
      char* end = nullptr;
      errno = 0;
      v[c] = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size())
        throw core::InputError(loc + "column '" + kColumns[c] + "': expected a number, found '" + s + "'");
      if (!std::isfinite(v[c]))
        throw core::InputError(loc + "column '" + kColumns[c] + "': expected a finite number, found '" + s + "'");
    }
    if (v[0] != std::floor(v[0]) || std::abs(v[0]) > 9e15)
      throw core::InputError(loc + "column 'event': expected an integer id, found '" + f[col[0]] + "'");
    if (v[8] != 0.0 && v[8] != 1.0)
      throw core::InputError(loc + "column 'touched': expected 0 or 1, found '" + f[col[8]] + "'");
    const int64_t id = static_cast<int64_t>(v[0]);
    const bool touched = v[8] == 1.0;
    if (events.empty() || events.back().id != id) {
      if (seen.count(id))
        throw core::InputError(loc + "event " + std::to_string(id) +
                               " continues after another event (rows of an event must be contiguous)");
      seen[id] = true;
      StimulusEvent e;
      e.id = id;
      e.touched = touched;
      events.push_back(std::move(e));
    }
    StimulusEvent& e = events.back();
    if (e.touched != touched)
      throw core::InputError(loc + "column 'touched' changes within event " + std::to_string(id));
    if (!e.samples.empty() && v[1] < e.samples.back().t)
      throw core::InputError(loc + "time goes backwards within event " + std::to_string(id));
    e.samples.push_back({v[1], Vec3(v[2], v[3], v[4]), Vec3(v[5], v[6], v[7])});
  }
  if (!have_header) throw core::InputError(where + ": empty file (expected header event,t,x,y,z,vx,vy,vz,touched)");
  return events;
}

std::vector<StimulusEvent> read_events_csv(const std::filesystem::path& path) {
  return parse_events_csv(core::read_file(path), path.string());
}

std::string events_to_csv(const std::vector<StimulusEvent>& events) {
  std::ostringstream o;
  o.precision(17);  // round-trips doubles exactly
  o << "event,t,x,y,z,vx,vy,vz,touched\n";
  for (const auto& e : events)
    for (const auto& s : e.samples)
      o << e.id << ',' << s.t << ',' << s.p_TS.x() << ',' << s.p_TS.y() << ',' << s.p_TS.z() << ','
        << s.v_TS_T.x() << ',' << s.v_TS_T.y() << ',' << s.v_TS_T.z() << ',' << (e.touched ? 1 : 0)
        << '\n';
  return o.str();
}

PpsModel make_single_taxel_model(const RepresentationParams& params) {
  PpsModel m(params);
  m.add_part("taxel", {0});
  return m;
}

nlohmann::json to_json(const OfflineLearnStats& s) {
  return {{"events", s.events},
          {"positive_events", s.positive_events},
          {"negative_events", s.negative_events},
          {"untrained_events", s.untrained_events},
          {"samples", s.samples},
          {"samples_outside_rf", s.samples_outside_rf},
          {"positive_samples", s.positive_samples},
          {"negative_samples", s.negative_samples}};
}

OfflineLearnStats learn_events(PpsModel& model, const std::vector<StimulusEvent>& events,
                               const LearnerParams& learner_params, const GeometryParams& geometry,
                               int part_index, int taxel_index) {
  LearnerParams lp = learner_params;
  lp.learning_enabled = true;
  PpsLearner learner(model, lp);
  const int id = model.parts().at(part_index).taxels.at(taxel_index).id;
  OfflineLearnStats st;
  for (const auto& e : events) {
    ++st.events;
    if (e.samples.empty()) {
      ++st.untrained_events;
      continue;
    }
    learner.clear_buffers();
    for (const auto& s : e.samples) {
      ++st.samples;
      if (!learner.observe(part_index, taxel_index, s.t, s.p_TS, s.v_TS_T, geometry))
        ++st.samples_outside_rf;
    }
    const auto ev = learner.on_contact(part_index, e.samples.back().t,
                                       e.touched ? std::vector<int>{id} : std::vector<int>{});
    if (!ev) {
      ++st.untrained_events;
      continue;
    }
    (e.touched ? st.positive_events : st.negative_events)++;
    st.positive_samples += ev->positive_samples;
    st.negative_samples += ev->negative_samples;
  }
  return st;
}

std::string histograms_csv(const PpsModel& model) {
  const auto& p = model.params();
  const bool two_d = p.modality == Modality::kDistanceTtc;
  std::ostringstream o;
  o.precision(10);
  o << "taxel,d_bin,ttc_bin,d_lo,d_hi,ttc_lo,ttc_hi,positive,negative\n";
  const bool prefix = model.parts().size() > 1;
  for (const auto& part : model.parts()) {
    for (const auto& t : part.taxels) {
      for (int i = 0; i < t.histogram.d_bins(); ++i) {
        for (int j = 0; j < t.histogram.ttc_bins(); ++j) {
          const double dlo = p.d_min_m + i * p.d_bin_width();
          const double tlo = two_d ? p.ttc_min_s + j * p.ttc_bin_width() : p.ttc_min_s;
          const double thi = two_d ? tlo + p.ttc_bin_width() : p.ttc_max_s;
          if (prefix) o << part.name << '/';
          o << t.id << ',' << i << ',' << j << ',' << dlo << ',' << dlo + p.d_bin_width() << ',' << tlo
            << ',' << thi << ',' << t.histogram.positive(i, j) << ',' << t.histogram.negative(i, j) << '\n';
        }
      }
    }
  }
  return o.str();
}

}  // namespace periskin::pps
