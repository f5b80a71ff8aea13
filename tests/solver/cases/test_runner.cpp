// The worker-thread runner: snapshots at step boundaries, commands between steps, no data race
// (this test also runs under ThreadSanitizer in the tsan preset).
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "solver/cases/runner.hpp"

using namespace ssfsrvm::cases;
using namespace std::chrono_literals;

namespace {

struct Snap {
  long step = 0;
  double t = 0, x = 0;
  double gain = 0;
};

// A decaying oscillator stepped by symplectic Euler; each step takes a little real time so that
// the reader really runs alongside it.
class Oscillator : public Simulation<Snap> {
public:
  explicit Oscillator(long steps, std::chrono::microseconds cost = 200us) : end_(steps), cost_(cost) {}
  void step() override {
    std::this_thread::sleep_for(cost_);
    v_ += dt_ * (-gain_ * x_ - 0.1 * v_);
    x_ += dt_ * v_;
    t_ += dt_;
    ++n_;
    if (fail_at_ > 0 && n_ == fail_at_) throw std::runtime_error("blow-up at step " + std::to_string(n_));
  }
  bool finished() const override { return n_ >= end_; }
  Snap snapshot() const override { return {n_, t_, x_, gain_}; }
  void setGain(double g) { gain_ = g; }
  long fail_at_ = 0;

private:
  long end_, n_ = 0;
  std::chrono::microseconds cost_;
  double t_ = 0, x_ = 1, v_ = 0, dt_ = 0.01, gain_ = 4.0;
};

template <class F>
bool waitFor(F done, std::chrono::milliseconds limit = 5000ms) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

}  // namespace

TEST(Runner, RunsToTheEndAndPublishesEveryStep) {
  Runner<Snap> r;
  r.start(std::make_unique<Oscillator>(200));
  long last_seen = -1;
  bool monotone = true;
  ASSERT_TRUE(waitFor([&] {
    const auto s = r.latest();
    if (s->step < last_seen) monotone = false;
    last_seen = s->step;
    return r.state() == RunState::Finished;
  }));
  EXPECT_TRUE(monotone);
  EXPECT_EQ(r.latest()->step, 200);
  EXPECT_EQ(r.steps(), 200);
}

TEST(Runner, PauseAndStopRespondWithinOneStep) {
  Runner<Snap> r;
  r.start(std::make_unique<Oscillator>(1000000));
  ASSERT_TRUE(waitFor([&] { return r.latest()->step > 10; }));
  r.pause();
  ASSERT_TRUE(waitFor([&] { return r.state() == RunState::Paused; }));
  const long at_pause = r.steps();
  std::this_thread::sleep_for(20ms);  // a hundred step costs: nothing may happen while paused
  EXPECT_EQ(r.steps(), at_pause);
  r.resume();
  ASSERT_TRUE(waitFor([&] { return r.steps() > at_pause + 5; }));
  const long before_stop = r.steps();
  r.stop();  // returns after the step under way
  EXPECT_LE(r.steps(), before_stop + 1);
  EXPECT_EQ(r.state(), RunState::Stopped);
}

TEST(Runner, EditsAreAppliedBetweenSteps) {
  Runner<Snap> r;
  r.start(std::make_unique<Oscillator>(1000000));
  r.pause();
  ASSERT_TRUE(waitFor([&] { return r.state() == RunState::Paused; }));
  r.post([](Simulation<Snap>& s) { static_cast<Oscillator&>(s).setGain(9.0); });
  ASSERT_TRUE(waitFor([&] { return r.latest()->gain == 9.0; }));  // visible while still paused
  r.stop();
}

TEST(Runner, AFailingStepStopsTheRunAndKeepsItsMessage) {
  Runner<Snap> r;
  auto sim = std::make_unique<Oscillator>(1000);
  sim->fail_at_ = 50;
  r.start(std::move(sim));
  ASSERT_TRUE(waitFor([&] { return r.state() == RunState::Failed; }));
  EXPECT_EQ(r.error(), "blow-up at step 50");
  EXPECT_EQ(r.latest()->step, 49);  // the last good step stays readable
}

TEST(Runner, RequestStopReturnsBeforeTheStepUnderWayEnds) {
  // Steps of 300 ms: a GUI asking to stop must not wait for one to finish.
  Runner<Snap> r;
  r.start(std::make_unique<Oscillator>(1000, 300ms));
  ASSERT_TRUE(waitFor([&] { return r.steps() >= 1; }));
  const auto asked = std::chrono::steady_clock::now();
  r.requestStop();
  EXPECT_LT(std::chrono::steady_clock::now() - asked, 100ms);
  ASSERT_TRUE(waitFor([&] { return r.state() == RunState::Stopped; }, 2000ms));
  const long at_stop = r.steps();
  std::this_thread::sleep_for(400ms);
  EXPECT_EQ(r.steps(), at_stop);
  r.stop();  // joins; a second stop is harmless
}
