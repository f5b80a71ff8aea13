#!/usr/bin/env bash
# Strong scaling of the stations over MPI ranks (issue 11): the same many-station case at 1 and 2
# ranks (one OpenMP thread each), side by side in one invocation; prints both JSON lines and the
# speed-up, parallel efficiency and the decomposition used for the 16-64 rank estimate in
# bench/README.md.
#   bench/mpi/strong_scaling.sh [BUILD_DIR] [bench options: --stations 48 --steps 60 --speed 0 --panels 80]
# mpirun flags: MPIRUN_FLAGS (default: one node, shared-memory transport, oversubscription allowed,
# no binding; e.g. MPIRUN_FLAGS="--mca btl self,tcp --mca btl_tcp_if_include lo" for TCP on loopback).
set -euo pipefail
build=${1:-build/release}
shift || true
exe="$build/bin/bench_mpi_stations"
[[ -x "$exe" ]] || { echo "strong_scaling.sh: no $exe (configure with SSFSRVM_MPI=ON, build bench_mpi_stations)" >&2; exit 2; }
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
flags=${MPIRUN_FLAGS:---oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
# shellcheck disable=SC2086
one=$(mpirun $flags -np 1 "$exe" "$@")
# shellcheck disable=SC2086
two=$(mpirun $flags -np 2 "$exe" "$@")
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
echo "$one"
echo "$two"
python3 - "$one" "$two" <<'PY'
import json, math, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
t1, t2 = a["step_ms"], b["step_ms"]
n = a["stations"]
x2 = b["allgather_us"] / 1e3          # ms, the pure communication per step at 2 ranks
# T(p) = S + W ceil(n/p)/n + X(p): S serial (replicated on every rank), W the station work.
w = 2 * (t1 - t2 + x2)
s = t1 - w
print(f"stations {n}, {a['steps']} steps: 1 rank {t1:.2f} ms/step, 2 ranks {t2:.2f} ms/step")
print(f"speed-up {t1 / t2:.3f}, parallel efficiency {t1 / (2 * t2):.3f}")
print(f"per-station cost {w / n:.3f} ms/step (1 rank: {t1 / n:.3f} ms incl. serial part)")
print(f"serial part S {s:.3f} ms/step ({100 * s / t1:.1f} %), exchange at 2 ranks {b['exchange_ms_per_step']:.3f} ms/step "
      f"(incl. waiting), all-gather alone {b['allgather_us']:.1f} us, {b['bytes_per_exchange']:.0f} bytes")
if w <= 0:
    print("the 2-rank run was not faster than the station work allows: the machine was too loaded to separate "
          "serial and station parts (see the load average)")
print(f"same final roll: {'yes' if a['final_roll'] == b['final_roll'] else 'NO'} ({a['final_roll']}, {b['final_roll']})")
PY
