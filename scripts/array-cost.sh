#!/usr/bin/env bash
# Seconds per beat cycle of the wave experiment at 8, 64 and 256 cilia (issue 15's benchmark):
# wave8-stokeslet.toml (dense Cholesky), wave64-stokeslet.toml and wave256-stokeslet.toml
# (conjugate gradients with the coarse far field), each run for a fraction of a cycle at 200
# steps per cycle, and the time split from summary.json: structure (the Filament FMU), fluid
# (the Stokeslet FMU), master (the loop minus the FMUs' calls), setup (loading and connecting).
#
#   cargo xtask fmu && cargo build --release -p metachron && scripts/array-cost.sh OUT
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/array-cost.sh OUT}"
mkdir -p "$out"
period=0.07142857142857142   # s, one beat cycle at 14 Hz
for spec in "wave8-stokeslet 1.0" "wave64-stokeslet 0.25" "wave256-stokeslet 0.1"; do
  set -- $spec
  name=$1 cycles=$2
  sed -e "s#../../target#$root/target#" \
      -e "s/^stop_time = .*/stop_time = $(python3 -c "print($cycles * $period)")/" \
      "$root/examples/scenarios/$name.toml" > "$out/$name.toml"
  "$root/target/release/metachron" run "$out/$name.toml" --out "$out/$name" > "$out/$name.log" 2>&1
done
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print(f"{'cilia':>5} {'cycles':>6} {'structure s/cycle':>17} {'fluid s/cycle':>13} {'master s/cycle':>14} {'setup s':>7}")
for name, n in (("wave8-stokeslet", 8), ("wave64-stokeslet", 64), ("wave256-stokeslet", 256)):
    s = json.load(open(os.path.join(out, name, "summary.json")))
    cycles = (s["end_time"] - s["start_time"]) * 14.0
    t = {i["instance"]: i["seconds"] for i in s["instances"]}
    master = s["master_seconds"]
    print(f"{n:>5} {cycles:6.2f} {t['cilia'] / cycles:17.3f} {t['fluid'] / cycles:13.3f} "
          f"{master / cycles:14.4f} {s['setup_seconds']:7.2f}")
PY
