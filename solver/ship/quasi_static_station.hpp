#pragma once
// A station without a flow: the hydrostatic loads of the displaced section (pressure -rho g z on its
// wetted part, section/loads.hpp) and, optionally, the infinite-frequency added mass A_jk of the
// calm section (phi = 0 on the free surface, the mode problems of section/loads.hpp). It radiates no
// waves and sheds no vorticity, so a free decay with it does not decay: it is the reference for the
// hydrostatic checks and the stand-in until the free-surface flow station is used.
#include <vector>

#include "solver/section/station_model.hpp"

namespace ssfsrvm::ship {

struct QuasiStaticSpec {
  double rho = 1000.0, g = 9.81;
  bool added_mass = true;
  double depth = 0;       // m, bottom of the added-mass domain (0: 6 beams, effectively deep)
  int body_panels = 120;
};

class QuasiStaticStation : public section::StationModel {
public:
  QuasiStaticStation(long id, QuasiStaticSpec spec) : id_(id), spec_(spec) {}
  void setSection(const std::vector<section::Contour>& loops, section::cplx ref) override;
  section::SectionLoads loads(double t, const section::Kinematics& k) override;
  void advance(double t, double dt, const section::StepMotion& m) override;
  section::StationView view() const override;
  void save(CheckpointWriter& w) const override;
  void restore(CheckpointReader& r) override;

private:
  long id_;
  QuasiStaticSpec spec_;
  std::vector<section::Contour> loops_;
  section::cplx ref_ = 0;
  section::Mat3d a_ = section::Mat3d::Zero();
  std::vector<std::vector<section::cplx>> domains_;  // boundary nodes of each loop's mode problem
  std::vector<section::Mat3d> parts_;                // and its A_jk
  section::Vec3d x_ = section::Vec3d::Zero();
  double t_ = 0;
};

}  // namespace ssfsrvm::ship
