#include "plugins/pps/pps_model.h"

#include <set>

#include "engine/core/error.h"

namespace periskin::pps {

int PartModel::index_of(int id) const {
  for (size_t i = 0; i < taxels.size(); ++i)
    if (taxels[i].id == id) return static_cast<int>(i);
  return -1;
}

int PartModel::representative_of(int physical_id) const {
  if (taxel_to_repr.empty()) return index_of(physical_id) >= 0 ? physical_id : -1;
  if (physical_id < 0 || physical_id >= static_cast<int>(taxel_to_repr.size())) return -1;
  return taxel_to_repr[physical_id];
}

PpsModel::PpsModel(const RepresentationParams& params) : params_(params) {
  params_.validate();
  if (params_.modality == Modality::kDistanceOnly) params_.ttc_bins = 1;
  tables_ = std::make_shared<const SmoothingTables>(params_);
}

PpsModel::PpsModel(const PpsModel& o) : params_(o.params_), tables_(o.tables_), parts_(o.parts_) {}

PpsModel& PpsModel::operator=(const PpsModel& o) {
  params_ = o.params_;
  tables_ = o.tables_;
  parts_ = o.parts_;
  return *this;
}

PartModel& PpsModel::add_part(const std::string& name, const std::vector<int>& ids,
                              std::vector<int> taxel_to_repr) {
  if (part_index(name) >= 0) throw core::InputError("pps model: duplicate skin part '" + name + "'");
  std::set<int> seen;
  PartModel part;
  part.name = name;
  part.taxel_to_repr = std::move(taxel_to_repr);
  for (int id : ids) {
    if (!seen.insert(id).second)
      throw core::InputError("pps model: part '" + name + "': duplicate taxel id " +
                             std::to_string(id));
    TaxelRepresentation t;
    t.id = id;
    t.histogram = TaxelHistogram(params_);
    part.taxels.push_back(std::move(t));
  }
  parts_.push_back(std::move(part));
  return parts_.back();
}

int PpsModel::part_index(const std::string& name) const {
  for (size_t i = 0; i < parts_.size(); ++i)
    if (parts_[i].name == name) return static_cast<int>(i);
  return -1;
}

PartModel& PpsModel::part(const std::string& name) {
  const int i = part_index(name);
  if (i < 0) throw core::InputError("pps model: no skin part '" + name + "'");
  return parts_[i];
}

const PartModel& PpsModel::part(const std::string& name) const {
  return const_cast<PpsModel*>(this)->part(name);
}

void PpsModel::update_caches() const {
  for (const auto& p : parts_)
    for (const auto& t : p.taxels) t.cache.update(t.histogram, *tables_);
}

void PpsModel::reset_counts() {
  for (auto& p : parts_)
    for (auto& t : p.taxels) t.histogram.clear();
}

}  // namespace periskin::pps
