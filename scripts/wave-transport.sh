#!/usr/bin/env bash
# Transport and work of imposed metachronal waves against in-phase beating (issue 15, the
# comparison with Elgeti & Gompper 2013 and Gueron & Levit-Gurevich 1999): the row of
# examples/scenarios/wave8-stokeslet-y.toml (8 Filament cilia 10 um apart along y, the
# direction of the effective stroke, in the Stokeslet fluid), phase adaptation off, cilium i
# (1-based) started with phi = (i - 1) dphi for each dphi below, CYCLES beat cycles each. The
# analysis of each run (summary.json) gives the flux and the active work over the last cycle,
# the wave's direction and wavelength; the table is written to OUT/wave-transport.csv.
#
#   cargo xtask fmu && cargo build --release -p metachron && scripts/wave-transport.sh OUT [CYCLES]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/wave-transport.sh OUT [CYCLES]}"
cycles="${2:-4}"
mkdir -p "$out"
src="$root/examples/scenarios/wave8-stokeslet-y.toml"
for k in -6 -4 -3 -2 -1 0 1 2 3 4 6; do   # dphi = k pi / 8
  name="dphi$k"
  python3 - "$src" "$out/$name.toml" "$k" "$cycles" "$root" <<'PY'
import math, re, sys
src, dst, k, cycles, root = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
s = open(src).read()
s = s.replace("../../target", root + "/target")
s = re.sub(r"^random_phases = .*$", "", s, flags=re.M)
s = s.replace("phase_adaptation = true", "phase_adaptation = false")
s = re.sub(r"^stop_time = .*$", f"stop_time = {cycles / 14.0!r}", s, flags=re.M)
s = re.sub(r'^name = "wave8-stokeslet-y"', f'name = "wave-transport-{k}"', s, flags=re.M)
dphi = k * math.pi / 8
phis = "".join(f'"cilium[{i}].phi" = {(i - 1) * dphi % (2 * math.pi)!r}\n' for i in range(1, 9))
s = s.replace('"cilium[1].base[2]" = 0.0\n', phis + '"cilium[1].base[2]" = 0.0\n', 1)
open(dst, "w").write(s)
PY
  "$root/target/release/metachron" run "$out/$name.toml" --out "$out/$name" > "$out/$name.log" 2>&1
done
python3 - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]
rows = []
for k in (-6, -4, -3, -2, -1, 0, 1, 2, 3, 4, 6):
    a = json.load(open(os.path.join(out, f"dphi{k}", "summary.json")))["analysis"]
    wave = a.get("wave") or {}
    rows.append((k, a["flux"]["per_cycle"], a["power"]["per_cycle"], wave))
ref = next(r for r in rows if r[0] == 0)
with open(os.path.join(out, "wave-transport.csv"), "w") as f:
    f.write("dphi_rad,flux_per_cycle_m3,work_per_cycle_J,flux_over_in_phase,work_over_in_phase,flux_per_work_over_in_phase,wavelength_spacings,direction\n")
    print(f"{'dphi':>8} {'flux/cycle':>11} {'work/cycle':>11} {'flux':>6} {'work':>6} {'flux/work':>9} {'wavelength':>10}  direction")
    for k, q, w, wave in rows:
        d = k * math.pi / 8
        direction = wave.get("direction", "-")
        spacings = wave.get("wavelength_spacings")
        fq, fw = q / ref[1], w / ref[2]
        lam = "" if spacings is None else f"{spacings:.2f}"
        f.write(f"{d!r},{q!r},{w!r},{fq!r},{fw!r},{fq / fw!r},{lam},{direction}\n")
        print(f"{d:8.4f} {q:11.4e} {w:11.4e} {fq:6.3f} {fw:6.3f} {fq / fw:9.3f} {lam:>10}  {direction}")
PY
