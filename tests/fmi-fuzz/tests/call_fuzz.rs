//! The CI run of the FMI call fuzzer: 1,000,000 calls per exported FMU (set
//! `METACHRON_FMI_FUZZ_CALLS` for longer runs, `METACHRON_FMI_FUZZ_SEED` for another
//! sequence), each FMU's shared library loaded as a host loads it. A failure names the FMU,
//! the seed, the call number and the last calls; `METACHRON_FMI_FUZZ_TRACE=1` prints every
//! call of a rerun.

use metachron_fmi_fuzz::fuzz::{self, Target, target};

fn fuzz(name: &str) {
    let target: &'static Target = target(name).expect("a target of the fuzzer");
    let calls = fuzz::calls_from_env(1_000_000);
    let seed = fuzz::seed_from_env();
    let report = fuzz::run(target, calls, seed).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "{name}: {} calls in {:.2} s = {:.0} calls/s; {} refused, {} accepted, {} model \
         errors, {} discarded, {} steps; calls by state (I, IM, SC, SF, T, E) {:?}",
        report.calls,
        report.seconds,
        report.rate(),
        report.refused,
        report.accepted,
        report.model_errors,
        report.discarded,
        report.steps,
        report.by_state
    );
    assert!(report.calls >= calls);
    // every outcome occurs: refused and accepted calls, and calls in the instantiated,
    // initialization-mode, step-complete and error states
    assert!(report.refused > calls / 10 && report.accepted > calls / 20);
    for (state, k) in [
        ("instantiated", 0),
        ("initialization mode", 1),
        ("error", 5),
    ] {
        let n = report.by_state[k];
        assert!(
            n >= calls / 20_000,
            "{name}: only {n} calls in state {state}"
        );
    }
    assert!(
        report.by_state[2] > 0 && report.steps > 0,
        "{name}: no step completed ({:?})",
        report.by_state
    );
    // an FMU that writes files wrote its snapshots into the sandbox (and nothing outside:
    // `fuzz::run` fails otherwise)
    if target.folder.is_some() {
        println!("{name}: {} files written in the sandbox", report.written);
        assert!(report.written > 0, "{name}: nothing written in the sandbox");
    }
}

#[test]
fn oscillator() {
    fuzz("Oscillator");
}

#[test]
fn damper() {
    fuzz("Damper");
}

#[test]
fn counter() {
    fuzz("Counter");
}

#[test]
fn rft() {
    fuzz("Rft");
}

#[test]
fn stokeslet() {
    fuzz("Stokeslet");
}

#[test]
fn filament() {
    fuzz("Filament");
}

#[test]
fn axoneme() {
    fuzz("Axoneme");
}

#[test]
fn asl() {
    fuzz("Asl");
}
