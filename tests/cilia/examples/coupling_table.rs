//! The coupling study of `docs/coupling.md`, **through the master**: for each algorithm of
//! `metachron` (jacobi, gauss-seidel, aitken) and each way the fluid force crosses the
//! interface (the implicit interface `Frest`, `R`; the paper's explicit splitting by the fluid
//! parameter `implicit_interface = false`; and by wiring `F` to `Frest` with `R` unconnected),
//! the largest stable communication step and the accuracy of the beat at fixed steps, on the
//! packaged FMUs of `target/fmu`.
//!
//!     cargo xtask fmu
//!     CARGO_TARGET_DIR=/work/target-cilia cargo run --release -p metachron-cilia-tests \
//!         --example coupling_table
//!
//! Prints the markdown table of `docs/coupling.md`. Arguments name the algorithms to include
//! (default: all); the environment variable `AITKEN` adds lines to the `[coupling]` table of
//! the `aitken` runs, separated by `;` (e.g. `AITKEN="abs_tolerance = 1e-24"`; default: the
//! master's default tolerances).
//!
//! - **Largest stable step.** `FilamentPassive` + `Rft`, released from the bend
//!   `cilium[1].theta0 = 0.02` rad, for 2000 communication steps. A step counts as stable
//!   when the run completes (no step discarded: Newton converged, no blow-up, Aitken
//!   converged) and the bending energy, computed from the recorded node positions, has not
//!   grown. Steps are scanned at 4 points per decade from 1e-10 to 1e-1 s; the first
//!   stable-to-unstable transition is bisected 12 times (geometric means).
//! - **Accuracy.** `Filament` + `Rft` beating from rest for 3 cycles; the largest tip distance
//!   over the third cycle from the reference (gauss-seidel, implicit interface, 25,600 steps
//!   per cycle), relative to L, at 50 points per cycle.

use metachron_cilia_tests::{
    Algorithm, CiliaScenario, Packaged, Run, bending_energy, fmu, positions,
};

#[derive(Debug, Clone, Copy)]
struct Scheme {
    label: &'static str,
    algorithm: Algorithm,
    implicit: bool,
    force_to_frest: bool,
}

impl Scheme {
    fn apply(&self, s: &mut CiliaScenario) {
        s.algorithm = self.algorithm;
        s.implicit_interface = self.implicit;
        s.force_to_frest = self.force_to_frest;
        if self.algorithm == Algorithm::Aitken {
            s.coupling_extra = std::env::var("AITKEN")
                .unwrap_or_default()
                .replace(';', "\n");
        }
    }
}

const PROBE_STEPS: u64 = 2000;
const CYCLES: u64 = 3;
const POINTS_PER_CYCLE: u64 = 50;
const REFERENCE: u64 = 25_600;

/// Whether `scheme` is stable at the step `dt`, and why not.
fn stable(p: &Packaged, scheme: Scheme, dt: f64) -> Result<(), String> {
    let names = positions(1, p.nodes());
    let mut s = CiliaScenario::passive(0.02, dt, PROBE_STEPS as f64 * dt, names.clone());
    s.fluid = Some(fmu("Rft"));
    s.every = PROBE_STEPS;
    scheme.apply(&mut s);
    let run = s.run();
    if let Some(e) = run.error {
        return Err(e);
    }
    let xy = |row: &[f64]| -> Vec<f64> { names.iter().map(|n| row[run.column(n)]).collect() };
    let first = bending_energy(p, &xy(&run.rows[0]));
    let last = bending_energy(p, &xy(&run.rows[run.rows.len() - 1]));
    if last > first || !last.is_finite() {
        return Err(format!("bending energy grew from {first:e} to {last:e} J"));
    }
    Ok(())
}

/// The largest stable step (None: every tested step was stable) and the reason the next one
/// failed.
fn largest_stable_step(p: &Packaged, scheme: Scheme) -> (Option<f64>, String) {
    let grid: Vec<f64> = (0..=36)
        .map(|k| 10f64.powf(-10.0 + k as f64 / 4.0))
        .collect();
    let verdicts: Vec<Result<(), String>> = grid.iter().map(|&dt| stable(p, scheme, dt)).collect();
    let Some(k) = verdicts.iter().position(|v| v.is_err()) else {
        return (None, String::new());
    };
    if k == 0 {
        return (Some(0.0), verdicts[0].clone().unwrap_err());
    }
    let (mut lo, mut hi) = (grid[k - 1], grid[k]);
    let mut why = verdicts[k].clone().unwrap_err();
    for _ in 0..12 {
        let mid = (lo * hi).sqrt();
        match stable(p, scheme, mid) {
            Ok(()) => lo = mid,
            Err(e) => {
                hi = mid;
                why = e;
            }
        }
    }
    (Some(lo), why)
}

