// `ssfsrvm run CASE.toml --out DIR`: a ship run (solver/cases/ship_case.hpp) on the worker-thread
// runner, the same code the GUI runs. Writes DIR/traces.csv as it goes (flushed every line),
// DIR/checkpoint.bin every numerics.checkpoint_every seconds of simulated time and DIR/summary.json at
// the end; SIGTERM or Ctrl-C stop it after the step under way and still write a checkpoint and the
// summary (status "stopped"); SIGUSR1 writes a checkpoint and goes on. `ssfsrvm run --resume DIR [--set numerics.t_end=...]` continues from
// DIR/checkpoint.bin (the case is inside it). A numerical fault stops the run with status "failed",
// the diagnostic on stderr and in the summary, a checkpoint of the last good step and exit code 3.
// Progress with ETA on stderr.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <fmt/format.h>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "app/cli/commands.hpp"
#include "app/cli/placement.hpp"
#include "solver/cases/runner.hpp"
#include "solver/cases/ship_case.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_checkpoint{false};
extern "C" void onSignal(int s) { g_signal = s; }
extern "C" void onCheckpointSignal(int) { g_checkpoint = true; }

struct RunCliOptions {
  cases::ShipCase ship;
  cases::ParamTable table;
  std::string out, resume;
  std::optional<cases::RunCheckpoint> checkpoint;
  bool has_case = false;
  bool quiet = false, print_template = false;
};

}  // namespace

void addRunCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "run", "Free roll (sway-heave-roll-pitch) of a hull through earth-fixed station planes: traces.csv, summary.json");
  static RunCliOptions o;
  cases::declareShipCase(o.table, o.ship);
  // The file first, --set after it: option callbacks run in the order they are declared.
  cmd->add_option_function<std::string>(
      "case",
      [](const std::string& file) {
        o.has_case = true;
        o.table.loadFile(file);
      },
      "Case file (TOML): [hull] [condition] [fluid] [bilge_keel] [stations] [motion] [initial] [numerics] [output]");
  // Before --set: the checkpoint's parameters first, then the overrides.
  cmd->add_option_function<std::string>(
      "--resume",
      [](const std::string& dir) {
        o.resume = dir;
        o.checkpoint = cases::readRunCheckpoint(std::filesystem::path(dir) / "checkpoint.bin");
        cases::loadCheckpointParameters(*o.checkpoint, o.table);
      },
      "Continue the run whose output directory is DIR from DIR/checkpoint.bin (the case is read from it; --set "
      "numerics.t_end=... runs it further); output to DIR unless --out is given");
  cmd->add_option_function<std::vector<std::string>>(
      "--set",
      [](const std::vector<std::string>& items) {
        for (const auto& s : items) o.table.assign(s);
      },
      "Override any key: --set key=value (e.g. numerics.t_end=20). Repeatable");
  cmd->add_option("--out", o.out, "Output directory (created)");
  cmd->add_flag("--quiet", o.quiet, "No progress line");
  cmd->add_flag("--template", o.print_template, "Print every key of a run case (documented TOML) and exit");
  run = [] {
    if (o.print_template) {
      std::cout << o.table.toToml();
      return 0;
    }
    if (o.checkpoint && o.has_case)
      throw InputError("--resume", "give a case file or --resume DIR, not both (the case is in the checkpoint)");
    if (o.checkpoint && o.out.empty()) o.out = o.resume;
    if (o.out.empty()) throw InputError("--out", "give the output directory");
    if (o.checkpoint) cases::checkResumeChanges(*o.checkpoint, o.table);
    cases::recordParameters(o.table, o.ship);
    cases::RunPlacement placement = runPlacement();
    // Spread over processes: a signal asks for a stop that all agree on after the same step.
    if (placement.share) placement.stop = std::make_shared<std::atomic<bool>>(false);
    const bool lead = placement.writes_traces;  // the process that reports (rank 0 under MPI)
    // InputErrors surface here, before the worker starts.
    std::unique_ptr<cases::Simulation<cases::RunSnapshot>> sim;
    try {
      sim = o.checkpoint ? cases::resumeShipRun(o.ship, *o.checkpoint, o.out, placement)
                         : cases::makeShipRun(o.ship, o.out, placement);
    } catch (const NumericalFault& f) {  // before the first step: the case's initial state is the input at fault
      throw InputError("the initial state", f.what());
    }
    if (o.checkpoint && lead && !o.quiet)
      std::cerr << fmt::format("ssfsrvm: resuming {} at step {}, t = {:.6g} s\n", o.checkpoint->file.string(),
                               o.checkpoint->step, o.checkpoint->t);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGINT, onSignal);
    std::signal(SIGUSR1, onCheckpointSignal);  // a checkpoint now, the run goes on
    const bool tty = isatty(2) != 0;
    int code = 0;
    {
      cases::Runner<cases::RunSnapshot> runner;
      runner.start(std::move(sim));
      auto last = std::chrono::steady_clock::now() - std::chrono::hours(1);
      while (true) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const auto state = runner.state();
        const bool done = state == cases::RunState::Finished || state == cases::RunState::Failed;
        if (g_checkpoint.exchange(false))
          runner.post([](cases::Simulation<cases::RunSnapshot>& s) { s.checkpoint(); });  // between two steps
        if (g_signal != 0 && placement.stop && !done) {
          if (!placement.stop->exchange(true) && lead)
            std::cerr << (tty ? "\n" : "") << fmt::format("ssfsrvm: signal {}: stopping after the step every process has reached\n",
                                                          g_signal.load());
          code = 128 + g_signal;
          continue;  // the run ends itself (finished) after the agreed step
        }
        if (g_signal != 0 && !placement.stop) {
          runner.stop();
          std::cerr << (tty ? "\n" : "") << fmt::format("ssfsrvm: stopped by signal {}; traces kept up to the last step\n",
                                                        g_signal.load());
          code = 128 + g_signal;
          break;
        }
        const auto now = std::chrono::steady_clock::now();
        if (lead && !o.quiet && (done || now - last > std::chrono::seconds(tty ? 1 : 10))) {
          last = now;
          if (auto s = runner.latest()) std::cerr << s->status << (tty ? "\r" : "\n") << std::flush;
        }
        if (done) {
          if (lead && tty && !o.quiet) std::cerr << "\n";
          if (state == cases::RunState::Failed) {
            // A numerical fault: exit 3; bad input found while running (a section the flow refuses): 2.
            code = 1;
            try {
              if (auto f = runner.failure()) std::rethrow_exception(f);
            } catch (const NumericalFault&) {
              code = 3;
            } catch (const InputError&) {
              code = 2;
            } catch (...) {
            }
            std::cerr << "ssfsrvm: the run failed: " << runner.error()
                      << (code == 3 ? fmt::format(" (traces and a checkpoint of the last good step kept in {})", o.out)
                                    : std::string())
                      << "\n";
          }
          break;
        }
      }
    }  // the runner and the run go here: the summary is written
    if (lead) std::cout << fmt::format("wrote {0}/traces.csv and {0}/summary.json\n", o.out);
    return code;
  };
}

}  // namespace ssfsrvm::app
