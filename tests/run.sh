#!/usr/bin/env bash
# The test command of metachron (README "Run all tests"): on a fresh machine with only the
# Rust toolchain and Python 3.11 it installs what it needs (a Python venv with pinned fmpy in
# .venv), then runs every check. Any failure stops it with a non-zero exit code.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n=== %s\n' "$*"; }

step "format, lints, docs"
cargo fmt --all --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

step "package the FMUs (cargo xtask fmu), twice: the archives must be byte-for-byte identical"
cargo xtask fmu
sha256sum target/fmu/*.fmu > target/fmu.sha256
cargo xtask fmu
sha256sum --check --quiet target/fmu.sha256

step "python venv with pinned fmpy and pythonfmu"
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import fmpy, pythonfmu" 2>/dev/null; then
  python3 -m venv .venv
  .venv/bin/pip install --quiet --disable-pip-version-check -r tests/fmpy/requirements.txt
fi
export METACHRON_PYTHON="$PWD/.venv/bin/python"

step "fmpy: validate, simulate alone, state round trip of every FMU"
# check_fmus.py validates each FMU as `fmpy validate` does (fmpy.validation.validate_fmu), but
# for the large packagings (more than 8 cilia) parses the names' grammar on a sample: fmpy
# parses a name in about 4 ms, and 64 cilia have 25,000 names, 256 have 10^5.
.venv/bin/python tests/fmpy/check_fmus.py target/fmu

step "pythonfmu: package and validate the Python RFT fluid (the swap test of tests/cilia)"
.venv/bin/pythonfmu build -f examples/pythonfmu/rft_fluid.py fmu/rft/resources/single/config.toml -d target/fmu-python
.venv/bin/fmpy validate target/fmu-python/RftPython.fmu

step "cargo test (release: the tests run physics)"
cargo test --workspace --release

step "benchmarks compile"
cargo bench --workspace --no-run --quiet

echo
echo "all checks passed"
