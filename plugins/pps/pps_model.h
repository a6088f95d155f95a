// The learned peripersonal-space model of a robot: skin parts, each with its representative
// ("virtual") taxels, each holding a TaxelHistogram and its cached smoothed field.
//
// Layout: PpsModel -> parts (name, taxel_to_repr mapping, representatives in id order);
// every part shares the model's RepresentationParams and SmoothingTables.
// taxel_to_repr[physical id] = representative id, or -1 for none (the iCub skin files'
// taxel2Repr / the .ini "Mapping"); it may be empty when ids are already representatives.
// Activation queries update the cache lazily (a query after learning rebuilds that taxel's
// field once), so a PpsModel is not safe to query from several threads at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plugins/pps/parzen_field.h"
#include "plugins/pps/representation_params.h"
#include "plugins/pps/taxel_histogram.h"

namespace periskin::pps {

struct TaxelRepresentation {
  int id = -1;
  TaxelHistogram histogram;
  mutable ParzenCache cache;
};

struct PartModel {
  std::string name;
  std::vector<int> taxel_to_repr;
  std::vector<TaxelRepresentation> taxels;

  /// Index into `taxels` of representative `id`, or -1.
  int index_of(int id) const;
  /// Representative of physical taxel `physical_id` via taxel_to_repr (identity if the
  /// mapping is empty and `physical_id` is a representative); -1 if none.
  int representative_of(int physical_id) const;
};

class PpsModel {
 public:
  explicit PpsModel(const RepresentationParams& params = {});
  PpsModel(const PpsModel& other);
  PpsModel& operator=(const PpsModel& other);
  PpsModel(PpsModel&&) noexcept = default;
  PpsModel& operator=(PpsModel&&) noexcept = default;

  const RepresentationParams& params() const { return params_; }
  const SmoothingTables& tables() const { return *tables_; }

  /// Adds a part with the given representative ids (empty histograms). Throws
  /// core::InputError on a duplicate part name or representative id.
  PartModel& add_part(const std::string& name, const std::vector<int>& representative_ids,
                      std::vector<int> taxel_to_repr = {});
  std::vector<PartModel>& parts() { return parts_; }
  const std::vector<PartModel>& parts() const { return parts_; }
  /// Index of part `name`, or -1.
  int part_index(const std::string& name) const;
  PartModel& part(const std::string& name);
  const PartModel& part(const std::string& name) const;

  /// Activation in [0, 1] of taxel `taxel_index` of part `part_index` at (d, ttc).
  double activation(int part_index, int taxel_index, double d, double ttc) const {
    const TaxelRepresentation& t = parts_[part_index].taxels[taxel_index];
    t.cache.update(t.histogram, *tables_);
    return t.cache.activation(d, ttc, *tables_);
  }
  /// Rebuilds every stale cache now (e.g. once after loading, outside the control loop).
  void update_caches() const;
  /// Clears every count (the model "forgets"); parts and mappings stay.
  void reset_counts();

 private:
  RepresentationParams params_;
  std::shared_ptr<const SmoothingTables> tables_;
  std::vector<PartModel> parts_;
};

}  // namespace periskin::pps
