// Checkpoints and numerical faults of the ship driver (issue 9): the archive's items and its file
// checks; a driver saved at step k and restored into a new one continues bit for bit as the
// uninterrupted run (flow stations, zero and forward speed; quasi-static at speed); a NaN, a throwing
// station and a runaway blob count stop the run with the plane, the step and the time named; a time
// step above the free-surface stability limit is refused up front with the limit in the message.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/section/cauchy_solver.hpp"
#include "solver/section/flow_station.hpp"
#include "solver/ship/quasi_static_station.hpp"
#include "solver/ship/ship_run.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::ship;
using geometry::Vec3;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kDeg = std::numbers::pi / 180.0;

ShipModel defaultModel() {
  geometry::DefaultHull d = geometry::makeDefaultHull();
  ShipModel m;
  const geometry::Box3 b = d.mesh.bounds();
  m.calm.draft = d.design_draft;
  m.calm.x_ref = 0.5 * (b.lo.x() + b.hi.x());
  const geometry::Hydrostatics h = geometry::computeHydrostatics(d.mesh, m.calm);
  const Vec3 g(h.centre_of_buoyancy.x(), 0, d.kg);
  m.hull = std::move(d.mesh);
  m.centre = m.gravity_centre = g;
  m.mass = kRho * h.volume;
  const double kxx = 0.4 * h.waterline_beam, kyy = 0.25 * h.waterline_length;
  m.roll_inertia = m.mass * kxx * kxx;
  m.pitch_inertia = m.mass * kyy * kyy;
  return m;
}

// A small tank per plane (coarse: the test is about the state, not the physics).
section::StationSpec flowSpec(double dt) {
  const double t_roll = 1.4, beam = 0.37;
  const double lam = kG * t_roll * t_roll / (2 * std::numbers::pi);
  section::StationSpec st;
  st.flow.rho = kRho;
  st.flow.g = kG;
  st.flow.domain.depth = std::max(lam / 2, 3 * beam);
  st.flow.domain.half_length = 0.5 * beam + 3 * lam;
  st.flow.domain.body_panels = 40;
  st.flow.domain.fs_dx = lam / 12;
  st.flow.domain.fs_dx_near = beam / 12;
  st.flow.domain.fs_growth = 1.3;
  st.flow.domain.closure_dx_max = lam / 6;
  st.flow.beach = {lam, 2 * std::numbers::pi / t_roll};
  st.dt = dt;
  return st;
}

StationFactory flowFactory(double dt) {
  const section::StationSpec st = flowSpec(dt);
  return [st](long id) {
    section::StationSpec s = st;
    s.seed = 7 + static_cast<std::uint64_t>(id);
    return section::makeFlowStation(s);
  };
}

StationFactory quasiStaticFactory() {
  QuasiStaticSpec q;
  q.body_panels = 40;
  return [q](long id) { return std::make_unique<QuasiStaticStation>(id, q); };
}

DriverSpec spec(double speed, int stations, double dt) {
  DriverSpec s;
  s.speed = speed;
  s.stations = stations;
  s.dt = dt;
  s.margin_ahead = 0.2;
  s.margin_behind = 0.3;
  s.piercing_only = true;
  s.initial_position = Eigen::Vector4d(0, 0.002, 8 * kDeg, 0);
  s.initial_velocity = Eigen::Vector4d(0, 0, 0.1, 0);
  return s;
}

// Every number a trace line holds, as bits.
struct Sample {
  double t;
  Eigen::Vector4d q, v, f;
  bool operator==(const Sample& o) const { return t == o.t && q == o.q && v == o.v && f == o.f; }
};
Sample sample(const ShipDriver& d) { return {d.time(), d.state().position, d.state().velocity, d.fluidLoads()}; }

