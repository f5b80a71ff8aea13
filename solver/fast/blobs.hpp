#pragma once
// Structure-of-arrays containers for 2-D vortex blobs, target points and induced velocities.
// Plane-agnostic: (x, y) is the complex coordinate z = x + i y; the velocity is (u, v), i.e. the
// complex velocity w = u - i v. Kept SoA so that the direct kernels vectorise over sources.
#include <cstddef>
#include <vector>

namespace ssfsrvm::fast {

// Regularisation of the point vortex (Cottet & Koumoutsakos 2000, ch. 2). With r = |z - z_j| and
// delta the core radius of blob j, the point-vortex velocity is multiplied by
//   Algebraic (Rosenhead / Krasny, low order): r^2 / (r^2 + delta^2)
//   Gaussian:                                  1 - exp(-r^2 / delta^2)
// i.e. delta is the radius at which the Gaussian vorticity exp(-r^2/delta^2)/(pi delta^2) has
// fallen by 1/e (no factor 2 in the exponent). delta must be > 0; a blob then induces no velocity
// at its own centre, so self-interaction needs no special case.
enum class CoreKind { Algebraic, Gaussian };

template <class T>
struct BlobSetT {
  std::vector<T> x, y;   // centre
  std::vector<T> gamma;  // circulation, counter-clockwise positive
  std::vector<T> core;   // core radius delta (> 0)

  [[nodiscard]] std::size_t size() const { return x.size(); }
  [[nodiscard]] bool empty() const { return x.empty(); }
  void reserve(std::size_t n) { x.reserve(n); y.reserve(n); gamma.reserve(n); core.reserve(n); }
  void resize(std::size_t n) { x.resize(n); y.resize(n); gamma.resize(n); core.resize(n); }
  void clear() { x.clear(); y.clear(); gamma.clear(); core.clear(); }
  void push_back(T px, T py, T g, T delta) {
    x.push_back(px); y.push_back(py); gamma.push_back(g); core.push_back(delta);
  }
  [[nodiscard]] bool consistent() const {
    return y.size() == x.size() && gamma.size() == x.size() && core.size() == x.size();
  }
  [[nodiscard]] std::size_t bytes() const { return 4 * x.capacity() * sizeof(T); }
};

template <class T>
struct PointSetT {
  std::vector<T> x, y;
  [[nodiscard]] std::size_t size() const { return x.size(); }
  void resize(std::size_t n) { x.resize(n); y.resize(n); }
  void push_back(T px, T py) { x.push_back(px); y.push_back(py); }
};

// Non-owning view of target positions (from a PointSet, a BlobSet, or any pair of arrays).
template <class T>
struct PointsViewT {
  const T* x = nullptr;
  const T* y = nullptr;
  std::size_t n = 0;
  [[nodiscard]] std::size_t size() const { return n; }
};

template <class T>
struct VelocityT {
  std::vector<T> u, v;
  [[nodiscard]] std::size_t size() const { return u.size(); }
  void assign(std::size_t n, T value = T(0)) { u.assign(n, value); v.assign(n, value); }
};

using BlobSet = BlobSetT<double>;
using BlobSetF = BlobSetT<float>;
using PointSet = PointSetT<double>;
using PointSetF = PointSetT<float>;
using PointsView = PointsViewT<double>;
using PointsViewF = PointsViewT<float>;
using Velocity = VelocityT<double>;
using VelocityF = VelocityT<float>;

template <class T>
PointsViewT<T> points(const BlobSetT<T>& b) { return {b.x.data(), b.y.data(), b.size()}; }
template <class T>
PointsViewT<T> points(const PointSetT<T>& p) { return {p.x.data(), p.y.data(), p.size()}; }

}  // namespace ssfsrvm::fast
