#pragma once
// An external velocity field seen by the section flow: the vortex blobs of the random vortex
// method (issue 3, part 2). The section flow splits the total complex potential into
//   F = f_p + f_ext,
// f_ext the field's (known once the blobs are known) and f_p analytic in the fluid, solved by the
// Cauchy integral (cauchy_solver.hpp) with the field subtracted from the boundary data:
//   body:          psi_p = psi_rigid - psi_ext    (normal velocity of the body minus the field's)
//   walls, bottom: psi_p = C - psi_ext            (no flux)
//   free surface:  phi_p = Phi - phi_ext          (Phi: the total potential carried by the markers)
// psi_ext (a stream function, single valued) is all the Neumann parts need. phi_ext is multivalued
// around each vortex: the field must return it on the branch whose cut runs vertically DOWN from
// each vortex, so that it is continuous along a free surface lying above the vortices, and
// continuous in time while they move. Velocities (for the markers' motion and the loads) are
// w = w_p + w_ext.
#include <complex>
#include <vector>

namespace ssfsrvm::section {

class ExternalField {
public:
  using cplx = std::complex<double>;
  virtual ~ExternalField() = default;
  // false: the field is zero everywhere, the flow skips it.
  virtual bool active() const = 0;
  // Complex velocity w = u - i v at the points.
  virtual void velocity(const std::vector<cplx>& z, std::vector<cplx>& w) const = 0;
  // Complex potential f = phi + i psi at the points (phi on the branch described above).
  virtual void potential(const std::vector<cplx>& z, std::vector<cplx>& f) const = 0;
  // Partial time derivative of f at fixed points (the blobs' own motion), for the acceleration
  // potential of the loads.
  virtual void potentialRate(const std::vector<cplx>& z, std::vector<cplx>& f_t) const = 0;
};

// No external field (pure potential flow).
class NoExternalField final : public ExternalField {
public:
  bool active() const override { return false; }
  void velocity(const std::vector<cplx>& z, std::vector<cplx>& w) const override { w.assign(z.size(), cplx(0)); }
  void potential(const std::vector<cplx>& z, std::vector<cplx>& f) const override { f.assign(z.size(), cplx(0)); }
  void potentialRate(const std::vector<cplx>& z, std::vector<cplx>& f) const override { f.assign(z.size(), cplx(0)); }
};

}  // namespace ssfsrvm::section
