#!/usr/bin/env bash
# Soak test of the master (docs/scenario.md "Soak"): 1000 beat cycles of the row of 8
# (examples/scenarios/cilia-row8.toml: FilamentRow8 + RftRow8, 200 communication steps per
# cycle, Gauss-Seidel) under `metachron run`, with the resident memory of the process
# (VmRSS of /proc/PID/status) and the size of results.csv sampled every few seconds.
# Reports the RSS at the start, at 10 % and at the end of the run, and the growth per 100
# cycles (least-squares slope of RSS against cycles from 10 % to the end).
#
#   scripts/soak.sh [OUT]        (default OUT: target/soak)
#
# SOAK_CYCLES (default 1000) and SOAK_INTERVAL (seconds between samples, default 2) change
# the run. Needs `cargo build --release -p metachron` and `cargo xtask fmu`.
#
# The scenario is cilia-row8.toml with a longer stop time and a smaller record: the tip of
# every cilium (r[21,1..3]), its phase and power, and the fluid's flux_y, every 20th
# communication point (10 rows per cycle, 41 columns: about 9 MB for 1000 cycles instead of
# the 3545 columns of every output).
set -euo pipefail
cd "$(dirname "$0")/.."

out="${1:-target/soak}"
cycles="${SOAK_CYCLES:-1000}"
interval="${SOAK_INTERVAL:-2}"
metachron=target/release/metachron
for f in "$metachron" target/fmu/FilamentRow8.fmu target/fmu/RftRow8.fmu; do
  if [ ! -e "$f" ]; then
    echo "soak: $f missing; run \`cargo build --release -p metachron && cargo xtask fmu\`" >&2
    exit 1
  fi
done
rm -rf "$out"
mkdir -p "$out"

# the cycle is 1/14 s (the beat frequency of cilia-row8.toml), 200 steps of 1/(200 x 14 Hz)
period=0.071428571428571428
variables=""
for c in 1 2 3 4 5 6 7 8; do
  for k in 1 2 3; do variables+="\"cilia.cilium[$c].r[21,$k]\", "; done
  variables+="\"cilia.cilium[$c].phase\", \"cilia.cilium[$c].power\", "
done
variables+="\"fluid.flux_y\""
cat > "$out/soak.toml" <<EOF
# written by scripts/soak.sh: examples/scenarios/cilia-row8.toml for $cycles beat cycles
name = "soak-row8"
start_time = 0.0
stop_time = $(awk -v n="$cycles" -v p="$period" 'BEGIN { printf "%.17g", n * p }')
step = 3.5714285714285714e-4

[coupling]
algorithm = "gauss-seidel"
order = ["cilia", "fluid"]

[[fmu]]
name = "cilia"
path = "$PWD/target/fmu/FilamentRow8.fmu"

[[fmu]]
name = "fluid"
path = "$PWD/target/fmu/RftRow8.fmu"

[output]
variables = [$variables]
every = 20
EOF

"$metachron" run "$out/soak.toml" --out "$out/run" --quiet 2> "$out/stderr.log" &
pid=$!
start=$(date +%s.%N)
samples="$out/samples.tsv"
printf 'seconds\tcycle\trss_kib\tresults_bytes\n' > "$samples"
# one sample: wall seconds, the cycle of the last row of results.csv, VmRSS, size of results.csv
sample() {
  local rss now bytes t
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2> /dev/null) || return 0
  [ -n "$rss" ] || return 0
  now=$(date +%s.%N)
  bytes=$(stat -c %s "$out/run/results.csv" 2> /dev/null || echo 0)
  t=$(tail -c 4096 "$out/run/results.csv" 2> /dev/null | tail -n 2 | awk -F, 'NF > 1 && $1 ~ /^[0-9.e+-]+$/ { t = $1 } END { print t + 0 }' || true)
  [ -n "$t" ] || t=0
  awk -v s="$now" -v s0="$start" -v t="$t" -v p="$period" -v r="$rss" -v b="$bytes" \
    'BEGIN { printf "%.1f\t%.1f\t%d\t%d\n", s - s0, t / p, r, b }' >> "$samples"
}
hwm=""
while kill -0 "$pid" 2> /dev/null; do
  sample
  hwm=$(awk '/^VmHWM:/ { print $2 }' "/proc/$pid/status" 2> /dev/null || echo "$hwm")
  sleep "$interval"
done
rc=0
wait "$pid" || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "soak: metachron run failed (exit $rc); see $out/stderr.log and $out/run/summary.json" >&2
  tail -n 5 "$out/stderr.log" >&2
  exit 1
fi

awk -F'\t' -v cycles="$cycles" -v hwm="$hwm" '
  NR == 1 { next }
  { n++; s[n] = $1; c[n] = $2; r[n] = $3; b[n] = $4 }
  END {
    if (n < 3) { print "soak: too few samples (" n ")" > "/dev/stderr"; exit 1 }
    # start: the first sample after the first recorded row (the FMUs loaded and initialized)
    for (i0 = 1; i0 < n && c[i0] <= 0; i0++) {}
    for (i10 = i0; i10 < n && c[i10] < 0.1 * cycles; i10++) {}
    for (i = i10; i <= n; i++) { m++; sx += c[i]; sy += r[i]; sxx += c[i] * c[i]; sxy += c[i] * r[i] }
    slope = (m > 1 && m * sxx - sx * sx > 0) ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : 0
    printf "soak: %d cycles, %d samples over %.0f s\n", cycles, n, s[n]
    printf "RSS at the start  (cycle %6.1f, %6.1f s): %8d KiB\n", c[i0], s[i0], r[i0]
    printf "RSS at 10 %%       (cycle %6.1f, %6.1f s): %8d KiB\n", c[i10], s[i10], r[i10]
    printf "RSS at the end    (cycle %6.1f, %6.1f s): %8d KiB\n", c[n], s[n], r[n]
    printf "peak RSS (VmHWM): %d KiB\n", hwm
    printf "RSS growth from 10 %% to the end: %+d KiB, %+.1f KiB per 100 cycles (least squares over %d samples)\n", r[n] - r[i10], 100 * slope, m
    printf "results.csv: %d bytes at the end (%.0f bytes per cycle)\n", b[n], b[n] / cycles
  }' "$samples"
bytes=$(stat -c %s "$out/run/results.csv")
rows=$(($(wc -l < "$out/run/results.csv") - 1))
echo "results.csv: $rows rows, $bytes bytes; summary: $out/run/summary.json; samples: $samples"
grep -o '"completed": *[a-z]*\|"loop_seconds": *[0-9.e+-]*\|"master_seconds": *[0-9.e+-]*' "$out/run/summary.json" |
  tr -d '" ' | awk -F: -v n="$cycles" '{ v[$1] = $2 } END {
    printf "completed: %s, loop %.1f s (%.1f ms per cycle), master %.2f s (%.2f %%)\n",
      v["completed"], v["loop_seconds"], 1000 * v["loop_seconds"] / n, v["master_seconds"],
      100 * v["master_seconds"] / v["loop_seconds"] }'
