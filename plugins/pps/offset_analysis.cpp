#include "plugins/pps/offset_analysis.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace periskin::pps {

LineFit weighted_orthogonal_fit(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& w) {
  LineFit f;
  double W = 0, mx = 0, my = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    if (!(w[k] > 0)) continue;
    W += w[k];
    mx += w[k] * x[k];
    my += w[k] * y[k];
  }
  f.total_weight = W;
  if (!(W > 0)) return f;
  mx /= W;
  my /= W;
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (size_t k = 0; k < x.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const Eigen::Vector2d d(x[k] - mx, y[k] - my);
    C += w[k] * d * d.transpose();
  }
  C /= W;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  const Eigen::Vector2d u = es.eigenvectors().col(1);  // largest eigenvalue: line direction
  if (std::abs(u.x()) < 1e-9) return f;
  f.slope = u.y() / u.x();
  f.intercept = my - f.slope * mx;
  double r2 = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    if (!(w[k] > 0)) continue;
    const double r = y[k] - (f.intercept + f.slope * x[k]);
    r2 += w[k] * r * r;
  }
  f.rms_residual = std::sqrt(r2 / W);
  f.valid = true;
  return f;
}

TaxelOffset taxel_offset(const PpsModel& model, int part_index, int taxel_index,
                         const RegressionParams& rp) {
  const auto& p = model.params();
  const auto& part = model.parts().at(part_index);
  const auto& t = part.taxels.at(taxel_index);
  TaxelOffset out;
  out.part = part.name;
  out.taxel_id = t.id;
  if (p.modality != Modality::kDistanceTtc) return out;
  const double sx = rp.scaling == RegressionParams::Scaling::kBinWidth ? p.ttc_bin_width() : 1.0;
  const double sy = rp.scaling == RegressionParams::Scaling::kBinWidth ? p.d_bin_width() : 1.0;
  const uint64_t min_count = rp.min_count > 0 ? rp.min_count : p.min_count;
  std::vector<double> xs, ys, ws;
  auto add = [&](double ttc, double d, double f) {
    xs.push_back(ttc / sx);
    ys.push_back(d / sy);
    ws.push_back(f > 0 ? std::pow(f, rp.weight_exponent) : 0.0);
  };
  if (rp.source == RegressionParams::Source::kBinEstimates) {
    for (int i = 0; i < p.d_bins; ++i)
      for (int j = 0; j < p.ttc_bins; ++j) {
        const int b = i * p.ttc_bins + j;
        double f = t.histogram.estimate(b, min_count);
        if (rp.weight == RegressionParams::Weight::kPositiveCount && f > 0)
          f = static_cast<double>(t.histogram.positive(b));
        add(p.ttc_min_s + (j + 0.5) * p.ttc_bin_width(), p.d_min_m + (i + 0.5) * p.d_bin_width(), f);
      }
  } else {
    const int R = std::max(1, rp.field_grid_refine);
    for (int k = 0; k <= R * p.d_bins; ++k)
      for (int l = 0; l <= R * p.ttc_bins; ++l) {
        const double d = p.d_min_m + k * p.d_bin_width() / R;
        const double ttc = p.ttc_min_s + l * p.ttc_bin_width() / R;
        add(ttc, d, model.activation(part_index, taxel_index, d, ttc));
      }
    // The field has no counts: apply min_count through the bins the nodes lie in.
    if (min_count > 1) {
      for (size_t n = 0; n < xs.size(); ++n) {
        const auto b = t.histogram.bin_of(ys[n] * sy, xs[n] * sx, p);
        if (!b || t.histogram.positive(*b) + t.histogram.negative(*b) < min_count) ws[n] = 0.0;
      }
    }
  }
  const LineFit f = weighted_orthogonal_fit(xs, ys, ws);
  out.total_weight = f.total_weight;
  if (!f.valid) return out;
  out.valid = true;
  out.slope_m_per_s = f.slope * sy / sx;
  out.offset_m = f.intercept * sy;  // x = 0 is TTC = 0 in either scaling
  out.width_m = f.rms_residual * sy;
  return out;
}

std::vector<TaxelOffset> model_offsets(const PpsModel& model, const RegressionParams& rp) {
  std::vector<TaxelOffset> out;
  for (size_t i = 0; i < model.parts().size(); ++i)
    for (size_t k = 0; k < model.parts()[i].taxels.size(); ++k)
      out.push_back(taxel_offset(model, static_cast<int>(i), static_cast<int>(k), rp));
  return out;
}

PartOffsets summarize_offsets(const std::string& part, const std::vector<double>& v) {
  PartOffsets s;
  s.part = part;
  s.taxels = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean_m += x;
  s.mean_m /= v.size();
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean_m) * (x - s.mean_m);
    s.sd_m = std::sqrt(ss / (v.size() - 1));
  }
  return s;
}

std::vector<PartOffsets> part_offsets(const std::vector<TaxelOffset>& taxels) {
  std::vector<std::string> order;
  for (const auto& t : taxels)
    if (std::find(order.begin(), order.end(), t.part) == order.end()) order.push_back(t.part);
  std::vector<PartOffsets> out;
  for (const auto& name : order) {
    std::vector<double> v;
    for (const auto& t : taxels)
      if (t.part == name && t.valid) v.push_back(t.offset_m);
    out.push_back(summarize_offsets(name, v));
  }
  return out;
}

nlohmann::json offsets_to_json(const std::vector<TaxelOffset>& taxels,
                               const std::vector<PartOffsets>& parts) {
  nlohmann::json jt = nlohmann::json::object(), jp = nlohmann::json::object();
  for (const auto& t : taxels) {
    nlohmann::json e = {{"part", t.part}, {"id", t.taxel_id}, {"valid", t.valid}};
    if (t.valid) {
      e["regression_offset_m"] = t.offset_m;
      e["slope_m_per_s"] = t.slope_m_per_s;
      e["width_m"] = t.width_m;
    }
    e["total_weight"] = t.total_weight;
    jt[t.part + "/" + std::to_string(t.taxel_id)] = e;
  }
  for (const auto& p : parts)
    jp[p.part] = {{"taxels", p.taxels}, {"mean_offset_m", p.mean_m}, {"sd_offset_m", p.sd_m}};
  return {{"taxels", jt}, {"parts", jp}};
}

}  // namespace periskin::pps
