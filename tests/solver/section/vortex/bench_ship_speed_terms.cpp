// A ship run whose flow stations add the potential flow's forward-speed terms that the linear rest
// leaves out (flowStationSpeedTerms: the body-frame quadratic pressure and the moving-wall term of
// d(u . n)/dt) to their loads: the inviscid planes' roll decay with them, against the inviscid one and
// the viscous one (solver/section/README.md, "Vortex-force load", the deforming section). Not a test.
//   bench_ship_speed_terms CASE.toml OUT_DIR [KEY=VALUE ...]   (as ssfsrvm run --set)
#include <Eigen/Core>
#include <cstdio>
#include <string>

#include "solver/cases/ship_case.hpp"
#include "solver/section/flow_station.hpp"

using namespace ssfsrvm;

namespace {

class WithSpeedTerms final : public section::StationModel {
public:
  explicit WithSpeedTerms(std::unique_ptr<section::StationModel> m) : m_(std::move(m)) {}
  void setSection(const std::vector<section::Contour>& loops, section::cplx ref) override { m_->setSection(loops, ref); }
  section::SectionLoads loads(double t, const section::Kinematics& k) override {
    auto l = m_->loads(t, k);
    l.rest += section::flowStationSpeedTerms(*m_, k);
    return l;
  }
  void advance(double t, double dt, const section::StepMotion& m) override { m_->advance(t, dt, m); }
  section::StationView view() const override { return m_->view(); }
  std::size_t blobCount() const override { return m_->blobCount(); }
  void save(CheckpointWriter& w) const override { m_->save(w); }
  void restore(CheckpointReader& r) override { m_->restore(r); }

private:
  std::unique_ptr<section::StationModel> m_;
};

}  // namespace

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_ship_speed_terms CASE.toml OUT_DIR [KEY=VALUE ...]\n");
    return 2;
  }
  cases::ShipCase c;
  cases::ParamTable t;
  cases::declareShipCase(t, c);
  t.loadFile(argv[1]);
  for (int i = 3; i < argc; ++i) {
    const std::string kv = argv[i];
    const auto eq = kv.find('=');
    t.setFromText(kv.substr(0, eq), kv.substr(eq + 1), "--set");
  }
  cases::recordParameters(t, c);
  cases::RunPlacement p;
  p.station_hook = [](long, std::unique_ptr<section::StationModel> m) -> std::unique_ptr<section::StationModel> {
    return std::make_unique<WithSpeedTerms>(std::move(m));
  };
  auto run = cases::makeShipRun(c, argv[2], p);
  long n = 0;
  while (!run->finished()) {
    run->step();
    if (++n % 100 == 0) std::fprintf(stderr, "step %ld\n", n);
  }
  std::printf("wrote %s/traces.csv\n", argv[2]);
  return 0;
}
