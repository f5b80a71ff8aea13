#include "solver/section/loads.hpp"

namespace ssfsrvm::section {

double rigidStreamFunction(cplx p, cplx c, const Vec3d& v) {
  const cplx r = p - c;
  return v(0) * r.imag() - v(1) * r.real() - 0.5 * v(2) * std::norm(r);
}

namespace {

// -oint p N ds on the polyline (chain order starboard -> port: normal into the fluid is -i t).
Vec3d chainIntegral(const std::vector<cplx>& z, const std::vector<double>& v, cplx c) {
  Vec3d s = Vec3d::Zero();
  for (std::size_t k = 0; k + 1 < z.size(); ++k) {
    const cplx dz = z[k + 1] - z[k];
    const double len = std::abs(dz);
    if (len == 0) continue;
    const cplx N = cplx(0, -1) * dz / len;
    auto n3 = [&](cplx p) { const cplx r = p - c; return r.real() * N.imag() - r.imag() * N.real(); };
    const double va = v[k], vb = v[k + 1];
    s(0) += 0.5 * len * (va + vb) * N.real();
    s(1) += 0.5 * len * (va + vb) * N.imag();
    // Simpson is exact for the product of two linear functions.
    s(2) += len / 6 * (va * n3(z[k]) + 2 * (va + vb) * n3(0.5 * (z[k] + z[k + 1])) + vb * n3(z[k + 1]));
  }
  return s;
}

}  // namespace

Vec3d bodyIntegral(const Domain& d, const std::vector<double>& value, cplx c) {
  std::vector<cplx> z;
  std::vector<double> v;
  for (int i : d.body) z.push_back(d.z[i]), v.push_back(value[i]);
  return chainIntegral(z, v, c);
}

Vec3d quadraticPressureLoads(const Domain& d, const std::vector<cplx>& f, cplx c, double rho,
                             const std::vector<cplx>& w_ext) {
  Vec3d s = Vec3d::Zero();
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const int a = d.body[k], b = d.body[k + 1];
    const cplx dz = d.z[b] - d.z[a];
    const double len = std::abs(dz);
    if (len == 0) continue;
    cplx w = (f[b] - f[a]) / dz;
    if (!w_ext.empty()) w += w_ext[k];
    const double q = 0.5 * std::norm(w);
    const cplx N = cplx(0, -1) * dz / len, r = 0.5 * (d.z[a] + d.z[b]) - c;
    s += rho * q * len * Vec3d(N.real(), N.imag(), r.real() * N.imag() - r.imag() * N.real());
  }
  return s;
}

std::vector<cplx> bodyPanelMidpoints(const Domain& d) {
  std::vector<cplx> m;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) m.push_back(0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]));
  return m;
}

Vec3d chainPressureLoads(const std::vector<cplx>& chain, const std::vector<double>& p, cplx c) {
  return -chainIntegral(chain, p, c);
}

Vec3d hydrostaticLoads(const Contour& loop, cplx c, double rho, double g) {
  Vec3d f = Vec3d::Zero();
  for (const auto& ch : geometry::wettedChains(loop, 0.0)) {
    std::vector<cplx> z;
    std::vector<double> p;
    for (const auto& q : ch.points) z.emplace_back(q.x(), q.y()), p.push_back(-rho * g * q.y());
    f += chainPressureLoads(z, p, c);
  }
  return f;
}

std::array<std::vector<cplx>, 3> modeSolutions(const CauchySolver& solver, cplx c) {
  const Domain& d = solver.domain();
  const std::vector<double> zero(d.size(), 0.0);
  std::array<std::vector<double>, 3> psi;
  for (int k = 0; k < 3; ++k) {
    Vec3d unit = Vec3d::Zero();
    unit(k) = 1;
    psi[k].assign(d.size(), 0.0);
    for (int i : d.body) psi[k][i] = rigidStreamFunction(d.z[i], c, unit);
  }
  // One call: the reference path iterates the three together; the others solve them one after another.
  auto f = solver.solve({&zero, &zero, &zero}, {&psi[0], &psi[1], &psi[2]});
  return {std::move(f[0]), std::move(f[1]), std::move(f[2])};
}

Mat3d addedMassFromModes(const Domain& d, const std::array<std::vector<cplx>, 3>& modes, cplx c, double rho) {
  std::vector<double> val(d.size(), 0.0);
  Mat3d A;
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < d.size(); ++i) val[i] = modes[static_cast<std::size_t>(k)][i].real();
    A.col(k) = -rho * bodyIntegral(d, val, c);
  }
  return A;
}

Mat3d addedMassMatrix(const CauchySolver& solver, cplx c, double rho) {
  return addedMassFromModes(solver.domain(), modeSolutions(solver, c), c, rho);
}

}  // namespace ssfsrvm::section
