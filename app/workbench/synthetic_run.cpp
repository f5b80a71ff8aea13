#include "app/workbench/synthetic_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

namespace ssfsrvm::workbench {

void declareSyntheticCase(cases::ParamTable& t, SyntheticCase& c) {
  t.add("synthetic.t_end", &c.t_end, "End of the run", "s").range(0.01, 1e5);
  t.add("synthetic.dt", &c.dt, "Time step", "s").range(1e-4, 1.0);
  t.add("synthetic.roll0", &c.roll0_deg, "Initial heel", "deg").range(-45.0, 45.0);
  t.add("synthetic.period", &c.period, "Natural roll period", "s").range(0.1, 100.0);
  t.add("synthetic.damping", &c.damping, "Roll damping ratio", "").range(0.0, 1.0);
  t.add("synthetic.stations", &c.stations, "Active station planes", "").range(1, 9);
  t.add("synthetic.length", &c.length, "Hull length over which the stations lie", "m").range(0.1, 1e3);
  t.add("synthetic.x_aft", &c.x_aft, "x of the hull's aft end", "m").range(-1e3, 1e3);
  t.add("synthetic.beam", &c.beam, "Beam of the box section", "m").range(0.01, 100.0);
  t.add("synthetic.draft", &c.draft, "Draft of the box section", "m").range(0.01, 100.0);
  t.add("synthetic.blobs_per_cloud", &c.blobs_per_cloud, "Vortex blobs in each bilge cloud", "").range(0, 5000);
  t.add("synthetic.step_delay_ms", &c.step_delay_ms, "Wall-clock cost of one step", "ms").range(0.0, 1000.0);
  t.add("synthetic.busy", &c.busy, "Compute (load a core) instead of sleeping during a step");
}

namespace {

using Clock = std::chrono::steady_clock;

class SyntheticRun final : public cases::Simulation<cases::RunSnapshot> {
 public:
  explicit SyntheticRun(const SyntheticCase& c) : c_(c), steps_(static_cast<long>(std::ceil(c.t_end / c.dt - 1e-9))) {
    // Fixed offsets of the blobs inside their clouds (a small LCG: reproducible everywhere).
    std::uint32_t state = 12345u;
    auto next = [&state] {
      state = state * 1664525u + 1013904223u;
      return (static_cast<double>(state >> 8) + 0.5) / 16777216.0;
    };
    for (int i = 0; i < c.blobs_per_cloud; ++i) {
      const double r = std::sqrt(-2.0 * std::log(next())) * 0.35;  // Rayleigh radius, cloud units
      const double a = 2.0 * std::numbers::pi * next();
      offsets_.push_back({r * std::cos(a), r * std::sin(a)});
    }
    record();
    started_ = Clock::now();
  }

  void step() override {
    if (c_.step_delay_ms > 0) {
      const auto until = Clock::now() + std::chrono::microseconds(static_cast<long>(c_.step_delay_ms * 1000.0));
      if (c_.busy) {
        volatile double sink = 0;
        while (Clock::now() < until) sink = sink + std::sin(sink + 1.0);
      } else {
        std::this_thread::sleep_until(until);
      }
    }
    ++step_;
    t_ = std::min(c_.t_end, static_cast<double>(step_) * c_.dt);
    record();
  }
  bool finished() const override { return step_ >= steps_; }

  cases::RunSnapshot snapshot() const override {
    cases::RunSnapshot s;
    s.case_name = "synthetic roll decay (test double)";
    s.t = t_;
    s.t_end = c_.t_end;
    s.step = step_;
    s.steps = steps_;
    const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
    s.steps_per_second = wall > 0 && step_ > 0 ? static_cast<double>(step_) / wall : 0.0;
    s.eta_seconds = s.steps_per_second > 0 ? static_cast<double>(steps_ - step_) / s.steps_per_second : -1.0;
    s.status = finished() ? "finished" : "stepping";
    s.trace = trace_.share();
    s.stations = stations_;
    s.hull_length = c_.length;
    s.hull_beam = c_.beam;
    s.draft = c_.draft;
    return s;
  }

