//! The independent check: fmpy (pinned 0.3.32) couples the same FMUs in the same Gauss-Seidel
//! order (`examples/fmpy/couple.py`) and must agree with `metachron` to a relative 1e-9; and
//! `fmpy.ssp.simulate_ssp` runs the `system.ssp` that `metachron run` writes
//! (`examples/fmpy/check_ssp.py`).
//!
//! Needs `METACHRON_PYTHON`: a Python with fmpy, e.g.
//! `python3 -m venv .venv && .venv/bin/pip install fmpy==0.3.32`, then
//! `METACHRON_PYTHON=$PWD/.venv/bin/python cargo test -p metachron`.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use metachron::{Scenario, run_to_dir};

fn python() -> PathBuf {
    let python = std::env::var_os("METACHRON_PYTHON").map(PathBuf::from);
    let hint = "set METACHRON_PYTHON to a Python interpreter with fmpy 0.3.32, e.g. \
                `python3 -m venv .venv && .venv/bin/pip install fmpy==0.3.32` in the repository root, \
                then `METACHRON_PYTHON=$PWD/.venv/bin/python cargo test -p metachron`";
    let Some(python) = python else {
        panic!("METACHRON_PYTHON is not set: {hint}");
    };
    let ok = Command::new(&python)
        .args([
            "-c",
            "import fmpy, sys; sys.exit(0 if fmpy.__version__ == '0.3.32' else 3)",
        ])
        .status()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run METACHRON_PYTHON={}: {e}; {hint}",
                python.display()
            )
        });
    assert!(
        ok.success(),
        "METACHRON_PYTHON={} has no fmpy 0.3.32: {hint}",
        python.display()
    );
    python
}

fn run_python(python: &Path, args: &[&str]) -> String {
    let output = Command::new(python)
        .args(args)
        .current_dir(common::repo_root())
        .output()
        .expect("python runs");
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(
        output.status.success(),
        "{} {args:?} failed:\n{stdout}\n{}",
        python.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    stdout
}

/// Writes a scenario file next to absolute FMU paths and runs metachron on it into `dir`.
fn metachron(dir: &Path, text: &str) -> PathBuf {
    let file = dir.join("scenario.toml");
    std::fs::write(&file, text).unwrap();
    let scenario = Scenario::from_file(&file).expect("scenario");
    run_to_dir(
        scenario,
        &dir.join("out"),
        &metachron::RunOptions::default(),
    )
    .expect("metachron runs");
    file
}

fn compare(a: &Path, b: &Path) -> f64 {
    let (ha, ra) = common::read_csv(a);
    let (hb, rb) = common::read_csv(b);
    assert_eq!(ha, hb, "same columns");
    assert_eq!(ra.len(), rb.len(), "same number of rows");
    let mut worst = 0.0_f64;
    for (x, y) in ra.iter().zip(&rb) {
        assert_eq!(x[0], y[0], "same time grid");
        for (p, q) in x.iter().zip(y) {
            let scale = p.abs().max(q.abs());
            let rel = if scale == 0.0 {
                0.0
            } else {
                (p - q).abs() / scale
            };
            worst = worst.max(rel);
        }
    }
    worst
}

#[test]
fn fmpy_gauss_seidel_agrees_with_metachron() {
    let python = python();
    for order in [
        "[\"oscillator\", \"damper\"]",
        "[\"damper\", \"oscillator\"]",
    ] {
        let dir = tempfile::tempdir().unwrap();
        let text = common::pair_scenario("gauss-seidel", 1e-3, 10.0, &format!("order = {order}"))
            .replace("x0 = 1.0, v0 = 0.0", "x0 = 0.5, v0 = 1.5");
        let scenario = metachron(dir.path(), &text);
        let fmpy_csv = dir.path().join("fmpy.csv");
        run_python(
            &python,
            &[
                "examples/fmpy/couple.py",
                scenario.to_str().unwrap(),
                "--out",
                fmpy_csv.to_str().unwrap(),
            ],
        );
        let worst = compare(&dir.path().join("out/results.csv"), &fmpy_csv);
        eprintln!("order {order}: largest relative difference metachron vs fmpy {worst:e}");
        assert!(
            worst <= 1e-9,
            "order {order}: relative difference {worst:e}"
        );
    }
}

#[test]
fn fmpy_simulate_ssp_runs_the_written_system() {
    let python = python();
    let dir = tempfile::tempdir().unwrap();
    // Parameters away from the FMUs' start values, so that an SSP without its bindings fails
    // (x differs by 0.5 at t = 0). simulate_ssp's loop differs from metachron's Gauss-Seidel:
    // the damper force reaches the oscillator two steps late, so F differs by about
    // 2 c h |x''| (measured 6.5e-3 at h = 1 ms) and the tolerance is 2e-2, about 20 h.
    let text = common::pair_scenario("gauss-seidel", 1e-3, 10.0, "")
        .replace("x0 = 1.0, v0 = 0.0", "x0 = 0.5, v0 = 1.5")
        .replace("c = 0.5", "c = 1.0");
    metachron(dir.path(), &text);
    let out = dir.path().join("out");
    let report = run_python(
        &python,
        &[
            "examples/fmpy/check_ssp.py",
            out.to_str().unwrap(),
            "--stop",
            "10",
            "--step",
            "1e-3",
            "--tolerance",
            "2e-2",
        ],
    );
    eprintln!("{report}");
    assert!(
        report.contains("ssp: 2 components, 2 connections, 5 parameter values"),
        "{report}"
    );
}
