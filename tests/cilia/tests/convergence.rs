//! Temporal convergence of the stable coupling scheme through the master: `Filament` and `Rft`
//! coupled by Gauss-Seidel (structure first) with the implicit interface (`Frest`, `R`;
//! co-rotated `R`, the packaged preset) beat from rest for one cycle; the centreline at the
//! end of the cycle converges at second order in the communication step against a run at
//! 51,200 steps per cycle.
//!
//! Measured (shared 2-core machine, 12/2026): error / L 4.74e-5, 1.25e-5, 3.32e-6, 8.67e-7 at
//! 200, 400, 800, 1600 steps per cycle: orders 1.93, 1.91, 1.94, and 1.97 from 1600 to 3200.
//! The impulsive start from rest (the active moment switched on at t = 0 on a straight
//! cilium) makes the orders approach 2 from below; the in-process study of
//! `crates/filament/tests/convergence.rs` starts from a moving state and sees 2.05.

use metachron_cilia_tests::{
    Algorithm, CiliaScenario, Packaged, Run, fmu, max_distance, positions,
};

fn beat(steps_per_cycle: u64, cycles: u64) -> Run {
    beat_with(Algorithm::GaussSeidel, steps_per_cycle, cycles)
}

fn beat_with(algorithm: Algorithm, steps_per_cycle: u64, cycles: u64) -> Run {
    let nodes = Packaged::read().nodes();
    let mut s = CiliaScenario::beat(
        fmu("Filament"),
        fmu("Rft"),
        steps_per_cycle,
        cycles,
        positions(1, nodes),
    );
    s.every = steps_per_cycle;
    s.algorithm = algorithm;
    s.run().completed()
}

#[test]
fn gauss_seidel_with_the_implicit_interface_is_second_order() {
    let p = Packaged::read();
    let names = positions(1, p.nodes());
    let reference = beat(51_200, 1);
    let steps = [200, 400, 800, 1600];
    let errors: Vec<f64> = steps
        .iter()
        .map(|&n| max_distance(&beat(n, 1), &reference, &names) / p.filament.length)
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    for ((n, e), o) in steps
        .iter()
        .zip(&errors)
        .zip(std::iter::once(&f64::NAN).chain(&orders))
    {
        println!("{n:4} steps/cycle: centreline error / L {e:.3e}, observed order {o:.3}");
    }
    for order in &orders {
        assert!(
            (order - 2.0).abs() < 0.2,
            "observed order {order} ({orders:?})"
        );
    }
    let finest = orders[orders.len() - 1];
    assert!(
        (finest - 2.0).abs() < 0.1,
        "observed order {finest} on the finest pair ({orders:?})"
    );
}

/// Aitken strong coupling iterates each step with rollback until the interface inputs (`r`,
/// `v` of the fluid; `Frest`, `R` of the structure) stop changing, so the structure sees `R` at
/// the end of the step. It must not rotate that `R` again (the co-rotation starts from the
/// orientation `R` was evaluated at): then the converged step is the monolithic one, second
/// order and equal to the Gauss-Seidel pass, which is exact for RFT. Rotating it from the
/// start-of-step tangent made Aitken first order (error / L 7.3e-3 at 200 steps per cycle over
/// the third cycle, against 2.4e-4).
#[test]
fn aitken_with_the_implicit_interface_is_second_order_and_equals_gauss_seidel() {
    let p = Packaged::read();
    let names = positions(1, p.nodes());
    let reference = beat(51_200, 1);
    let steps = [200, 400, 800];
    let mut errors = Vec::new();
    for &n in &steps {
        let aitken = beat_with(Algorithm::Aitken, n, 1);
        let gs = beat(n, 1);
        let gap = max_distance(&aitken, &gs, &names) / p.filament.length;
        let e = max_distance(&aitken, &reference, &names) / p.filament.length;
        println!(
            "aitken, {n:4} steps/cycle: {:.2} iterations per step, error / L {e:.3e}, \
             distance from gauss-seidel / L {gap:.1e}",
            aitken.summary.iterations as f64 / aitken.summary.steps as f64
        );
        assert!(
            gap < 1e-3 * e,
            "aitken differs from gauss-seidel by {gap:e} L, error {e:e} L"
        );
        errors.push(e);
    }
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (order - 2.0).abs() < 0.2,
            "observed order {order} ({errors:?})"
        );
    }
}
