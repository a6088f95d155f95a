#include "plugins/pps/model_file.h"

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "plugins/pps/json_fields.h"
#include "plugins/pps/original_ini.h"

namespace periskin::pps {

nlohmann::json model_to_json(const PpsModel& model, const nlohmann::json& meta) {
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& part : model.parts()) {
    nlohmann::json taxels = nlohmann::json::array();
    for (const auto& t : part.taxels) {
      taxels.push_back({{"id", t.id},
                        {"positive", t.histogram.positives()},
                        {"negative", t.histogram.negatives()}});
    }
    nlohmann::json jp = {{"name", part.name}};
    if (!part.taxel_to_repr.empty()) jp["taxel_to_repr"] = part.taxel_to_repr;
    jp["taxels"] = std::move(taxels);
    parts.push_back(std::move(jp));
  }
  nlohmann::json j = {{"format", kModelFormat},
                      {"version", kModelVersion},
                      {"params", to_json(model.params())},
                      {"parts", std::move(parts)}};
  if (!meta.is_null()) j["meta"] = meta;
  return j;
}

namespace {

std::vector<uint64_t> read_counts(const nlohmann::json& a, size_t n, const std::string& where) {
  if (!a.is_array())
    throw core::InputError(where + ": expected an array of " + std::to_string(n) + " counts");
  if (a.size() != n)
    throw core::InputError(where + ": expected " + std::to_string(n) + " counts, found " +
                           std::to_string(a.size()));
  std::vector<uint64_t> out(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& v = a[i];
    if (v.is_number_unsigned()) out[i] = v.get<uint64_t>();
    else if (v.is_number_integer() && v.get<int64_t>() >= 0) out[i] = v.get<uint64_t>();
    else
      throw core::InputError(where + "[" + std::to_string(i) +
                             "]: expected a non-negative integer count, found " + v.dump());
  }
  return out;
}

}  // namespace

PpsModel model_from_json(const nlohmann::json& j, const std::string& where) {
  detail::JsonFields top(j, where);
  std::string format;
  top.require("format", format);
  if (format != kModelFormat)
    throw core::InputError(where + ": field 'format': expected \"" + std::string(kModelFormat) +
                           "\", found \"" + format + "\"");
  int version = 0;
  top.require("version", version);
  if (version != kModelVersion)
    throw core::InputError(where + ": unsupported model version " + std::to_string(version) +
                           " (this periskin reads version " + std::to_string(kModelVersion) + ")");
  const RepresentationParams params =
      representation_params_from_json(top.raw("params"), where + ": params");
  PpsModel model(params);
  const auto& parts = top.raw("parts");
  if (!parts.is_array()) top.fail("parts", "an array", parts);
  for (size_t pi = 0; pi < parts.size(); ++pi) {
    const std::string pw = where + ": parts[" + std::to_string(pi) + "]";
    detail::JsonFields fp(parts[pi], pw);
    std::string name;
    fp.require("name", name);
    std::vector<int> mapping;
    if (fp.has("taxel_to_repr")) {
      const auto& m = fp.raw("taxel_to_repr");
      if (!m.is_array()) fp.fail("taxel_to_repr", "an array of integers", m);
      for (const auto& v : m) {
        if (!v.is_number_integer() || v.get<int64_t>() < -1)
          fp.fail("taxel_to_repr", "integers >= -1", v);
        mapping.push_back(v.get<int>());
      }
    }
    const auto& taxels = fp.raw("taxels");
    if (!taxels.is_array()) fp.fail("taxels", "an array", taxels);
    std::vector<int> ids;
    std::vector<std::pair<std::vector<uint64_t>, std::vector<uint64_t>>> counts;
    for (size_t ti = 0; ti < taxels.size(); ++ti) {
      const std::string tw = pw + ": taxels[" + std::to_string(ti) + "]";
      detail::JsonFields ft(taxels[ti], tw);
      int id = -1;
      ft.require("id", id);
      if (id < 0) throw core::InputError(tw + ": field 'id': expected a non-negative integer");
      ids.push_back(id);
      const size_t n = static_cast<size_t>(params.num_bins());
      counts.emplace_back(read_counts(ft.raw("positive"), n, tw + ": positive"),
                          read_counts(ft.raw("negative"), n, tw + ": negative"));
      ft.finish();
    }
    fp.finish();
    PartModel* part = nullptr;
    try {
      part = &model.add_part(name, ids, std::move(mapping));
    } catch (const core::InputError& e) {
      throw core::InputError(pw + ": " + e.what());
    }
    for (size_t k = 0; k < ids.size(); ++k)
      part->taxels[k].histogram.set_counts(std::move(counts[k].first), std::move(counts[k].second));
  }
  if (top.has("meta")) top.raw("meta");
  top.finish();
  return model;
}

nlohmann::json parse_json_text(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte offset -> line and column.
    const size_t at = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, col = 1;
    for (size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string msg = e.what();
    const auto pos = msg.find("parse error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw core::InputError(core::location_prefix(where, line, col) + "malformed or truncated JSON (" +
                           msg + ")");
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(where + ": invalid JSON (" + e.what() + ")");
  }
}

void save_model(const PpsModel& model, const std::filesystem::path& path,
                const nlohmann::json& meta) {
  core::write_file_atomic(path, model_to_json(model, meta).dump(1) + "\n");
}

PpsModel load_model(const std::filesystem::path& path) {
  const std::string text = core::read_file(path);
  return model_from_json(parse_json_text(text, path.string()), path.string());
}

PpsModel load_model_any(const std::filesystem::path& path) {
  if (path.extension() == ".ini") return import_original_ini(path);
  return load_model(path);
}

}  // namespace periskin::pps