// Runs to step n uninterrupted, and to step k, saves, restores into a new driver, runs on to n.
void expectBitwiseResume(const ShipModel& model, const DriverSpec& s, const StationFactory& factory, long k, long n,
                         std::size_t* bytes = nullptr, std::vector<long>* born = nullptr) {
  std::vector<Sample> ref;
  {
    ShipDriver d(model, s, factory);
    while (d.steps() < n) d.step(), ref.push_back(sample(d));
  }
  CheckpointWriter w;
  {
    ShipDriver d(model, s, factory);
    while (d.steps() < k) d.step();
    d.save(w);
    // The run that was saved keeps going the same way: save() does not touch the state.
    d.step();
    EXPECT_TRUE(sample(d) == ref[static_cast<std::size_t>(k)]);
  }
  if (bytes) *bytes = w.bytes().size();
  {
    // What a ShipRun pays per step to keep the last good state (printed, not asserted).
    ShipDriver d(model, s, factory);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 10; ++i) {
      CheckpointWriter x;
      d.save(x);
    }
    std::cout << "driver save: " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 10 * 1e3
              << " ms for " << d.stations().size() << " stations\n";
  }
  ShipDriver d(model, s, factory);
  CheckpointReader r(w.bytes(), "test");
  d.restore(r);
  EXPECT_TRUE(r.atEnd());
  EXPECT_EQ(d.steps(), k);
  std::vector<long> ids_at_k;
  for (const auto& st : d.stations()) ids_at_k.push_back(st.id);
  while (d.steps() < n) {
    d.step();
    const Sample got = sample(d);
    const Sample& want = ref[static_cast<std::size_t>(d.steps() - 1)];
    ASSERT_TRUE(got == want) << "step " << d.steps() << ": roll " << got.q(Roll) << " vs " << want.q(Roll)
                             << ", M_roll " << got.f(Roll) << " vs " << want.f(Roll);
  }
  if (born) {
    for (const auto& st : d.stations())
      if (std::find(ids_at_k.begin(), ids_at_k.end(), st.id) == ids_at_k.end()) born->push_back(st.id);
  }
}

}  // namespace

TEST(Checkpoint, ItemsRoundTripAndAReaderOutOfStepSaysWhere) {
  CheckpointWriter w;
  std::mt19937_64 g(42);
  g.discard(1000);
  w.tag("head");
  w.u64(7), w.i64(-3), w.f64(std::nextafter(0.1, 1.0)), w.boolean(true), w.str("a\0b");
  w.matrix(Eigen::Vector3d(1, NAN, -INFINITY));
  w.doubles({1.5, -2.5});
  w.engine(g);
  CheckpointReader r(w.bytes(), "mem");
  r.expect("head");
  EXPECT_EQ(r.u64(), 7u);
  EXPECT_EQ(r.i64(), -3);
  EXPECT_EQ(r.f64(), std::nextafter(0.1, 1.0));  // the bits, not a decimal rendering
  EXPECT_TRUE(r.boolean());
  EXPECT_EQ(r.str(), std::string("a"));
  Eigen::Vector3d v;
  r.matrix(v);
  EXPECT_EQ(v(0), 1.0);
  EXPECT_TRUE(std::isnan(v(1)));
  EXPECT_EQ(v(2), -INFINITY);
  EXPECT_EQ(r.doubles(), (std::vector<double>{1.5, -2.5}));
  std::mt19937_64 h;
  r.engine(h);
  EXPECT_EQ(h(), g());  // the generator continues where the saved one was
  EXPECT_TRUE(r.atEnd());
  // Reading past the end or the wrong type names the source and the byte.
  CheckpointReader r2(w.bytes(), "mem");
  try {
    r2.expect("body");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mem: corrupt or incompatible checkpoint: section 'head' where 'body'"),
              std::string::npos)
        << e.what();
  }
  CheckpointReader r3(w.bytes(), "mem");
  EXPECT_THROW(r3.f64(), InputError);  // a tag where a number was expected
  Eigen::Matrix3d m;
  CheckpointReader r4(w.bytes(), "mem");
  r4.expect("head");
  (void)r4.u64(), (void)r4.i64(), (void)r4.f64(), (void)r4.boolean(), (void)r4.str();
  EXPECT_THROW(r4.matrix(m), InputError);  // a 3x1 read as 3x3
}

