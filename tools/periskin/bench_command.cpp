// periskin bench NAME [--json] [--scale S] | --list
#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "tools/bench/bench_registry.h"
#include "tools/periskin/command.h"

namespace periskin::bench {
std::vector<BenchInfo>& bench_registry() {
  static std::vector<BenchInfo> benches;
  return benches;
}
}  // namespace periskin::bench

namespace periskin::cli {
namespace {

struct BenchArgs {
  std::string name;
  bool json = false;
  bool list = false;
  double scale = 1.0;
};

void print_human(const nlohmann::json& j, const std::string& indent) {
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) {
      std::cout << indent << k << ":\n";
      print_human(v, indent + "  ");
    } else {
      std::cout << indent << k << ": " << v.dump() << "\n";
    }
  }
}

int run_bench(const BenchArgs& a) {
  auto& all = bench::bench_registry();
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.name < y.name; });
  if (a.list || a.name.empty()) {
    for (const auto& b : all) std::cout << b.name << "\t" << b.description << "\n";
    return a.list ? 0 : 2;
  }
  for (const auto& b : all) {
    if (b.name != a.name) continue;
    nlohmann::json j = b.fn(bench::BenchOptions{a.scale});
    j["benchmark"] = b.name;
    if (a.json) {
      std::cout << j.dump(2) << "\n";
    } else {
      print_human(j, "");
    }
    return 0;
  }
  std::string names;
  for (const auto& b : all) names += (names.empty() ? "" : ", ") + b.name;
  throw core::InputError("unknown benchmark '" + a.name + "' (available: " + names + ")");
}

CommandAction setup(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  app.add_option("name", a->name, "benchmark to run (see --list)");
  app.add_flag("--json", a->json, "print one JSON object of figures");
  app.add_flag("--list", a->list, "list the benchmarks");
  app.add_option("--scale", a->scale, "work multiplier (e.g. 0.05 for a quick smoke run)")
      ->check(CLI::Range(0.001, 100.0));
  return [a] { return run_bench(*a); };
}

PERISKIN_CLI_COMMAND("bench", "run a benchmark: figures with same-run baselines and ratios", setup);

}  // namespace
}  // namespace periskin::cli
