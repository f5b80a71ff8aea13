#pragma once
// A treecode for sums over many sources at a modest number of targets, for the 2-D log and Cauchy
// kernels (Barnes & Hut 1986's traversal with the complex multipole moments of Greengard & Rokhlin
// 1987): the station field's potential, its rate and the boundary's Cauchy integral at the blobs.
// The caller keeps its own exact kernel for the near field (regularised cores, branch cuts) and
// its own acceptance test on top of the geometric one, so the far field is only used where the
// kernel there is the plain log / Cauchy one to the tolerance.
//
// Moments of a cell with centre c and half width h, scaled to stay O(1) at any depth:
//   A_k = sum_j q_j ((zeta_j - c) / h)^k,  k < p   (a source may hold several charges: an element)
// Far field at z, t = h / (z - c):
//   sum_j q_j / (z - zeta_j)                   = (1 / (z - c)) sum_k A_k t^k
//   sum_j q_j Log(1 - (zeta_j - c) / (z - c))  = - sum_{k >= 1} (A_k / k) t^k
// with the truncation error of either below theta^p / (1 - theta) of the cell's sum of |q| times
// its kernel scale when every source is within radius r <= theta |z - c|.
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <vector>

namespace ssfsrvm::fast {

class SourceTree {
public:
  using cplx = std::complex<double>;
  struct Cell {
    cplx c;         // centre of the square
    double h = 0;   // half width
    double r = 0;   // radius about c of every source of the cell, extents included
    std::uint32_t b = 0, e = 0;  // its sources: order()[b..e)
    std::int32_t child = -1;     // first of its children (contiguous), -1 for a leaf
    std::int32_t children = 0;
  };

  SourceTree() = default;
  // Sources at z, each covering the disc of radius extent[j] about z[j] (extent empty: points).
  // Leaves hold at most `leaf` sources. Deterministic: a function of the positions only.
  SourceTree(const std::vector<cplx>& z, const std::vector<double>& extent, int leaf);