 private:
  void record() {
    const double w = 2.0 * std::numbers::pi / c_.period;
    const double z = c_.damping;
    const double wd = w * std::sqrt(std::max(1e-6, 1.0 - z * z));
    const double env = std::exp(-z * w * t_);
    const double phi0 = c_.roll0_deg * std::numbers::pi / 180.0;
    const double phi = phi0 * env * std::cos(wd * t_);
    const double dphi = phi0 * env * (-z * w * std::cos(wd * t_) - wd * std::sin(wd * t_));
    cases::TraceSample smp;
    smp.t = t_;
    smp.position = Eigen::Vector4d(-0.15 * c_.draft * phi / std::max(1e-9, phi0) * env * std::sin(0.5 * wd * t_),
                                   0.02 * c_.draft * env * std::sin(2.0 * wd * t_), phi,
                                   0.05 * phi * std::sin(0.3 * wd * t_));
    smp.velocity = Eigen::Vector4d(0, 0, dphi, 0);
    smp.load = Eigen::Vector4d(0, 0, -phi * 1e3, 0);
    trace_.push(smp);

    stations_.clear();
    const double B = c_.beam, T = c_.draft, F = 0.35 * c_.beam;
    const double sway = smp.position[0], heave = smp.position[1];
    const double cphi = std::cos(phi), sphi = std::sin(phi);
    auto place = [&](double y, double zz) -> std::array<double, 2> {
      return {y * cphi - zz * sphi + sway, y * sphi + zz * cphi + heave};
    };
    for (int k = 0; k < c_.stations; ++k) {
      section::StationView v;
      v.id = k;
      v.x = c_.x_aft + c_.length * (0.25 + 0.5 * (c_.stations > 1 ? static_cast<double>(k) / (c_.stations - 1) : 0.5));
      v.t = t_;
      // Counter-clockwise seen from ahead (+y right, +z up).
      v.body.push_back({place(-0.5 * B, -T), place(0.5 * B, -T), place(0.5 * B, F), place(-0.5 * B, F)});
      for (int i = 0; i <= 160; ++i) {
        const double y = -3.0 * B + 6.0 * B * i / 160.0;
        const double a = std::abs(y) > 0.5 * B ? 0.04 * B * (phi / std::max(1e-9, phi0)) : 0.0;
        v.surface.push_back({y, a * std::exp(-0.4 * std::abs(y) / B) * std::sin(4.0 * std::abs(y) / B - wd * t_)});
      }
      // A pair of clouds at each bilge corner, rotating about it with the roll; they grow
      // over the first period and share the decay.
      v.core = 0.05 * B;
      v.kernel = section::BlobKernel::Gaussian;
      const double grow = std::min(1.0, t_ / c_.period);
      const double gamma = 0.4 * B * B * std::abs(phi0) * env * grow / std::max(1, c_.blobs_per_cloud);
      const double R = 0.2 * B, cloud = 0.12 * B * (1.0 + 0.5 * static_cast<double>(k) / std::max(1, c_.stations));
      for (int side = -1; side <= 1; side += 2) {
        const double yc = side * 0.5 * B;
        for (int pair = 0; pair < 2; ++pair) {
          const double ang = wd * t_ + pair * std::numbers::pi + side * 0.7;
          const double cy = yc + R * std::cos(ang), cz = -T + R * std::sin(ang);
          const double sign = (pair == 0 ? 1.0 : -1.0) * side;
          for (const auto& o : offsets_) {
            const auto p = place(cy + cloud * o[0], cz + cloud * o[1]);
            v.blobs.push_back({p[0], p[1], sign * gamma});
            v.circulation_total += sign * gamma;
          }
        }
      }
      stations_.push_back(std::move(v));
    }
  }

  SyntheticCase c_;
  long steps_ = 0, step_ = 0;
  double t_ = 0;
  cases::TraceLog trace_;
  std::vector<section::StationView> stations_;
  std::vector<std::array<double, 2>> offsets_;
  Clock::time_point started_;
};

}  // namespace

std::unique_ptr<cases::Simulation<cases::RunSnapshot>> makeSyntheticRun(const SyntheticCase& c) {
  return std::make_unique<SyntheticRun>(c);
}

}  // namespace ssfsrvm::workbench
