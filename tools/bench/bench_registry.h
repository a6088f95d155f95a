// Benchmarks behind `periskin bench NAME [--json]`.
//
// A benchmark is a function returning one JSON object of figures: medians of repeated
// measurements, and for every figure that has one, the baseline measured in the same run
// and the ratio. Register one per file in tools/bench/ with
//   PERISKIN_BENCH("name", "what it measures", function);
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace periskin::bench {

struct BenchOptions {
  double scale = 1.0;  ///< < 1 for quick runs (CI smoke test), > 1 for steadier figures
};

using BenchFn = std::function<nlohmann::json(const BenchOptions&)>;

struct BenchInfo {
  std::string name;
  std::string description;
  BenchFn fn;
};

std::vector<BenchInfo>& bench_registry();

struct BenchRegistrar {
  BenchRegistrar(std::string name, std::string description, BenchFn fn) {
    bench_registry().push_back({std::move(name), std::move(description), std::move(fn)});
  }
};

/// Median, min and max of `repeats` timings of fn() in seconds.
struct Timing {
  double median_s = 0.0;
  double min_s = 0.0;
  double max_s = 0.0;
};

inline Timing time_repeated(int repeats, const std::function<void()>& fn) {
  std::vector<double> t;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto a = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front(), t.back()};
}

}  // namespace periskin::bench

#define PERISKIN_BENCH_CAT_(a, b) a##b
#define PERISKIN_BENCH_CAT(a, b) PERISKIN_BENCH_CAT_(a, b)
#define PERISKIN_BENCH(name, description, fn)                                      \
  static const ::periskin::bench::BenchRegistrar PERISKIN_BENCH_CAT(periskin_bench_, \
                                                                    __LINE__)(name, description, fn)
