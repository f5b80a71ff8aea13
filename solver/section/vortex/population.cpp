#include "solver/section/vortex/population.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace ssfsrvm::section::vortex {

namespace {
struct CellKey {
  std::int64_t ix, iy;
  double side;
  bool positive;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.ix) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.iy) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= std::hash<double>{}(k.side) << 1 | (k.positive ? 1u : 0u);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
}  // namespace

MergeStats mergeSameSignCells(std::vector<std::complex<double>>& z, std::vector<double>& gamma,
                              const std::function<double(std::size_t)>& side, std::vector<std::complex<double>>* extra,
                              const std::function<bool(std::complex<double>)>& accept, double max_strength) {
  using cplx = std::complex<double>;
  MergeStats st;
  st.before = z.size();
  struct Acc {
    double g = 0;
    cplx m = 0, e = 0;
    std::vector<std::size_t> members;
  };
  std::unordered_map<CellKey, std::size_t, CellHash> index;  // (cell, level, sign) -> slot
  std::vector<Acc> acc;
  std::vector<cplx> kz, ke;
  std::vector<double> kg;
  for (std::size_t j = 0; j < z.size(); ++j) {
    const double h = gamma[j] == 0 ? 0.0 : side(j);
    if (!(h > 0)) {
      kz.push_back(z[j]), kg.push_back(gamma[j]);
      if (extra) ke.push_back((*extra)[j]);
      continue;
    }
    const CellKey key{static_cast<std::int64_t>(std::floor(z[j].real() / h)),
                      static_cast<std::int64_t>(std::floor(z[j].imag() / h)), h, gamma[j] > 0};
    auto [it, fresh] = index.try_emplace(key, acc.size());
    if (fresh) acc.push_back({});
    // A cell's blobs go into groups of at most max_strength in turn: a full group is closed and
    // the cell's next blob opens a new one (a blob stronger than the bound alone stays as it is).
    if (!fresh && std::abs(acc[it->second].g + gamma[j]) > max_strength) it->second = acc.size(), acc.push_back({});
    Acc& a = acc[it->second];
    a.g += gamma[j], a.m += gamma[j] * z[j];
    if (extra) a.e += gamma[j] * (*extra)[j];
    if (accept) a.members.push_back(j);  // without accept a cell of one blob is its centroid, as before (the mapped RVM's bits)
  }
  st.kept = kz.size();
  for (const auto& a : acc) {
    const cplx c = a.m / a.g;
    if (accept && a.members.size() > 1 && !accept(c)) {  // the cell's blobs stay as they are
      for (std::size_t j : a.members) {
        kz.push_back(z[j]), kg.push_back(gamma[j]);
        if (extra) ke.push_back((*extra)[j]);
      }
      continue;
    }
    kz.push_back(a.members.size() == 1 ? z[a.members[0]] : c), kg.push_back(a.g);
    if (extra) ke.push_back(a.members.size() == 1 ? (*extra)[a.members[0]] : a.e / a.g);
  }
  z = std::move(kz), gamma = std::move(kg);
  if (extra) *extra = std::move(ke);
  st.after = z.size();
  return st;
}

MergeStats mergeSameSign(std::vector<std::complex<double>>& z, std::vector<double>& gamma, double cell,
                         const std::function<bool(std::size_t)>& eligible,
                         std::vector<std::complex<double>>* extra) {
  if (!(cell > 0)) throw std::invalid_argument("mergeSameSign: the cell side must be positive");
  return mergeSameSignCells(z, gamma, [&](std::size_t j) { return eligible(j) ? cell : 0.0; }, extra);
}

double mergeCellSide(double d, const MergeCells& c) {
  if (!(d >= 0)) return 0;
  if (d < c.from) return c.near_cell;
  int L = 0;
  while (L < c.levels && d >= std::ldexp(c.from, L + 1)) ++L;
  return std::ldexp(c.cell, L);
}

}  // namespace ssfsrvm::section::vortex
