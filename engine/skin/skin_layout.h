// SkinLayout: the taxels of one skin part, read from an iCub skin position file.
//
// Senses: nothing by itself; it is the geometry the proximity and touch sensors use.
// Frame: every position p_PT and normal n_P is in the skin part frame P, the frame the
//   position file is written in (e.g. iKin's l_forearm_dh_frame). Where P sits on the
//   robot or object is the attachment's business (skin_attachment.h).
// File format (robotology icub-main app/skinGui/conf/positions, one file per skin part):
//     name             l_forearm            skin part name (required)
//     frameName        l_forearm_dh_frame   optional: the frame of the numbers
//     spatial_sampling taxel                optional: taxel | triangle
//     taxel2Repr       ( 3 3 3 ... -1 ... ) optional: representative id per taxel id,
//                                           -1 = none, -2 = thermal pad; shorter
//                                           than the channels: the rest are -1
//     [calibration]
//     x y z nx ny nz                         one line per channel (taxel id = line index
//                                           from 0), metres, unit outward normal; an
//                                           all-zero line is a channel without a taxel.
//   '#' or "//" start a comment; blank lines are skipped.
// Validation (core::InputError "file:line: expected ..., got ..."): exactly 6 finite numbers
//   per calibration line; a real taxel's normal has unit length within normal_tolerance
//   (or, with normalize_normals, any non-zero length, rescaled); representative ids lie in
//   [0, channels) (they may name a channel without a position: iCub fingertips); the frame name is known (if a check is given).
// Output layout: channels() ids 0..N-1 (N = calibration lines); taxels() lists the real
//   taxels in ascending id; representatives group taxel ids by their taxel2Repr entry.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/frames.h"

namespace periskin::skin {

/// One real taxel of a skin part.
struct Taxel {
  int id = -1;                    ///< channel index in the skin port vector (file line)
  Vec3 p_PT = Vec3::Zero();       ///< position in the part frame P (m)
  Vec3 n_P = Vec3::UnitZ();       ///< unit outward normal in P
  int representative = -1;        ///< taxel2Repr entry: id of its representative, -1 none
  bool thermal = false;           ///< a thermal (temperature-compensation) pad, not a sensor
};

struct LayoutOptions {
  /// |n| must lie in [1 - tol, 1 + tol] for a real taxel (files carry 3-4 decimals).
  double normal_tolerance = 0.01;
  /// Accept any non-zero normal and rescale it (the V1 "mesh" files have |n| 0.5..1).
  bool normalize_normals = false;
  /// Channel offsets within 12-channel triangle modules that are thermal pads (iCub:
  /// {6, 10}); entries -2 in taxel2Repr are thermal pads too.
  std::vector<int> thermal_module_offsets;
  /// Further thermal-pad channel ids (iCub palm: 107, 119, 131, 139).
  std::vector<int> thermal_ids;
  /// Known frame names; when set, a frameName (or the expected frame) must satisfy it.
  std::function<bool(const std::string&)> frame_exists;
};

class SkinLayout {
 public:
  SkinLayout() = default;
  SkinLayout(std::string name, std::string frame_name, int channels, std::vector<Taxel> taxels);

  const std::string& name() const { return name_; }
  /// The file's frameName, "" when absent.
  const std::string& frame_name() const { return frame_name_; }
  const std::string& spatial_sampling() const { return spatial_sampling_; }
  const std::string& source() const { return source_; }
  /// Number of channels (calibration lines) = length of the pressure vector.
  int channels() const { return channels_; }
  /// Real taxels, ascending id (thermal pads included, flagged).
  const std::vector<Taxel>& taxels() const { return taxels_; }
  /// Index into taxels() of channel `id`, or -1 for a channel without a taxel.
  int index_of(int id) const;
  /// Real taxels that are not thermal pads (the sensing ones).
  int num_sensing() const;
  /// representative id -> the taxel ids it represents (those whose taxel2Repr is it).
  const std::map<int, std::vector<int>>& representatives() const { return representatives_; }
  /// Normals rescaled by normalize_normals.
  int normals_rescaled() const { return normals_rescaled_; }

 private:
  friend SkinLayout parse_skin_layout(const std::string&, const std::string&, const LayoutOptions&);
  std::string name_;
  std::string frame_name_;
  std::string spatial_sampling_ = "taxel";
  std::string source_;
  int channels_ = 0;
  std::vector<Taxel> taxels_;
  std::vector<int> index_;  ///< channel -> taxels_ index or -1
  std::map<int, std::vector<int>> representatives_;
  int normals_rescaled_ = 0;
  void build_index();
};

/// Parses the text of a position file; `file` names it in messages.
SkinLayout parse_skin_layout(const std::string& text, const std::string& file,
                             const LayoutOptions& options = {});
/// Reads and parses a position file (InputError when missing or malformed).
SkinLayout load_skin_layout(const std::filesystem::path& file, const LayoutOptions& options = {});

}  // namespace periskin::skin
