//! Determinism: the same scenario gives the same `results.csv`, byte for byte, run after run
//! and whatever the number of threads of the FMUs' rayon pools.

mod common;

use std::path::Path;
use std::process::Command;

/// `examples/scenarios/row8-stokeslet.toml` cut to half a beat cycle (100 steps): eight
/// cilia of FilamentRow8 (stepped in parallel) in the Stokeslet fluid of StokesletRow8 (its
/// mobility matrix assembled in parallel, every cilium moved by all the others), with the
/// FMUs of `common::fmu`.
fn scenario(dir: &Path) -> std::path::PathBuf {
    let text =
        std::fs::read_to_string(common::repo_root().join("examples/scenarios/row8-stokeslet.toml"))
            .unwrap();
    let mut cut = String::new();
    let mut replaced = 0;
    for line in text.lines() {
        let line = if line.starts_with("stop_time = ") {
            replaced += 1;
            "stop_time = 0.03571428571428571 # 100 steps".to_owned()
        } else if let Some(name) = line
            .strip_prefix("path = \"../../target/fmu/")
            .and_then(|rest| rest.strip_suffix(".fmu\""))
        {
            replaced += 1;
            format!("path = \"{}\"", common::fmu(name).display())
        } else {
            line.to_owned()
        };
        cut.push_str(&line);
        cut.push('\n');
    }
    assert_eq!(replaced, 3, "stop_time and two FMU paths in the example");
    let path = dir.join("row8-stokeslet-short.toml");
    std::fs::write(&path, cut).unwrap();
    path
}

fn results(scenario: &Path, out: &Path, threads: &str) -> Vec<u8> {
    let output = Command::new(env!("CARGO_BIN_EXE_metachron"))
        .arg("run")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    std::fs::read(out.join("results.csv")).unwrap()
}

#[test]
fn results_are_bit_identical_across_runs_and_thread_counts() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario(dir.path());
    let one = results(&scenario, &dir.path().join("t1"), "1");
    let two = results(&scenario, &dir.path().join("t2"), "2");
    let again = results(&scenario, &dir.path().join("t2-again"), "2");
    // 100 steps, every 4th point and the first: 26 rows and the header.
    assert_eq!(one.iter().filter(|&&b| b == b'\n').count(), 27);
    let first_difference = |a: &[u8], b: &[u8]| {
        let line = a
            .iter()
            .zip(b)
            .position(|(x, y)| x != y)
            .map(|p| a[..p].iter().filter(|&&c| c == b'\n').count() + 1);
        format!(
            "first differing line: {line:?}, lengths {} and {}",
            a.len(),
            b.len()
        )
    };
    assert!(
        one == two,
        "RAYON_NUM_THREADS=1 and 2 differ: {}",
        first_difference(&one, &two)
    );
    assert!(
        two == again,
        "two runs with RAYON_NUM_THREADS=2 differ: {}",
        first_difference(&two, &again)
    );
}
