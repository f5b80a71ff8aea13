#include "solver/analysis/radiation2d.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "solver/common/error.hpp"

namespace ssfsrvm::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEuler = 0.57721566490153286061;
using cd = std::complex<double>;

struct Panel {
  geometry::Vec2 a, b, mid, t, n;  // ends, midpoint, unit tangent, unit normal into the fluid
  double length = 0;
};

// Integrals over a straight segment a -> a + L t of ln|x - xi| and of grad_x ln|x - xi|. `self`: x is
// the segment's own midpoint, where the principal value of the normal part is zero (the jump pi is
// added by the caller); it must not be left to the sign of a rounding error in v.
void rankine(const geometry::Vec2& x, const geometry::Vec2& a, const geometry::Vec2& t, double len, bool self,
             double& pot, geometry::Vec2& grad) {
  const geometry::Vec2 nt(-t.y(), t.x());
  const geometry::Vec2 d = x - a;
  const double u = d.dot(t), v = self ? 0.0 : d.dot(nt);
  // s from 0 to L, sigma = s - u from -u to L - u.
  auto prim = [&](double s) {
    const double r2 = s * s + v * v;
    if (r2 <= 0) return 0.0;
    return 0.5 * s * std::log(r2) - s + (std::abs(v) > 0 ? v * std::atan(s / v) : 0.0);
  };
  pot = prim(len - u) - prim(-u);
  const double r2a = u * u + v * v, r2b = (u - len) * (u - len) + v * v;
  const double along = (r2a > 0 && r2b > 0) ? -0.5 * std::log(r2b / r2a) : 0.0;
  const double across = std::abs(v) > 1e-12 * len ? (std::atan((len - u) / v) + std::atan(u / v)) : 0.0;
  grad = t * along + nt * across;
}

// Wave part W = -2 F - 2 pi i e^{KZ} cos(KY) less its logarithmic singularity 2 ln|w| (w = Z + i|Y|,
// |w| = r'), and the gradient of that remainder with respect to the field point. The remainder has at
// most a weak (|w| ln|w|) singularity at the free surface, so Gauss quadrature suits it; 2 ln r' is
// integrated exactly with the Rankine parts.
void wavePart(const geometry::Vec2& x, const geometry::Vec2& xi, double k, cd& w_out, cd& wy, cd& wz) {
  const double yy = x.x() - xi.x(), zz = x.y() + xi.y();
  const double ay = std::abs(yy), sgn = yy > 0 ? 1.0 : yy < 0 ? -1.0 : 0.0;
  const cd w(zz, ay);
  const double r2 = zz * zz + yy * yy;
  const cd h = expE1(k * w);
  const cd dh = k * h - 1.0 / w;  // d/dw [e^{Kw} E1(Kw)]
  const double ekz = std::exp(k * zz);
  const double f = h.real() - kPi * ekz * std::sin(k * ay);
  const double fz = dh.real() - kPi * k * ekz * std::sin(k * ay);
  const double fy = sgn * (-dh.imag() - kPi * k * ekz * std::cos(k * ay));
  const cd i(0, 1);
  w_out = -2 * f - 2 * kPi * i * ekz * std::cos(k * yy) - std::log(r2);
  wz = -2 * fz - 2 * kPi * i * k * ekz * std::cos(k * yy) - 2 * zz / r2;
  wy = -2 * fy + 2 * kPi * i * k * ekz * std::sin(k * yy) - 2 * yy / r2;
}

}  // namespace

