#include "solver/section/vortex/population.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace ssfsrvm::section::vortex {

MergeStats mergeSameSign(std::vector<std::complex<double>>& z, std::vector<double>& gamma, double cell,
                         const std::function<bool(std::size_t)>& eligible,
                         std::vector<std::complex<double>>* extra) {
  using cplx = std::complex<double>;
  MergeStats st;
  st.before = z.size();
  struct Acc {
    double g = 0;
    cplx m = 0, e = 0;
  };
  std::unordered_map<std::uint64_t, std::size_t> index;  // (cell, sign) -> slot
  std::vector<Acc> acc;
  std::vector<cplx> kz, ke;
  std::vector<double> kg;
  for (std::size_t j = 0; j < z.size(); ++j) {
    if (gamma[j] == 0 || !eligible(j)) {
      kz.push_back(z[j]), kg.push_back(gamma[j]);
      if (extra) ke.push_back((*extra)[j]);
      continue;
    }
    const auto ix = static_cast<std::int64_t>(std::floor(z[j].real() / cell)) + (std::int64_t{1} << 20);
    const auto iy = static_cast<std::int64_t>(std::floor(z[j].imag() / cell)) + (std::int64_t{1} << 20);
    const std::uint64_t key =
        (static_cast<std::uint64_t>(ix) << 22 | static_cast<std::uint64_t>(iy)) << 1 | (gamma[j] > 0 ? 1u : 0u);
    auto [it, fresh] = index.try_emplace(key, acc.size());
    if (fresh) acc.push_back({});
    Acc& a = acc[it->second];
    a.g += gamma[j], a.m += gamma[j] * z[j];
    if (extra) a.e += gamma[j] * (*extra)[j];
  }
  st.kept = kz.size();
  for (const auto& a : acc) {
    kz.push_back(a.m / a.g), kg.push_back(a.g);
    if (extra) ke.push_back(a.e / a.g);
  }
  z = std::move(kz), gamma = std::move(kg);
  if (extra) *extra = std::move(ke);
  st.after = z.size();
  return st;
}

}  // namespace ssfsrvm::section::vortex
