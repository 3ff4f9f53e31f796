#!/usr/bin/env bash
# The FMI call fuzzer (tests/fmi-fuzz, docs/fmus.md "The call fuzzer") under valgrind
# memcheck: every exported FMU's shared library, called from the fuzzer's binary, with a
# smaller run (METACHRON_FMI_FUZZ_CALLS, default 50000 calls per FMU; the Axoneme and the Asl
# with 2 legal steps, METACHRON_FMI_FUZZ_STEPS). Fails on the first memcheck error (invalid read or
# write, use of uninitialised memory, invalid free) or definite leak.
#
#   scripts/fuzz-valgrind.sh [FMU ...]     (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."

calls="${METACHRON_FMI_FUZZ_CALLS:-50000}"
cargo build --release --quiet -p metachron-fmi-fuzz
fmus=("$@")
if [ ${#fmus[@]} -eq 0 ]; then
  fmus=(Oscillator Damper Counter Rft Stokeslet Filament Axoneme Asl)
fi
for fmu in "${fmus[@]}"; do
  steps=()
  if [ "$fmu" = Axoneme ] || [ "$fmu" = Asl ]; then steps=(env "METACHRON_FMI_FUZZ_STEPS=${METACHRON_FMI_FUZZ_STEPS:-2}"); fi
  start=$(date +%s)
  # a call may take 50 times longer under valgrind: the hang limit is 1 hour
  "${steps[@]}" env METACHRON_FMI_FUZZ_CALLS="$calls" METACHRON_FMI_FUZZ_HANG_S=3600 \
    valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
      --errors-for-leak-kinds=definite --show-leak-kinds=definite --quiet \
      target/release/fmi-fuzz "$fmu"
  echo "valgrind $fmu: no memcheck error ($(( $(date +%s) - start )) s)"
done
echo "valgrind: all clean"
