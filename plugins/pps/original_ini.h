// Import and export of the original PPS software's learned-representation files
// (yarp Property .ini, e.g. taxels2D_learned_rightHandLeftForearm.ini).
//
// Layout, one group per skin part, keys in this order (the original loader relied on it):
//   [l_forearm]
//   modality  2D | 1D
//   size      <number of physical taxels>
//   nTaxels   <number of representative (PWE) taxels>
//   ext       (Dmin Dmax TTCmin TTCmax)   in 2D,  (Dmin Dmax) in 1D   [m, s]
//   binsNum   (nD nTTC)                    (nD 1) in 1D
//   Mapping   (<size> ints: physical id -> representative id, -1 = none)
//   <id>      (<nD*nTTC> positive counts, D-major) (<nD*nTTC> negative counts)
// The 2014 keys extX (Dmin Dmax) / extY (TTCmin TTCmax) are accepted too. '//' and '#'
// start comments. Counts are read back exactly.
// The file holds only ranges and counts; the smoothing parameters come from `base`
// (default: the original C++ of the modality the file declares). All groups must share
// one modality, range and bin count (a periskin model has one parameter set).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "plugins/pps/pps_model.h"

namespace periskin::pps {

/// Parses .ini text; `where` names the source in errors ("file:line: ...").
PpsModel model_from_original_ini(const std::string& text, const std::string& where,
                                 const std::optional<RepresentationParams>& base = std::nullopt);
PpsModel import_original_ini(const std::filesystem::path& path,
                             const std::optional<RepresentationParams>& base = std::nullopt);

std::string model_to_original_ini(const PpsModel& model);
/// Atomic write.
void export_original_ini(const PpsModel& model, const std::filesystem::path& path);

}  // namespace periskin::pps
