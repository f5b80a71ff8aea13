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
# The same at 2 stations (1 rank): the per-step cost that does not grow with the stations.
# shellcheck disable=SC2086
few=$(mpirun $flags -np 1 "$exe" "$@" --stations 2)
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
echo "$one"
echo "$two"
echo "$few"
python3 - "$one" "$two" "$few" <<'PY'
import json, math, sys
a, b, f = (json.loads(x) for x in sys.argv[1:4])
# Medians of the per-step times (robust against other work on the machine); the means are above.
t1, t2, tf = a["step_ms_median"], b["step_ms_median"], f["step_ms_median"]
n, nf = a["planes"], f["planes"]  # active planes (forward speed: hull stations and wake planes)
# T(p) = S + c ceil(n/p) + X(p): S the part every rank repeats, c one station's step, X the exchange;
# c and S from CPU times (1 rank, 48 and 2 planes): the work itself, not what the scheduler gave it.
cf = f["cpu_ms_per_step"]
c = (a["cpu_ms_per_step"] - cf) / (n - nf)
s = max(0.0, cf - nf * c)  # noise (and cache effects of many planes) can make it negative: it is small
print(f"stations {a['stations']} ({n} active planes), {a['steps']} steps: 1 rank {t1:.2f} ms/step, 2 ranks {t2:.2f} ms/step")
print(f"speed-up {t1 / t2:.3f}, parallel efficiency {t1 / (2 * t2):.3f}")
c1, c2 = a["cpu_ms_per_step"], b["cpu_ms_per_step"]
print(f"CPU time per step (busiest rank): 1 rank {c1:.2f} ms, 2 ranks {c2:.2f} ms: CPU-time efficiency {c1 / (2 * c2):.3f} "
      "(the split of the work, without the time other processes took from the ranks)")
print(f"per-station cost {c:.3f} ms/step; the rest of a step {s:.3f} ms ({100 * s / t1:.1f} % at 1 rank)")
print(f"exchange at 2 ranks {b['exchange_ms_per_step']:.3f} ms/step (packing, all-gather, waiting for the other rank); "
      f"the all-gather alone {b['allgather_us']:.1f} us for {b['bytes_per_exchange']:.0f} bytes")
model1 = s + c * n
model2 = s + c * math.ceil(n / 2) + b["allgather_us"] / 1e3
print(f"model (CPU-time figures): 1 rank {model1:.2f} ms/step, 2 ranks {model2:.2f} ms/step: expected efficiency "
      f"{model1 / (2 * model2):.3f} on 2 free cores")
for m in sorted({n, 128}):
    tm = s + c * m  # one rank, m stations
    for p in (16, 32, 64):
        # A cluster network: ~2 us per all-gather stage (log2 p stages), ~5 GB/s per link.
        x = 2e-3 * math.ceil(math.log2(p)) + m * 120 / 5e9 * 1e3
        tp = s + c * math.ceil(m / p) + x
        print(f"  on paper, {m} stations, {p} ranks: {tp:.3f} ms/step (all-gather {1e3 * x:.0f} us of {m * 120} bytes), "
              f"speed-up {tm / tp:.1f}, efficiency {tm / (p * tp):.2f}")
print(f"same final roll: {'yes' if a['final_roll'] == b['final_roll'] else 'NO'} ({a['final_roll']}, {b['final_roll']})")
PY
