//! `metachron sweep` on the row of 8 filaments in resistive-force theory under the load rule,
//! swept over its rate lambda omega (`examples/scenarios/wave8-stokeslet.toml` with RftRow8,
//! four beat cycles):
//!
//! - each row of `sweep.csv` is the analysis of a direct run of the scenario with that value
//!   set (the same figures, bit for bit: the sweep sets the value and nothing else);
//! - the control of `docs/phase.md`: in RFT the cilia do not feel each other, so whatever the
//!   rate the beat stays at 14 Hz and the phase locking near where the random phases put it;
//! - a sweep over an instance that does not exist is refused before anything runs.

mod common;

use std::path::Path;

use metachron::sweep::{Sweep, run_sweep};
use metachron::{RunOptions, Scenario, run_to_dir};

fn scenario(dir: &Path) -> Scenario {
    let text = std::fs::read_to_string(
        common::repo_root().join("examples/scenarios/wave8-stokeslet.toml"),
    )
    .unwrap()
    .replace("StokesletRow8.fmu", "RftRow8.fmu")
    .replace(
        "stop_time = 1.4285714285714286",
        "stop_time = 0.2857142857142857",
    );
    assert!(
        text.contains("stop_time = 0.2857142857142857"),
        "four cycles"
    );
    let file = dir.join("wave8-rft.toml");
    std::fs::write(&file, &text).unwrap();
    Scenario::from_toml(
        &text,
        &file,
        &common::repo_root().join("examples/scenarios"),
    )
    .unwrap()
}

#[test]
fn a_sweep_is_its_runs_and_rft_keeps_the_phases_at_every_rate() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario(dir.path());
    let sweep = Sweep::parse(
        "cilia.phase_rate",
        "0.0, 21.991148575128552, 43.982297150257104",
    )
    .unwrap();
    let out = dir.path().join("sweep");
    let quiet = RunOptions::default();
    let runs = run_sweep(&scenario, &sweep, &out, 2, &quiet).unwrap();
    assert_eq!(runs.len(), 3);
    let table = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    println!("{table}");
    assert_eq!(table.lines().count(), 4);
    assert!(table.starts_with("cilia.phase_rate,loop_seconds,frequency,"));
    for name in [
        "frequency",
        "phase_locking",
        "flux_per_cycle",
        "work_per_cycle",
    ] {
        let png = std::fs::read(out.join(format!("sweep-{name}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{name}");
    }
    let first = runs[0].analysis.as_ref().unwrap();
    for (k, run) in runs.iter().enumerate() {
        assert!(run.error.is_none(), "{:?}", run.error);
        let a = run.analysis.as_ref().unwrap();
        // The same scenario run directly with the value.
        let mut direct = scenario.clone();
        let cilia = direct.fmus.iter().position(|f| f.name == "cilia").unwrap();
        direct.fmus[cilia]
            .parameters
            .insert("phase_rate".into(), sweep.values[k].clone());
        let dir_k = dir.path().join(format!("direct-{k}"));
        run_to_dir(direct, &dir_k, &quiet).unwrap();
        let b = metachron_analysis::write_outputs(&dir_k.join("results.csv"), &dir_k).unwrap();
        assert_eq!(
            (a.frequency, a.kuramoto, a.phase_locking),
            (b.frequency, b.kuramoto, b.phase_locking),
            "value {}",
            sweep.values[k]
        );
        assert_eq!(
            a.flux.as_ref().map(|f| f.per_cycle),
            b.flux.as_ref().map(|f| f.per_cycle)
        );
        // RFT: no interaction, so whatever its rate the load rule leaves the beat at 14 Hz
        // and does not synchronise. It moves the phase locking by a few thousandths over the
        // first cycles, while the cilia started from rest still differ from the periodic
        // isolated reference (docs/phase.md: 0.407 to 0.413, then constant), not towards 1.
        assert!((a.frequency - 14.0).abs() < 1e-5, "{}", a.frequency);
        let locking = a.phase_locking.unwrap() - first.phase_locking.unwrap();
        assert!(locking.abs() < 1e-2, "phase locking moved by {locking:e}");
        assert!(a.cycles_to_synchronise.is_none());
    }
}

#[test]
fn a_sweep_of_an_unknown_instance_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario(dir.path());
    let sweep = Sweep::parse("cilla.phase_rate", "1.0").unwrap();
    let message = run_sweep(
        &scenario,
        &sweep,
        &dir.path().join("s"),
        1,
        &RunOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(message.contains("`cilla.phase_rate`"), "{message}");
    assert!(message.contains("\"cilia\""), "{message}");
    assert!(!dir.path().join("s").exists());
    assert!(Sweep::parse("phase_rate", "1").is_err());
    assert!(Sweep::parse("cilia.phase_rate", "1, fast").is_err());
}
