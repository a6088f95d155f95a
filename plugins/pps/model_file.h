// The periskin PPS model file: versioned JSON, saved atomically, loaded strictly.
//
// Layout (format "periskin-pps-model", version 1):
//   {
//     "format": "periskin-pps-model",
//     "version": 1,
//     "params": { RepresentationParams: modality, d_min_m, ... (see representation_params.h) },
//     "parts": [
//       { "name": "l_forearm",
//         "taxel_to_repr": [3, 3, -1, ...],          // optional, physical id -> repr id
//         "taxels": [ { "id": 3,
//                       "positive": [32 counts, D-major: d_bin * ttc_bins + ttc_bin],
//                       "negative": [32 counts] }, ... ] }, ... ],
//     "meta": { free-form, optional (e.g. how the model was learned) }
//   }
// Counts are non-negative integers. Load rejects: malformed or truncated JSON (with line
// and column), a wrong format or version, unknown fields, non-finite or invalid
// parameters, wrong count-array lengths, negative or non-integer counts.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "plugins/pps/pps_model.h"

namespace periskin::pps {

inline constexpr const char* kModelFormat = "periskin-pps-model";
inline constexpr int kModelVersion = 1;

nlohmann::json model_to_json(const PpsModel& model, const nlohmann::json& meta = nullptr);
/// `where` names the source in error messages (a file path).
PpsModel model_from_json(const nlohmann::json& j, const std::string& where);

/// Atomic write (temp file + rename): on failure the previous file is intact.
void save_model(const PpsModel& model, const std::filesystem::path& path,
                const nlohmann::json& meta = nullptr);
PpsModel load_model(const std::filesystem::path& path);
/// load_model, or import_original_ini for a path ending in ".ini".
PpsModel load_model_any(const std::filesystem::path& path);
/// Parses JSON text, turning parse errors into core::InputError "file:line:col: ...".
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

}  // namespace periskin::pps