fn beat(scheme: Scheme, steps_per_cycle: u64) -> Run {
    let p = Packaged::read();
    let tip = vec![
        format!("cilia.cilium[1].r[{},1]", p.nodes()),
        format!("cilia.cilium[1].r[{},2]", p.nodes()),
    ];
    let mut s = CiliaScenario::beat(fmu("Filament"), fmu("Rft"), steps_per_cycle, CYCLES, tip);
    s.every = steps_per_cycle / POINTS_PER_CYCLE;
    scheme.apply(&mut s);
    s.run()
}

/// Largest tip distance over the last cycle from the reference, relative to L.
fn tip_error(p: &Packaged, run: &Run, reference: &Run) -> f64 {
    let t0 = (CYCLES - 1) as f64 * p.period();
    let mut worst = 0.0_f64;
    let mut matched = 0;
    for (a, b) in run.rows.iter().zip(&reference.rows) {
        assert!(
            (a[0] - b[0]).abs() <= 1e-9 * a[0].abs().max(1e-12),
            "time grids"
        );
        if a[0] >= t0 * (1.0 - 1e-12) {
            worst = worst.max((a[1] - b[1]).hypot(a[2] - b[2]));
            matched += 1;
        }
    }
    assert!(matched as u64 > POINTS_PER_CYCLE);
    worst / p.filament.length
}

fn main() {
    let p = Packaged::read();
    let schemes = [
        ("gauss-seidel", true, false),
        ("jacobi", true, false),
        ("aitken", true, false),
        ("gauss-seidel", false, false),
        ("jacobi", false, false),
        ("aitken", false, false),
        ("gauss-seidel", false, true),
    ]
    .map(|(name, implicit, force_to_frest)| Scheme {
        label: match (implicit, force_to_frest) {
            (true, _) => "implicit interface (Frest, R)",
            (false, false) => "explicit: implicit_interface = false",
            (false, true) => "explicit: F wired to Frest, R unconnected",
        },
        algorithm: Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .expect("algorithm"),
        implicit,
        force_to_frest,
    });
    // Optional arguments: the algorithms to include (default: all).
    let only: Vec<String> = std::env::args().skip(1).collect();
    let gs = schemes[0];
    let reference = beat(gs, REFERENCE).completed();
    let steps = [50, 100, 200, 400];
    println!(
        "| algorithm | interface | largest stable step (probe) | tip error / L at 50 steps/cycle | at 100 | at 200 | at 400 | iterations per step at 200 | wall per cycle at 200 | master share at 200 |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for scheme in schemes {
        if !only.is_empty() && !only.iter().any(|a| a == scheme.algorithm.name()) {
            continue;
        }
        let (limit, why) = largest_stable_step(&p, scheme);
        let limit = match limit {
            None => "> 1.0e-1 s (all tested)".to_owned(),
            Some(0.0) => "< 1.0e-10 s (none tested)".to_owned(),
            Some(dt) => format!("{dt:.2e} s"),
        };
        if !why.is_empty() {
            eprintln!(
                "{} / {}: next step fails: {why}",
                scheme.algorithm.name(),
                scheme.label
            );
        }
        let mut cells = Vec::new();
        let mut at_200 = None;
        for &n in &steps {
            let run = beat(scheme, n);
            match &run.error {
                Some(e) => {
                    eprintln!(
                        "{} / {} at {n} steps/cycle: {e}",
                        scheme.algorithm.name(),
                        scheme.label
                    );
                    cells.push(format!("fails at t = {:.1e} s", run.summary.end_time));
                }
                None => cells.push(format!("{:.2e}", tip_error(&p, &run, &reference))),
            }
            if n == 200 {
                at_200 = Some(run);
            }
        }
        let run = at_200.expect("200 steps per cycle");
        let (iterations, wall, master) = if run.error.is_none() {
            let s = &run.summary;
            (
                format!("{:.2}", s.iterations as f64 / s.steps as f64),
                format!("{:.1} ms", 1e3 * s.loop_seconds / CYCLES as f64),
                format!("{:.0} %", 100.0 * s.master_seconds / s.loop_seconds),
            )
        } else {
            ("-".into(), "-".into(), "-".into())
        };
        println!(
            "| {} | {} | {limit} | {} | {iterations} | {wall} | {master} |",
            scheme.algorithm.name(),
            scheme.label,
            cells.join(" | ")
        );
    }
}