  const std::vector<Cell>& cells() const { return cells_; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  bool empty() const { return cells_.empty(); }

  // The scaled moments of every cell (p per cell, cell-major): leaf(j, c, h, A) adds the moments
  // of source j about c (scale h) into A[0..p); parents by the exact shift of their children's.
  template <class LeafMoments>
  void moments(int p, LeafMoments&& leaf, std::vector<cplx>& out) const;
  // The same with the leaves' moments from point charges: points(cell, PointCharges&) fills the
  // charges of a leaf's sources (any number per source), summed by addPointMomentsMany.
  struct PointCharges {
    std::vector<double> x, y, q_re, q_im;
    void clear() { x.clear(), y.clear(), q_re.clear(), q_im.clear(); }
    void add(cplx z, cplx q) { x.push_back(z.real()), y.push_back(z.imag()), q_re.push_back(q.real()), q_im.push_back(q.imag()); }
  };
  template <class LeafPoints>
  void pointMoments(int p, LeafPoints&& points, std::vector<cplx>& out) const;

  // One target's traversal from the root: accept(cell) true -> far(cell index); else a leaf's
  // sources go to near(j) one by one, an inner cell's children are visited. Order fixed by the tree.
  template <class Accept, class Far, class Near>
  void visit(Accept&& accept, Far&& far, Near&& near) const {
    if (cells_.empty()) return;
    std::int32_t stack[256];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::int32_t id = stack[--top];
      const Cell& cl = cells_[static_cast<std::size_t>(id)];
      if (accept(cl)) {
        far(id);
      } else if (cl.child < 0) {
        for (std::uint32_t k = cl.b; k < cl.e; ++k) near(order_[k]);
      } else {
        for (std::int32_t ch = cl.child + cl.children - 1; ch >= cl.child; --ch) stack[top++] = ch;
      }
    }
  }

private:
  void build(std::int32_t id, int depth, const std::vector<cplx>& z, const std::vector<double>& extent,
             std::vector<std::uint32_t>& scratch);
  void shiftUp(int p, std::vector<cplx>& out) const;  // parents' moments from their children's (M2M)
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> order_;
  int leaf_ = 32;
  std::vector<std::vector<std::int32_t>> levels_;  // cell indices by depth
};

// Expansion terms for a relative tolerance at acceptance theta: theta^p / (1 - theta) <= tol / 4.
inline int treecodeOrder(double tol, double theta) {
  const double t = std::max(1e-15, std::min(tol, 0.1));
  const int p = static_cast<int>(std::ceil(std::log(0.25 * t * (1 - theta)) / std::log(theta)));
  return std::max(4, std::min(p, 60));
}

// Horner sums of the far fields above for the moments A[0..p) of one cell.
inline std::complex<double> farCauchy(const std::complex<double>* A, int p, std::complex<double> zc, double h) {
  const std::complex<double> t = h / zc;
  std::complex<double> s = A[p - 1];
  for (int k = p - 2; k >= 0; --k) s = s * t + A[k];
  return s / zc;
}
// - sum_{k >= 1} (A_k / k) t^k (the total charge A_0's log is the caller's: its branch is).
inline std::complex<double> farLogSeries(const std::complex<double>* A, int p, std::complex<double> zc, double h) {
  const std::complex<double> t = h / zc;
  std::complex<double> s = 0;
  for (int k = p - 1; k >= 1; --k) s = (s + A[k] / static_cast<double>(k)) * t;
  return -s;
}

// Adds the moments of n point charges q_j at zeta_j = x_j + i y_j about c (scale h) to A[0..p),
// in real arithmetic vectorised over the charges (treecode.cpp); the sum over j is in lanes, so its
// round-off differs from addPointMoments' one by one.
void addPointMomentsMany(const double* x, const double* y, const double* q_re, const double* q_im, std::size_t n,
                         std::complex<double> c, double h, int p, std::complex<double>* A);

// The moments of a cell about c0 (scale h0) from a child's about c1 (scale h1), added into A0[0..p):
// A0_l += sum_{k <= l} C(l, k) A1_k (h1 / h0)^k ((c1 - c0) / h0)^(l - k), CT the binomials CT[k * p + l].
void shiftMoments(const double* CT, int p, const std::complex<double>* A1, std::complex<double> c1, double h1,
                  std::complex<double> c0, double h0, std::complex<double>* A0);

// Adds the moments of a charge q at zeta about c (scale h) to A[0..p).
inline void addPointMoments(std::complex<double> q, std::complex<double> zeta, std::complex<double> c, double h, int p,
                            std::complex<double>* A) {
  const std::complex<double> w = (zeta - c) / h;
  std::complex<double> pw = q;
  for (int k = 0; k < p; ++k) A[k] += pw, pw *= w;
}

template <class LeafMoments>
void SourceTree::moments(int p, LeafMoments&& leaf, std::vector<cplx>& out) const {
  const auto P = static_cast<std::size_t>(p);
  out.assign(cells_.size() * P, cplx(0));
  for (const Cell& cl : cells_) {
    if (cl.child >= 0) continue;
    cplx* A = &out[static_cast<std::size_t>(&cl - cells_.data()) * P];
    for (std::uint32_t k = cl.b; k < cl.e; ++k) leaf(order_[k], cl.c, cl.h, A);
  }
  shiftUp(p, out);
}

template <class LeafPoints>
void SourceTree::pointMoments(int p, LeafPoints&& points, std::vector<cplx>& out) const {
  const auto P = static_cast<std::size_t>(p);
  out.assign(cells_.size() * P, cplx(0));
  PointCharges pc;
  for (const Cell& cl : cells_) {
    if (cl.child >= 0) continue;
    pc.clear();
    points(cl, pc);
    addPointMomentsMany(pc.x.data(), pc.y.data(), pc.q_re.data(), pc.q_im.data(), pc.x.size(), cl.c, cl.h, p,
                        &out[static_cast<std::size_t>(&cl - cells_.data()) * P]);
  }
  shiftUp(p, out);
}

}  // namespace ssfsrvm::fast
