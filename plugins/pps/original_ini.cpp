#include "plugins/pps/original_ini.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"

namespace periskin::pps {
namespace {

// One value token of a line: a word or a parenthesised list of words.
struct Token {
  bool is_list = false;
  std::string word;
  std::vector<std::string> items;
};

std::vector<Token> tokenize(const std::string& line, const std::string& loc) {
  std::vector<Token> out;
  size_t i = 0;
  const size_t n = line.size();
  while (i < n) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    if (line[i] == '(') {
      Token t;
      t.is_list = true;
      ++i;
      std::string cur;
      bool closed = false;
      for (; i < n; ++i) {
        const char c = line[i];
        if (c == ')') {
          closed = true;
          ++i;
          break;
        }
        if (c == '(') throw core::InputError(loc + "nested lists are not expected");
        if (std::isspace(static_cast<unsigned char>(c))) {
          if (!cur.empty()) t.items.push_back(cur), cur.clear();
        } else {
          cur += c;
        }
      }
      if (!cur.empty()) t.items.push_back(cur);
      if (!closed) throw core::InputError(loc + "unterminated '(' list (truncated file?)");
      out.push_back(std::move(t));
      continue;
    }
    if (line[i] == ')') throw core::InputError(loc + "unexpected ')'");
    Token t;
    while (i < n && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != '(' &&
           line[i] != ')')
      t.word += line[i++];
    out.push_back(std::move(t));
  }
  return out;
}

bool parse_int(const std::string& s, long long& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size();
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

std::vector<double> doubles(const Token& t, const std::string& loc, const std::string& key) {
  if (!t.is_list) throw core::InputError(loc + key + ": expected a '(...)' list of numbers");
  std::vector<double> v;
  for (const auto& s : t.items) {
    double x;
    if (!parse_double(s, x))
      throw core::InputError(loc + key + ": expected a finite number, found '" + s + "'");
    v.push_back(x);
  }
  return v;
}

std::vector<long long> ints(const Token& t, const std::string& loc, const std::string& key) {
  if (!t.is_list) throw core::InputError(loc + key + ": expected a '(...)' list of integers");
  std::vector<long long> v;
  for (const auto& s : t.items) {
    long long x;
    if (!parse_int(s, x))
      throw core::InputError(loc + key + ": expected an integer, found '" + s + "'");
    v.push_back(x);
  }
  return v;
}

struct Group {
  std::string name;
  int line = 0;
  std::string modality;
  long long size = -1, n_taxels = -1;
  std::vector<double> ext, ext_x, ext_y;
  std::vector<long long> bins, mapping;
  struct Taxel {
    int id;
    int line;
    std::vector<long long> pos, neg;
  };
  std::vector<Taxel> taxels;
};

std::string fmt_double(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

PpsModel model_from_original_ini(const std::string& text, const std::string& where,
                                 const std::optional<RepresentationParams>& base) {
  std::vector<Group> groups;
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const std::string loc = core::location_prefix(where, ln);
    for (const char* c : {"//", "#"}) {
      const auto p = line.find(c);
      if (p != std::string::npos) line.erase(p);
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t s = line.find_first_not_of(" \t");
    if (s == std::string::npos) continue;
    if (line[s] == '[') {
      const auto e = line.find(']', s);
      if (e == std::string::npos) throw core::InputError(loc + "unterminated group name '['");
      Group g;
      g.name = line.substr(s + 1, e - s - 1);
      g.line = ln;
      if (g.name.empty()) throw core::InputError(loc + "empty group name");
      groups.push_back(std::move(g));
      continue;
    }
    if (groups.empty()) throw core::InputError(loc + "expected a [part] group before any key");
    Group& g = groups.back();
    auto toks = tokenize(line, loc);
    if (toks.empty() || toks[0].is_list) throw core::InputError(loc + "expected a key");
    const std::string key = toks[0].word;
    auto need = [&](size_t n) {
      if (toks.size() != n)
        throw core::InputError(loc + key + ": expected " + std::to_string(n - 1) + " value(s), found " +
                               std::to_string(toks.size() - 1));
    };
    long long id = 0;
    if (parse_int(key, id)) {
      need(3);
      if (id < 0) throw core::InputError(loc + "taxel id must be non-negative");
      auto pos = ints(toks[1], loc, "taxel " + key + " positives");
      auto neg = ints(toks[2], loc, "taxel " + key + " negatives");
      for (auto* v : {&pos, &neg})
        for (long long c : *v)
          if (c < 0) throw core::InputError(loc + "taxel " + key + ": negative count");
      g.taxels.push_back({static_cast<int>(id), ln, std::move(pos), std::move(neg)});
    } else if (key == "modality") {
      need(2);
      g.modality = toks[1].word;
      if (g.modality != "1D" && g.modality != "2D")
        throw core::InputError(loc + "modality: expected 1D or 2D, found '" + g.modality + "'");
    } else if (key == "size" || key == "nTaxels") {
      need(2);
      long long v;
      if (toks[1].is_list || !parse_int(toks[1].word, v) || v < 0)
        throw core::InputError(loc + key + ": expected a non-negative integer");
      (key == "size" ? g.size : g.n_taxels) = v;
    } else if (key == "ext") {
      need(2);
      g.ext = doubles(toks[1], loc, key);
    } else if (key == "extX") {
      need(2);
      g.ext_x = doubles(toks[1], loc, key);
    } else if (key == "extY") {
      need(2);
      g.ext_y = doubles(toks[1], loc, key);
    } else if (key == "binsNum") {
      need(2);
      g.bins = ints(toks[1], loc, key);
    } else if (key == "Mapping") {
      need(2);
      g.mapping = ints(toks[1], loc, key);
    } else {
      throw core::InputError(loc + "unknown key '" + key + "'");
    }
  }
  if (groups.empty()) throw core::InputError(where + ": no [part] group found (empty file?)");

  std::optional<RepresentationParams> params;
  std::string first_group;
  for (const Group& g : groups) {
    const std::string loc = core::location_prefix(where, g.line) + "[" + g.name + "]: ";
    if (g.modality.empty()) throw core::InputError(loc + "missing 'modality'");
    const bool two_d = g.modality == "2D";
    RepresentationParams p = base ? *base
                                  : (two_d ? RepresentationParams::original_head_2d()
                                           : [] {
                                               auto q = RepresentationParams::distance_only();
                                               q.kernel_placement = KernelPlacement::kBinStart;
                                               q.normalization = Normalization::kGridMax;
                                               q.normalizer_grid_refine = 2;
                                               return q;
                                             }());
    p.modality = two_d ? Modality::kDistanceTtc : Modality::kDistanceOnly;
    std::vector<double> ext = g.ext;
    if (ext.empty() && !g.ext_x.empty()) {
      ext = g.ext_x;
      ext.insert(ext.end(), g.ext_y.begin(), g.ext_y.end());
    }
    if (ext.size() != (two_d ? 4u : 2u) && !(two_d == false && ext.size() == 4u))
      throw core::InputError(loc + "ext: expected " + std::string(two_d ? "4" : "2") +
                             " numbers, found " + std::to_string(ext.size()));
    if (g.bins.size() != 2)
      throw core::InputError(loc + "binsNum: expected (nD nTTC), found " +
                             std::to_string(g.bins.size()) + " numbers");
    p.d_min_m = ext[0];
    p.d_max_m = ext[1];
    p.d_bins = static_cast<int>(g.bins[0]);
    if (two_d) {
      p.ttc_min_s = ext[2];
      p.ttc_max_s = ext[3];
      p.ttc_bins = static_cast<int>(g.bins[1]);
    } else {
      if (g.bins[1] != 1) throw core::InputError(loc + "binsNum: a 1D model has nTTC = 1");
      p.ttc_bins = 1;
    }
    p.validate(loc + "ranges");
    if (!params) {
      params = p;
      first_group = g.name;
    } else if (*params != p) {
      throw core::InputError(loc + "modality, ext or binsNum differ from group [" + first_group +
                             "]; a periskin model has one parameter set");
    }
    if (g.size >= 0 && !g.mapping.empty() && static_cast<long long>(g.mapping.size()) != g.size)
      throw core::InputError(loc + "Mapping: expected " + std::to_string(g.size) +
                             " entries (size), found " + std::to_string(g.mapping.size()));
    if (g.n_taxels >= 0 && static_cast<long long>(g.taxels.size()) != g.n_taxels)
      throw core::InputError(loc + "expected " + std::to_string(g.n_taxels) +
                             " taxel lines (nTaxels), found " + std::to_string(g.taxels.size()) +
                             " (truncated file?)");
    const size_t nb = static_cast<size_t>(p.num_bins());
    for (const auto& t : g.taxels) {
      if (t.pos.size() != nb || t.neg.size() != nb)
        throw core::InputError(core::location_prefix(where, t.line) + "taxel " +
                               std::to_string(t.id) + ": expected " + std::to_string(nb) +
                               " positive and " + std::to_string(nb) + " negative counts, found " +
                               std::to_string(t.pos.size()) + " and " + std::to_string(t.neg.size()));
    }
  }

  PpsModel model(*params);
  for (const Group& g : groups) {
    std::vector<int> ids;
    for (const auto& t : g.taxels) ids.push_back(t.id);
    std::vector<int> mapping;
    for (long long m : g.mapping) {
      if (m < -1)
        throw core::InputError(core::location_prefix(where, g.line) + "[" + g.name +
                               "]: Mapping: entries must be >= -1");
      mapping.push_back(static_cast<int>(m));
    }
    PartModel* part;
    try {
      part = &model.add_part(g.name, ids, std::move(mapping));
    } catch (const core::InputError& e) {
      throw core::InputError(core::location_prefix(where, g.line) + e.what());
    }
    for (size_t k = 0; k < g.taxels.size(); ++k) {
      std::vector<uint64_t> pos(g.taxels[k].pos.begin(), g.taxels[k].pos.end());
      std::vector<uint64_t> neg(g.taxels[k].neg.begin(), g.taxels[k].neg.end());
      part->taxels[k].histogram.set_counts(std::move(pos), std::move(neg));
    }
  }
  return model;
}

PpsModel import_original_ini(const std::filesystem::path& path,
                             const std::optional<RepresentationParams>& base) {
  return model_from_original_ini(core::read_file(path), path.string(), base);
}

std::string model_to_original_ini(const PpsModel& model) {
  const auto& p = model.params();
  const bool two_d = p.modality == Modality::kDistanceTtc;
  std::ostringstream o;
  for (const auto& part : model.parts()) {
    o << "[" << part.name << "]\n";
    o << "modality\t" << (two_d ? "2D" : "1D") << "\n";
    o << "size    \t" << part.taxel_to_repr.size() << "\n";
    o << "nTaxels \t" << part.taxels.size() << "\n";
    o << "ext     \t(" << fmt_double(p.d_min_m) << " " << fmt_double(p.d_max_m);
    if (two_d) o << " " << fmt_double(p.ttc_min_s) << " " << fmt_double(p.ttc_max_s);
    o << ")\n";
    o << "binsNum \t(" << p.d_bins << "\t" << p.effective_ttc_bins() << ")\n";
    o << "Mapping (";
    for (size_t i = 0; i < part.taxel_to_repr.size(); ++i) o << (i ? " " : "") << part.taxel_to_repr[i];
    o << ")\n";
    for (const auto& t : part.taxels) {
      o << t.id << "\t(";
      for (int b = 0; b < t.histogram.size(); ++b) o << (b ? " " : "") << t.histogram.positive(b);
      o << ")\t(";
      for (int b = 0; b < t.histogram.size(); ++b) o << (b ? " " : "") << t.histogram.negative(b);
      o << ")\n";
    }
  }
  return o.str();
}

void export_original_ini(const PpsModel& model, const std::filesystem::path& path) {
  core::write_file_atomic(path, model_to_original_ini(model));
}

}  // namespace periskin::pps
