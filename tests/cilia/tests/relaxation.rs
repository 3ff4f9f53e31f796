//! A clamped filament released from a small bend in the resistive-force fluid, through the
//! master: `FilamentPassive` (instance `cilia`, started bent by its parameter
//! `cilium[1].theta0`) and `Rft` (instance `fluid`), Gauss-Seidel with the implicit interface.
//! Once the higher modes are gone (the second relaxes 39 times faster) the tip decays as
//! exp(-t / tau) with the first-mode time constant of an Euler-Bernoulli beam in local drag,
//! tau = zeta_n L^4 / (12.362 EI) ((beta_1 L)^4 = 1.8751^4 = 12.362).

use metachron_cilia_tests::{Algorithm, CiliaScenario, Packaged, fmu};

/// Time constant fitted to ln(tip y) on [0.5 tau, 2.5 tau] \[s\], and tau predicted \[s\].
fn relaxation_time(algorithm: Algorithm, steps_per_tau: u64) -> (f64, f64) {
    let p = Packaged::read();
    let (l, ei) = (p.filament.length, p.filament.bending_rigidity);
    let tau = p.zeta_normal() * l.powi(4) / (12.362 * ei);
    let tip_y = format!("cilia.cilium[1].r[{},2]", p.nodes());
    // A circular arc turning by 0.02 rad: tip deflection 1% of L, amplitude nonlinearity O(1e-4).
    let scenario = CiliaScenario {
        structure: fmu("FilamentPassive"),
        fluid: Some(fmu("Rft")),
        step: tau / steps_per_tau as f64,
        stop_time: 2.5 * tau,
        algorithm,
        implicit_interface: true,
        force_to_frest: false,
        coupling_extra: String::new(),
        structure_parameters: vec![("cilium[1].theta0".to_owned(), 0.02)],
        recorded: vec![tip_y.clone()],
        every: 1,
    };
    let run = scenario.run().completed();
    let (t, y) = (run.times(), run.series(&tip_y));
    assert!(
        (y[0] - l * (1.0 - 0.02_f64.cos()) / 0.02).abs() < 1e-3 * y[0],
        "initial tip deflection {:e} m is not that of the 0.02 rad arc",
        y[0]
    );
    let (mut sx, mut sy, mut sxx, mut sxy, mut count) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&t, &y) in t.iter().zip(&y) {
        if t >= 0.5 * tau - 1e-12 * tau {
            let ly = y.ln();
            sx += t;
            sy += ly;
            sxx += t * t;
            sxy += t * ly;
            count += 1.0;
        }
    }
    let slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
    (-1.0 / slope, tau)
}

#[test]
fn first_mode_relaxes_with_the_beam_time_constant_within_three_percent() {
    let (measured, predicted) = relaxation_time(Algorithm::GaussSeidel, 400);
    let err = (measured - predicted).abs() / predicted;
    println!(
        "through the master (gauss-seidel, implicit interface): tau {measured:.6e} s, \
         zeta_n L^4/(12.362 EI) = {predicted:.6e} s, relative error {err:.3e}"
    );
    assert!(err < 0.03, "relative error {err}");
}
