#!/usr/bin/env bash
# Runs the libFuzzer targets for a given time each and keeps what they find.
#   scripts/fuzz.sh [SECONDS] [case_file|mesh ...]     (default: 600 s, both targets)
# Builds the `fuzz` preset (clang, ASan + UBSan). New corpus entries go to build/fuzz/corpus/<target>;
# The preset adds -Wno-pass-failed: under ASan clang cannot vectorise the `omp simd` loops of solver/fast,
# which is expected there and no reason to stop a fuzz build.
# Leak detection is off: libassimp leaks on some malformed files, which is not ours to fix.
# A crash input is written to build/fuzz/crash-*: copy it into tests/fuzz/corpus/<target>/ once fixed,
# and the ctest replay keeps it as a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(case_file mesh)
# The fuzz preset builds with clang: its sanitizer runtimes and OpenMP are Debian packages too.
need=()
for p in clang libclang-rt-14-dev libomp-dev; do
  [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" == "install ok installed" ]] || need+=("$p")
done
if ((${#need[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
scripts/setup.sh >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}  # see the note on libassimp above
cmake --preset fuzz >/dev/null
# Only the fuzz drivers (and what they link): the rest of the tree is not needed to fuzz.
cmake --build --preset fuzz --target "${targets[@]/#/fuzz_}"
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t
  mkdir -p "$work"
  echo "fuzz: $t for ${seconds}s"
  (cd build/fuzz && ./bin/fuzz_"$t" -max_total_time="$seconds" -max_len=8192 -print_final_stats=1 \
      -detect_leaks=0 -artifact_prefix=crash-"$t"- "../../$work" "../../tests/fuzz/corpus/$t")
done
