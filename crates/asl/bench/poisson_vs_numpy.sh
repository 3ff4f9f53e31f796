#!/usr/bin/env bash
# Side-by-side benchmark at the paper's background grid (140 x 448 x 112 cells):
#   * Rust: one Poisson solve, one full time step, memory per cell, effective bandwidth
#     (examples/paper_grid_benchmark.rs, RAYON_NUM_THREADS=$THREADS);
#   * the same Poisson algorithm with numpy.fft and scipy.fft (bench/poisson_numpy.py).
# The Python environment is made once under crates/asl/bench/.venv (git-ignored).
#
# Usage: crates/asl/bench/poisson_vs_numpy.sh          (THREADS=2 by default)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
threads=${THREADS:-2}
venv=${ASL_BENCH_VENV:-$here/.venv}
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import numpy, scipy" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet numpy scipy
fi
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$root/target}
(cd "$root" && cargo build --quiet --release -p metachron-asl --example paper_grid_benchmark)
echo "# machine: $(nproc) cores visible, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)"
echo "# threads: $threads"
rust=$(RAYON_NUM_THREADS=$threads "$CARGO_TARGET_DIR/release/examples/paper_grid_benchmark")
echo "$rust"
py=$(OMP_NUM_THREADS=$threads OPENBLAS_NUM_THREADS=$threads \
    "$venv/bin/python" "$here/poisson_numpy.py" --workers "$threads")
echo "$py"
get() { printf '%s\n%s\n' "$rust" "$py" | awk -v k="$1" '$1 == k { print $2 }'; }
rs=$(get poisson_s)
awk -v r="$rs" -v n="$(get numpy_poisson_s)" -v s="$(get scipy_poisson_s)" 'BEGIN {
    printf "speedup_vs_numpy %.2f\n", n / r
    if (s != "") printf "speedup_vs_scipy_workers %.2f\n", s / r
}'
# Same algorithm, same answer: relative difference of the rms solution.
awk -v a="$(get poisson_checksum)" -v b="$(get numpy_checksum)" \
    'BEGIN { d = a - b; if (d < 0) d = -d; printf "checksum_relative_difference %.1e\n", d / b }'
