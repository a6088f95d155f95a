// Seeded random-number streams.
//
// Every consumer of randomness (a stimulus plugin, sensor noise, ...) draws from its own
// named stream derived from the world seed: RngStream(seed, "stimulus/looming"). Adding a
// plugin therefore never changes the numbers another plugin sees, and the same world and
// seed give identical results on every machine (the generator and the distributions are
// implemented here, not taken from the standard library, whose distributions are
// implementation-defined).
#pragma once

#include <cstdint>
#include <string_view>

namespace periskin::core {

/// splitmix64 finaliser: a good 64-bit mix, used to derive stream seeds.
uint64_t mix64(uint64_t x);

/// FNV-1a hash of a name, mixed: stable across platforms and runs.
uint64_t hash_name(std::string_view name);

/// xoshiro256** generator with portable uniform and normal draws.
class RngStream {
 public:
  RngStream(uint64_t world_seed, std::string_view stream_name);
  explicit RngStream(uint64_t seed);

  uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Normal(mean, sd) by the Box-Muller transform (both values are used in turn).
  double normal(double mean = 0.0, double sd = 1.0);
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  uint64_t below(uint64_t n);

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace periskin::core
