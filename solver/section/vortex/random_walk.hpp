#pragma once
// The random walk of the vortex method: a per-station generator whose normal deviates are made
// here (Box-Muller on the raw 64-bit output of std::mt19937_64, whose sequence the standard fixes),
// so that a run repeats bit for bit from its seed on any standard library.
#include <cstdint>
#include <random>

#include "solver/common/checkpoint.hpp"

namespace ssfsrvm::section::vortex {

class RandomWalk {
public:
  explicit RandomWalk(std::uint64_t seed) : gen_(seed) {}
  // Two independent standard normal deviates.
  void normal2(double& a, double& b);
  std::uint64_t draws() const { return draws_; }
  void save(CheckpointWriter& w) const { w.engine(gen_), w.u64(draws_); }
  void restore(CheckpointReader& r) { r.engine(gen_), draws_ = r.u64(); }

private:
  std::mt19937_64 gen_;
  std::uint64_t draws_ = 0;
};

}  // namespace ssfsrvm::section::vortex