TEST(Checkpoint, FileChecksRefuseMissingForeignTruncatedCorruptAndOtherVersions) {
  const auto dir = std::filesystem::temp_directory_path() / "ssfsrvm_ckpt_file_test";
  std::filesystem::create_directories(dir);
  CheckpointWriter w;
  w.tag("x");
  w.doubles(std::vector<double>(100, 3.25));
  const auto file = dir / "c.bin";
  writeCheckpointFile(file, w);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.bin.tmp"));
  CheckpointReader ok = readCheckpointFile(file);
  ok.expect("x");
  EXPECT_EQ(ok.doubles().size(), 100u);

  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto expectRefused = [&](const std::string& content, const std::string& message) {
    const auto f = dir / "bad.bin";
    std::ofstream(f, std::ios::binary) << content;
    try {
      (void)readCheckpointFile(f);
      ADD_FAILURE() << "no throw for " << message;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), f.string());
      EXPECT_NE(e.problem().find(message), std::string::npos) << e.what();
    }
  };
  expectRefused("hello, this is no checkpoint at all", "not an ssfsrvm checkpoint");
  expectRefused(bytes.substr(0, bytes.size() - 100), "truncated checkpoint");
  std::string other = bytes;
  other[8] = 99;  // the version field follows the 8-byte magic
  expectRefused(other, "checkpoint format version 99, this program reads version 1");
  std::string flipped = bytes;
  flipped[40] = static_cast<char>(flipped[40] ^ 1);
  expectRefused(flipped, "does not match its hash");
  try {
    (void)readCheckpointFile(dir / "none.bin");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.bin: no checkpoint there"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ShipCheckpoint, FlowStationsAtZeroSpeedResumeBitForBit) {
  const double dt = 0.01;
  std::size_t bytes = 0;
  expectBitwiseResume(defaultModel(), spec(0.0, 5, dt), flowFactory(dt), 4, 10, &bytes);
  EXPECT_GT(bytes, 5u * 1000u);  // five stations' surfaces (eta, phi) are in it
  std::cout << "checkpoint of 5 flow stations: " << bytes << " bytes\n";
}

TEST(ShipCheckpoint, FlowStationsAtForwardSpeedResumeBitForBitAcrossPlaneBirths) {
  // 3 m/s through planes about 3.0 / 8 m apart: a plane is born every 12 or 13 steps; saved at step
  // 10, planes are born (and sections re-given) after the restore.
  const double dt = 0.01;
  std::vector<long> born;
  expectBitwiseResume(defaultModel(), spec(3.0, 8, dt), flowFactory(dt), 10, 24, nullptr, &born);
  EXPECT_FALSE(born.empty()) << "no plane was born after the restore: the test does not cover births";
}

TEST(ShipCheckpoint, FlowStationsWithTheReferenceSolveResumeBitForBitAcrossPlaneBirths) {
  // The same with the fixed block and the reference path (numerics.boundary_reuse at speed): the checkpoint
  // carries each plane's reference section, and the restored planes precondition with the same factorisation.
  const double dt = 0.01;
  section::StationSpec st = flowSpec(dt);
  st.flow.domain.fs_fixed_from = 0.5 * 0.37 + 2 * st.flow.domain.fs_dx_near;
  st.flow.reference_solve = true;
  const StationFactory factory = [st](long id) {
    section::StationSpec s = st;
    s.seed = 7 + static_cast<std::uint64_t>(id);
    return section::makeFlowStation(s);
  };
  std::vector<long> born;
  expectBitwiseResume(defaultModel(), spec(3.0, 8, dt), factory, 10, 24, nullptr, &born);
  EXPECT_FALSE(born.empty()) << "no plane was born after the restore: the test does not cover births";
  // The path is taken: without it (the fixed block alone) the loads differ, at round-off.
  section::StationSpec block_only = st;
  block_only.flow.reference_solve = false;
  auto loadsAt24 = [&](const section::StationSpec& base) {
    ShipDriver d(defaultModel(), spec(3.0, 8, dt), [base](long id) {
      section::StationSpec s = base;
      s.seed = 7 + static_cast<std::uint64_t>(id);
      return section::makeFlowStation(s);
    });
    while (d.steps() < 24) d.step();
    return Eigen::Vector4d(d.fluidLoads());
  };
  const Eigen::Vector4d with = loadsAt24(st), without = loadsAt24(block_only);
  EXPECT_NE(with, without) << "the reference path was not used";
  EXPECT_LE((with - without).cwiseAbs().maxCoeff(), 1e-9 * without.cwiseAbs().maxCoeff());
}

