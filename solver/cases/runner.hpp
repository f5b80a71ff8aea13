#pragma once
// Runs a simulation on a worker thread (the physics thread) while a GUI or a command line reads
// its results. The simulation publishes renderer-neutral snapshots at step boundaries; readers
// take the latest under a short lock (a shared_ptr copy) and draw without one. Commands (pause,
// resume, stop, or edits) are queued and applied between steps, so the reader never steps the
// solver and the solver never waits for the reader.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace ssfsrvm::cases {

// What the runner needs from a simulation. Snapshot is any copyable, renderer-neutral struct.
template <class Snapshot>
class Simulation {
public:
  virtual ~Simulation() = default;
  virtual void step() = 0;                  // advance one time step
  virtual bool finished() const = 0;        // the run has reached its end
  virtual Snapshot snapshot() const = 0;    // the state after the last step, for readers
  virtual void checkpoint() {}              // save the state now where the simulation keeps one (post() it)
};

enum class RunState { Idle, Running, Paused, Finished, Stopped, Failed };

template <class Snapshot>
class Runner {
public:
  using Edit = std::function<void(Simulation<Snapshot>&)>;

  ~Runner() { stop(); }

  // Starts the worker on `sim`; a previous run is stopped first.
  void start(std::unique_ptr<Simulation<Snapshot>> sim) {
    stop();
    sim_ = std::move(sim);
    publish(sim_->snapshot());
    state_ = RunState::Running;
    stop_requested_ = false;
    worker_ = std::thread([this] { loop(); });
  }

  void pause() { post([this](Simulation<Snapshot>&) { paused_ = true; }); }
  void resume() {
    post([this](Simulation<Snapshot>&) { paused_ = false; });
  }
  // Asks the worker to stop after the step under way and returns at once (a GUI must not wait for
  // a step); state() becomes Stopped when it has.
  void requestStop() {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      stop_requested_ = true;
    }
    wake_.notify_all();
  }
  // Stops after the step under way and joins the worker.
  void stop() {
    requestStop();
    if (worker_.joinable()) worker_.join();
  }
  // An edit applied between steps, on the worker thread.
  void post(Edit edit) {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      edits_.push_back(std::move(edit));
    }
    wake_.notify_all();
  }

  // The latest snapshot (null before start); a copy of a pointer under a short lock.
  std::shared_ptr<const Snapshot> latest() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  RunState state() const { return state_; }
  std::string error() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return error_;
  }
  long steps() const { return steps_; }
  // The exception that failed the run (null unless state() is Failed): rethrow it to tell a
  // NumericalFault from an InputError or an internal error.
  std::exception_ptr failure() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return failure_;
  }

private:
  void publish(Snapshot s) {
    auto p = std::make_shared<const Snapshot>(std::move(s));
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(p);
  }

  void loop() {
    try {
      while (true) {
        std::deque<Edit> edits;
        {
          std::unique_lock<std::mutex> lock(queue_mutex_);
          // Sleep while paused and nothing is asked of us.
          wake_.wait(lock, [this] { return stop_requested_ || !edits_.empty() || !paused_; });
          if (stop_requested_) { state_ = RunState::Stopped; return; }
          edits.swap(edits_);
        }
        for (auto& e : edits) e(*sim_);
        if (paused_) {
          state_ = RunState::Paused;
          publish(sim_->snapshot());  // edits made while paused are visible
          continue;
        }
        if (sim_->finished()) { state_ = RunState::Finished; return; }
        state_ = RunState::Running;
        sim_->step();
        ++steps_;
        publish(sim_->snapshot());
      }
    } catch (const std::exception& e) {
      {
        std::lock_guard<std::mutex> lock(snapshot_mutex_);
        error_ = e.what();
        failure_ = std::current_exception();
      }
      state_ = RunState::Failed;
    }
  }

  std::unique_ptr<Simulation<Snapshot>> sim_;
  std::thread worker_;
  mutable std::mutex snapshot_mutex_;
  std::shared_ptr<const Snapshot> snapshot_;
  std::string error_;
  std::exception_ptr failure_;
  std::mutex queue_mutex_;
  std::condition_variable wake_;
  std::deque<Edit> edits_;
  bool stop_requested_ = false;   // guarded by queue_mutex_
  std::atomic<bool> paused_{false};  // written by the worker (edits), read in the wait predicate
  std::atomic<RunState> state_{RunState::Idle};
  std::atomic<long> steps_{0};
};

}  // namespace ssfsrvm::cases
