#!/usr/bin/env bash
# Master overhead beside fmpy (docs/coupling.md "Benchmarks through the master"): the same
# FMUs over the same communication steps, coupled by `metachron run` and by fmpy's Python
# loop (examples/fmpy/overhead.py: FMU2Slave doStep/getReal/setReal in the same
# Gauss-Seidel exchange), in one run, for
#   - the oscillator pair (Oscillator + Damper, examples/scenarios/oscillator-damper.toml,
#     10 s in steps of 1 ms: 10,000 steps);
#   - one cilium (Filament + Rft, examples/scenarios/cilia-beat.toml, 20 beat cycles of 200
#     steps: 4,000 steps);
#   - the row of 8 cilia (FilamentRow8 + RftRow8, examples/scenarios/cilia-row8.toml, 5
#     cycles: 1,000 steps).
# Nothing is recorded but the first and last row (output.every), so that both loops do the
# exchange and nothing else. Each loop runs REPEAT times (default 5) and the fastest counts.
# Prints per case: the time per step of each, metachron's master share (summary.json:
# master_seconds / loop_seconds), the Python loop's own time (its loop minus the time metachron
# measured inside the same FMU calls), the Real values set and read per step, and the master's
# time per value moved beside a memory copy of float64 values (numpy, 8 MB).
#
#   scripts/master-overhead.sh [OUT]      (default OUT: target/master-overhead)
#
# Needs `cargo build --release -p metachron`, `cargo xtask fmu` and the venv of tests/run.sh
# (.venv, with the pinned fmpy).
set -euo pipefail
cd "$(dirname "$0")/.."

out="${1:-target/master-overhead}"
repeat="${REPEAT:-5}"
metachron=target/release/metachron
python=.venv/bin/python
for f in "$metachron" "$python" target/fmu/Oscillator.fmu target/fmu/Damper.fmu target/fmu/Filament.fmu target/fmu/Rft.fmu \
  target/fmu/FilamentRow8.fmu target/fmu/RftRow8.fmu; do
  if [ ! -e "$f" ]; then
    echo "master-overhead: $f missing; run \`cargo build --release -p metachron && cargo xtask fmu\` and tests/run.sh's venv step" >&2
    exit 1
  fi
done
rm -rf "$out"
mkdir -p "$out"

fmu="$PWD/target/fmu"
cat > "$out/oscillator.toml" <<EOF
# written by scripts/master-overhead.sh: examples/scenarios/oscillator-damper.toml, recording one column
name = "overhead-oscillator"
stop_time = 10.0
step = 1e-3
[coupling]
algorithm = "gauss-seidel"
order = ["oscillator", "damper"]
[[fmu]]
name = "oscillator"
path = "$fmu/Oscillator.fmu"
parameters = { m = 1.0, k = 4.0, x0 = 1.0, v0 = 0.0 }
[[fmu]]
name = "damper"
path = "$fmu/Damper.fmu"
parameters = { c = 0.5 }
[output]
variables = ["oscillator.x"]
every = 100000000
EOF
cat > "$out/cilium.toml" <<EOF
# written by scripts/master-overhead.sh: examples/scenarios/cilia-beat.toml for 20 cycles, recording one column
name = "overhead-cilium"
stop_time = 1.4285714285714286
step = 3.5714285714285714e-4
[coupling]
algorithm = "gauss-seidel"
order = ["cilia", "fluid"]
[[fmu]]
name = "cilia"
path = "$fmu/Filament.fmu"
[[fmu]]
name = "fluid"
path = "$fmu/Rft.fmu"
[output]
variables = ["fluid.flux_y"]
every = 100000000
EOF
cat > "$out/row8.toml" <<EOF
# written by scripts/master-overhead.sh: examples/scenarios/cilia-row8.toml, recording one column
name = "overhead-row8"
stop_time = 0.35714285714285715
step = 3.5714285714285714e-4
[coupling]
algorithm = "gauss-seidel"
order = ["cilia", "fluid"]
[[fmu]]
name = "cilia"
path = "$fmu/FilamentRow8.fmu"
[[fmu]]
name = "fluid"
path = "$fmu/RftRow8.fmu"
[output]
variables = ["fluid.flux_y"]
every = 100000000
EOF

for case in oscillator cilium row8; do
  for r in $(seq "$repeat"); do
    "$metachron" run "$out/$case.toml" --out "$out/$case-metachron-$r" --quiet 2> /dev/null
  done
  "$python" examples/fmpy/overhead.py "$out/$case.toml" --repeat "$repeat" > "$out/$case-fmpy.json"
done

"$python" - "$out" "$repeat" <<'EOF'
import json, sys, time
import numpy as np

out, repeat = sys.argv[1], int(sys.argv[2])
a = np.random.default_rng(0).random(1 << 20)
b = np.empty_like(a)
best = min(
    (lambda t0: (np.copyto(b, a), time.perf_counter() - t0)[1])(time.perf_counter())
    for _ in range(50)
)
copy_ns = best / a.size * 1e9
print("case        steps | metachron   master (share)        | fmpy loop   Python part (share) | fmpy/metachron | values per step | master per value")
for case in ("oscillator", "cilium", "row8"):
    runs = [json.load(open("%s/%s-metachron-%d/summary.json" % (out, case, r))) for r in range(1, repeat + 1)]
    m = min(runs, key=lambda s: s["loop_seconds"])
    assert m["completed"], m["error"]
    f = json.load(open("%s/%s-fmpy.json" % (out, case)))
    assert f["steps"] == m["steps"], (f["steps"], m["steps"])
    n = m["steps"]
    fmu_time = sum(i["seconds"] for i in m["instances"])
    per = m["loop_seconds"] / n
    master = m["master_seconds"] / n
    fmpy = f["loop_seconds"] / n
    python = f["loop_seconds"] - fmu_time
    values = f["set_per_step"] + f["get_per_step"]
    print("%-10s %6d | %7.2f us  %6.3f us (%5.2f %%) | %7.2f us  %7.2f us (%5.1f %%) | %6.1f | %4.0f set + %4.0f read | %.2f ns" % (
        case, n, per * 1e6, master * 1e6, 100 * m["master_seconds"] / m["loop_seconds"],
        fmpy * 1e6, python / n * 1e6, 100 * python / f["loop_seconds"], fmpy / per,
        f["set_per_step"], f["get_per_step"], master / values * 1e9))
print("memory copy of float64 values (numpy copyto, 8 MiB): %.2f ns per value" % copy_ns)
print("(best of %d runs each; metachron: summary.json in %s/CASE-metachron-N; Python part: fmpy's loop minus the FMU time metachron measured)" % (repeat, out))
EOF