TEST(ShipCheckpoint, QuasiStaticStationsAtForwardSpeedResumeBitForBit) {
  std::vector<long> born;
  expectBitwiseResume(defaultModel(), spec(3.0, 8, 0.02), quasiStaticFactory(), 5, 16, nullptr, &born);
  EXPECT_FALSE(born.empty());
}

TEST(ShipCheckpoint, ATruncatedOrRetypedStateIsAnInputErrorNeverACrash) {
  // Behind the file's hash a corrupted state should not come; if it does, the reader refuses it.
  const ShipModel m = defaultModel();
  const DriverSpec s = spec(0.0, 3, 0.02);
  ShipDriver d(m, s, quasiStaticFactory());
  d.step();
  CheckpointWriter w;
  d.save(w);
  const std::string& b = w.bytes();
  ShipDriver fresh(m, s, quasiStaticFactory());
  int refused = 0;
  for (std::size_t cut = 0; cut < b.size(); cut += std::max<std::size_t>(1, b.size() / 300)) {
    CheckpointReader r(b.substr(0, cut), "cut");
    try {
      fresh.restore(r);
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GE(refused, 290);  // every cut short of the end
  for (std::size_t at = 0; at < b.size(); at += std::max<std::size_t>(1, b.size() / 200)) {
    std::string x = b;
    x[at] = 'u';  // a type code (or a byte of a value) turned into "unsigned integer"
    CheckpointReader r(x, "typed");
    try {
      fresh.restore(r);
    } catch (const std::exception&) {
    }
  }
}

TEST(ShipCheckpoint, RestoreRefusesAnotherKindOfRun) {
  const ShipModel m = defaultModel();
  CheckpointWriter w;
  ShipDriver(m, spec(0.0, 4, 0.02), quasiStaticFactory()).save(w);
  ShipDriver other(m, spec(0.0, 4, 0.01), quasiStaticFactory());
  CheckpointReader r(w.bytes(), "c.bin");
  try {
    other.restore(r);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.bin: corrupt or incompatible checkpoint: a run with dt = 0.02 s"),
              std::string::npos)
        << e.what();
  }
}

namespace {

// A station double: hydrostatic nothing, constant added mass; NaN loads from `nan_at` on, a throw
// in advance from `throw_at` on, `blobs` blobs. No save(): the default refuses.
struct FaultyStation : section::StationModel {
  double nan_at = 1e9, throw_at = 1e9;
  std::size_t blobs = 0;
  void setSection(const std::vector<section::Contour>&, section::cplx) override {}
  section::SectionLoads loads(double t, const section::Kinematics& k) override {
    section::SectionLoads l;
    l.added_mass = section::Mat3d::Identity() * 10.0;
    l.rest = -1e4 * k.x;  // a spring per DOF
    if (t >= nan_at) l.rest(1) = NAN;
    return l;
  }
  void advance(double t, double dt, const section::StepMotion&) override {
    if (t + dt >= throw_at) throw std::runtime_error("the station's own failure");
  }
  section::StationView view() const override { return {}; }
  std::size_t blobCount() const override { return blobs; }
};

StationFactory faulty(long plane, double nan_at, double throw_at = 1e9, std::size_t blobs = 0) {
  return [=](long id) {
    auto s = std::make_unique<FaultyStation>();
    if (id == plane) s->nan_at = nan_at, s->throw_at = throw_at, s->blobs = blobs;
    return s;
  };
}

}  // namespace

TEST(ShipFaults, NanLoadsAtStepThreeNameThePlaneTheStepAndTheTime) {
  const double dt = 0.01;
  ShipDriver d(defaultModel(), spec(0.0, 5, dt), faulty(2, 3 * dt - 1e-12));
  d.step();
  d.step();
  try {
    d.step();
    FAIL() << "no fault";
  } catch (const NumericalFault& f) {
    EXPECT_EQ(f.plane(), 2);
    EXPECT_EQ(f.step(), 3);
    EXPECT_NEAR(f.time(), 3 * dt, 1e-12);
    EXPECT_FALSE(f.suggestion().empty());
    const std::string m = f.what();
    EXPECT_NE(m.find("numerical fault at step 3, t = 0.03 s, station plane 2: non-finite section loads"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("try: reduce numerics.dt"), std::string::npos) << m;
  }
}

TEST(ShipFaults, AStationThatThrowsInsideTheParallelLoopIsNamed) {
  const double dt = 0.01;
  ShipDriver d(defaultModel(), spec(0.0, 5, dt), faulty(4, 1e9, 2 * dt - 1e-12));
  d.step();
  try {
    d.step();
    FAIL() << "no throw";
  } catch (const NumericalFault&) {
    FAIL() << "not a numerical fault";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("station plane 4, step 2, t = 0.02 s: the station's own failure"),
              std::string::npos)
        << e.what();
  }
}

TEST(ShipFaults, ABlobCountAboveTheCeilingIsAFault) {
  DriverSpec s = spec(0.0, 5, 0.01);
  s.max_blobs = 100;
  ShipDriver d(defaultModel(), s, faulty(1, 1e9, 1e9, 101));
  try {
    d.step();
    FAIL() << "no fault";
  } catch (const NumericalFault& f) {
    EXPECT_EQ(f.plane(), 1);
    EXPECT_EQ(f.step(), 1);
    EXPECT_NE(std::string(f.what()).find("101 vortex blobs, above numerics.max_blobs = 100"), std::string::npos)
        << f.what();
  }
  s.max_blobs = 101;  // at the ceiling: fine
  ShipDriver ok(defaultModel(), s, faulty(1, 1e9, 1e9, 101));
  EXPECT_NO_THROW(ok.step());
}

TEST(ShipFaults, AStationModelWithoutCheckpointSupportSaysSo) {
  ShipDriver d(defaultModel(), spec(0.0, 3, 0.01), faulty(-1, 1e9));
  CheckpointWriter w;
  try {
    d.save(w);
    FAIL() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("this station model cannot be checkpointed"), std::string::npos);
  }
}