cd expE1(cd z) {
  const double az = std::abs(z);
  if (az == 0) throw std::domain_error("expE1(0)");
  if (az <= 12.0) {
    // E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!)
    cd term = 1.0, sum = 0.0;
    for (int n = 1; n < 200; ++n) {
      term *= -z / static_cast<double>(n);
      const cd add = term / static_cast<double>(n);
      sum += add;
      if (std::abs(add) < 1e-17 * std::max(1.0, std::abs(sum))) break;
    }
    cd zz = z;
    if (zz.imag() == 0.0 && zz.real() < 0) zz = cd(zz.real(), 0.0);  // from above: ln gives +i pi
    return std::exp(z) * (-kEuler - std::log(zz) - sum);
  }
  // Asymptotic: e^z E1(z) ~ sum_n (-1)^n n! / z^{n+1}, truncated at its smallest term.
  cd term = 1.0 / z, sum = term;
  for (int n = 1; n < 60; ++n) {
    const cd next = term * (-static_cast<double>(n) / z);
    if (std::abs(next) > std::abs(term)) break;
    term = next;
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

SectionRadiation radiation2D(const std::vector<geometry::Vec2>& half, double omega, double z_axis, double rho,
                             double g, int panels_half) {
  if (half.size() < 2) throw InputError("radiation2D", "the half contour needs at least two points");
  if (!(omega > 0)) throw InputError("radiation2D", "the frequency must be positive");
  // Resample the half contour by arc length.
  std::vector<double> s(half.size(), 0.0);
  for (std::size_t i = 1; i < half.size(); ++i) s[i] = s[i - 1] + (half[i] - half[i - 1]).norm();
  const double total = s.back();
  if (!(total > 0)) throw InputError("radiation2D", "degenerate contour");
  std::vector<geometry::Vec2> port;
  for (int k = 0; k <= panels_half; ++k) {
    // Cosine clustering toward both ends (keel and waterline).
    const double target = total * 0.5 * (1 - std::cos(kPi * k / panels_half));
    const auto it = std::lower_bound(s.begin(), s.end(), target);
    std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, half.size() - 1);
    const double f = (target - s[j - 1]) / std::max(1e-300, s[j] - s[j - 1]);
    port.push_back(half[j - 1] + std::clamp(f, 0.0, 1.0) * (half[j] - half[j - 1]));
  }
  port.front().x() = 0.0;
  port.back().y() = 0.0;
  // Whole contour: starboard waterline -> keel -> port waterline (counter-clockwise about the body).
  std::vector<geometry::Vec2> pts;
  for (int k = panels_half; k >= 1; --k) pts.emplace_back(-port[static_cast<std::size_t>(k)].x(), port[static_cast<std::size_t>(k)].y());
  for (int k = 0; k <= panels_half; ++k) pts.push_back(port[static_cast<std::size_t>(k)]);
  std::vector<Panel> panels;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Panel p;
    p.a = pts[i];
    p.b = pts[i + 1];
    p.length = (p.b - p.a).norm();
    if (!(p.length > 0)) continue;
    p.t = (p.b - p.a) / p.length;
    p.n = geometry::Vec2(p.t.y(), -p.t.x());
    p.mid = 0.5 * (p.a + p.b);
    panels.push_back(p);
  }
  const auto n = static_cast<Eigen::Index>(panels.size());
  const double k = omega * omega / g;
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  static const double gx4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  Eigen::MatrixXcd dn(n, n), pot(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& pi = panels[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) {
      const Panel& pj = panels[static_cast<std::size_t>(j)];
      double p1 = 0, p2 = 0;
      geometry::Vec2 g1, g2;
      rankine(pi.mid, pj.a, pj.t, pj.length, i == j, p1, g1);
      // Image panel (mirror about z = 0): ln r' is ln|x - xi'| with xi' on the mirrored panel.
      const geometry::Vec2 ia(pj.a.x(), -pj.a.y()), ib(pj.b.x(), -pj.b.y());
      rankine(pi.mid, ia, (ib - ia) / pj.length, pj.length, false, p2, g2);
      cd pw = 0, dw = 0;
      // 8 Gauss points on the panel itself and its neighbours (and wherever the image distance is
      // short against the panel), 4 elsewhere.
      const bool near = std::abs(i - j) <= 1 || (pi.mid - geometry::Vec2(pj.mid.x(), -pj.mid.y())).norm() < 3 * pj.length;
      const double* xs = near ? gx : gx4;
      const double* ws = near ? gw : gw4;
      for (int q = 0; q < (near ? 8 : 4); ++q) {
        const geometry::Vec2 xi = pj.mid + 0.5 * pj.length * xs[q] * pj.t;
        cd wv, wy, wz;
        wavePart(pi.mid, xi, k, wv, wy, wz);
        pw += 0.5 * pj.length * ws[q] * wv;
        dw += 0.5 * pj.length * ws[q] * (wy * pi.n.x() + wz * pi.n.y());
      }
      // G = ln r - ln r' + W = ln r + ln r' + (W - 2 ln r').
      pot(i, j) = p1 + p2 + pw;
      dn(i, j) = (i == j ? kPi : 0.0) + g1.dot(pi.n) + g2.dot(pi.n) + dw;
    }
  }
  // Modes: sway n_y, roll about (0, z_axis): y n_z - (z - z_axis) n_y.
  Eigen::MatrixXcd rhs(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = panels[static_cast<std::size_t>(i)];
    rhs(i, 0) = p.n.x();
    rhs(i, 1) = p.mid.x() * p.n.y() - (p.mid.y() - z_axis) * p.n.x();
  }
  const Eigen::MatrixXcd q = dn.partialPivLu().solve(rhs);
  const Eigen::MatrixXcd phi = pot * q;
  // I_km = int phi_m n_k ds; A = -rho Re I, B = -omega rho Im I.
  cd integral[2][2] = {{0, 0}, {0, 0}};
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = panels[static_cast<std::size_t>(i)];
    for (int kk = 0; kk < 2; ++kk)
      for (int m = 0; m < 2; ++m) integral[kk][m] += phi(i, m) * rhs(i, kk).real() * p.length;
  }
  SectionRadiation r;
  r.a22 = -rho * integral[0][0].real();
  r.b22 = -omega * rho * integral[0][0].imag();
  r.a44 = -rho * integral[1][1].real();
  r.b44 = -omega * rho * integral[1][1].imag();
  r.a24 = -rho * integral[0][1].real();
  r.b24 = -omega * rho * integral[0][1].imag();
  // Far field: phi -> -2 pi i e^{Kz} e^{iK|y|} sum_j q_j int e^{K zeta} e^{-+ i K eta} ds.
  for (int m = 0; m < 2; ++m) {
    cd plus = 0, minus = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Panel& p = panels[static_cast<std::size_t>(j)];
      for (int qd = 0; qd < 8; ++qd) {
        const geometry::Vec2 xi = p.mid + 0.5 * p.length * gx[qd] * p.t;
        const double wgt = 0.5 * p.length * gw[qd] * std::exp(k * xi.y());
        plus += q(j, m) * wgt * std::exp(cd(0, -k * xi.x()));
        minus += q(j, m) * wgt * std::exp(cd(0, k * xi.x()));
      }
    }
    plus *= cd(0, -2 * kPi);
    minus *= cd(0, -2 * kPi);
    const double b = 0.5 * rho * omega * (std::norm(plus) + std::norm(minus));
    (m == 0 ? r.b22_far : r.b44_far) = b;
  }
  return r;
}

}  // namespace ssfsrvm::analysis
