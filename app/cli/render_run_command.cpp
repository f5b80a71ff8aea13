// `ssfsrvm render-run CASE.toml --every 0.1 --out DIR`: a ship run drawn while it goes, the
// workbench's panels rendered off screen (OSMesa) as PNG frames. The drawing code is the
// workbench's own (app/workbench, the same pixels as its window), so this command hands over to the
// `ssfsrvm-workbench` program beside this one in --headless mode rather than linking ImGui here.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <unistd.h>
#include <vector>

#include "app/cli/commands.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

namespace {

struct RenderRunOptions {
  std::string case_file, out, overlay, size = "1280x800";
  double every = 0.1;
  std::vector<std::string> sets;
};

std::filesystem::path siblingProgram(const char* name) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("render-run", "cannot find where this program is installed (/proc/self/exe)");
  return self.parent_path() / name;
}

}  // namespace

void addRenderRunCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "render-run",
      "Run a case and write the workbench's panels as PNG frames while it runs (no display needed): "
      "frame_*.png (whole window), section_*.png, traces_*.png, final.png and traces.csv in --out");
  static RenderRunOptions o;
  cmd->add_option("case", o.case_file, "Run case file (TOML), as for `ssfsrvm run`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o.out, "Output directory")->required();
  cmd->add_option("--every", o.every, "Seconds of simulated time between frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--set", o.sets, "Override a case parameter: --set key=value (repeatable)");
  cmd->add_option("--overlay", o.overlay, "Experiment CSV drawn in the roll plot");
  cmd->add_option("--size", o.size, "Image size WxH")->capture_default_str();
  cmd->callback([&run] {
    run = []() -> int {
      const auto exe = siblingProgram("ssfsrvm-workbench");
      if (!std::filesystem::exists(exe))
        throw InputError("render-run", fmt::format("{} is not built (it needs GLFW and ImGui: scripts/setup.sh "
                                                   "installs them; SSFSRVM_BUILD_WORKBENCH=ON)", exe.string()));
      std::vector<std::string> args{exe.string(), "--headless", "--case", o.case_file, "--every",
                                    fmt::format("{}", o.every), "--out", o.out, "--size", o.size};
      for (const auto& s : o.sets) args.insert(args.end(), {"--case-set", s});
      if (!o.overlay.empty()) args.insert(args.end(), {"--overlay", o.overlay});
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());  // returns only on failure; exit codes are the workbench's (0, 1, 2)
      throw InputError("render-run", fmt::format("cannot start {}: {}", exe.string(), std::strerror(errno)));
    };
  });
}

}  // namespace ssfsrvm::app