TEST(ShipFaults, ATimeStepAboveTheFreeSurfaceStabilityLimitIsRefusedWithTheLimit) {
  // fs_dx_near = beam / 12 = 0.0308 m: limit 2 sqrt(dx / g) = 0.1121 s.
  const section::StationSpec st = flowSpec(0.12);
  try {
    (void)section::makeFlowStation(st);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "numerics.dt");
    EXPECT_NE(e.problem().find("dt = 0.12 s is above the stability limit 0.1121 s"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)section::makeFlowStation(flowSpec(0.11)));
}

TEST(ShipFaults, TheFlowSectionsBoundarySystemsAreWellConditioned) {
  // The check's threshold (1e-12) against what a real section gives: far above it.
  const ShipModel m = defaultModel();
  ShipDriver d(m, spec(0.0, 5, 0.01), quasiStaticFactory());
  for (const auto& s : d.stations()) {
    section::DomainSpec ds = flowSpec(0.01).flow.domain;
    ASSERT_FALSE(s.section.empty());
    const section::CauchySolver solver(section::buildDomain(&s.section.front(), ds));
    EXPECT_GT(solver.reciprocalCondition(), 1e3 * section::CauchySolver::kMinRcond);
    std::cout << "plane " << s.id << ": rcond " << solver.reciprocalCondition() << " (" << solver.unknowns()
              << " unknowns)\n";
  }
}
