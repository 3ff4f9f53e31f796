//! Stability through the master: a bent cilium (`FilamentPassive`, `cilium[1].theta0 = 0.02`
//! rad) released in the RFT fluid (`Rft`), 2000 Gauss-Seidel steps. With the implicit
//! interface the relaxation is stable at any step, up to 0.1 s (1.4 beat cycles per step).
//! The paper's explicit splitting (the fluid force lagged, `R = 0`), whether by the fluid's
//! `implicit_interface = false` or by wiring `F` to `Frest`, is stable only below
//! 4 m / (zeta_n l) = 4 rho pi a^2 / zeta_n = 3.69e-8 s, the BDF2 bound of an explicit damper on
//! the lumped node mass (`docs/coupling.md`): it must pass at 3.0e-8 s and fail at 4.5e-8 s.

use metachron_cilia_tests::{CiliaScenario, Packaged, bending_energy, fmu, positions};

const STEPS: u64 = 2000;

/// Bending energy at the start and the end, or why the run stopped.
fn relax(dt: f64, implicit: bool, force_to_frest: bool) -> Result<(f64, f64), String> {
    let p = Packaged::read();
    let names = positions(1, p.nodes());
    let mut s = CiliaScenario::passive(0.02, dt, STEPS as f64 * dt, names.clone());
    s.fluid = Some(fmu("Rft"));
    s.implicit_interface = implicit;
    s.force_to_frest = force_to_frest;
    s.every = STEPS;
    let run = s.run();
    if let Some(e) = run.error {
        return Err(e);
    }
    assert_eq!(run.summary.steps, STEPS);
    let energy = |row: &[f64]| {
        let xy: Vec<f64> = names.iter().map(|n| row[run.column(n)]).collect();
        bending_energy(&p, &xy)
    };
    Ok((energy(&run.rows[0]), energy(&run.rows[run.rows.len() - 1])))
}

fn stable(dt: f64, implicit: bool, force_to_frest: bool) -> bool {
    match relax(dt, implicit, force_to_frest) {
        Ok((first, last)) => last <= first,
        Err(_) => false,
    }
}

#[test]
fn implicit_interface_is_stable_at_every_step_up_to_a_tenth_of_a_second() {
    let p = Packaged::read();
    let tau = p.zeta_normal() * p.filament.length.powi(4) / (12.362 * p.filament.bending_rigidity);
    for dt in [1e-8, 1e-6, 1e-4, 1e-3, 1e-2, 1e-1] {
        let (first, last) = relax(dt, true, false).unwrap_or_else(|e| panic!("dt = {dt:e} s: {e}"));
        println!("implicit interface, dt = {dt:.0e} s: bending energy {first:.3e} -> {last:.3e} J");
        assert!(last <= first, "dt = {dt:e} s: bending energy grew");
        // Every bending mode decays, the first (time constant tau) slowest: the energy falls
        // at least like exp(-2 t / tau) (1 % for the 0.4 % discretisation error of tau).
        let t = STEPS as f64 * dt;
        let bound = 1.01 * (-2.0 * t / tau).exp();
        assert!(
            last / first <= bound,
            "dt = {dt:e} s: energy ratio {} above the first mode's {bound}",
            last / first
        );
    }
}

#[test]
fn explicit_splitting_is_stable_only_below_the_explicit_damper_bound() {
    let p = Packaged::read();
    let f = &p.filament;
    let bound = 4.0 * f.density * std::f64::consts::PI * f.radius.powi(2) / p.zeta_normal();
    println!("explicit damper bound 4 rho pi a^2 / zeta_n = {bound:.3e} s");
    assert!((bound - 3.69e-8).abs() < 0.01e-8, "bound {bound:e} s");
    for (label, implicit, force_to_frest) in [
        ("implicit_interface = false", false, false),
        ("F wired to Frest", false, true),
    ] {
        assert!(
            stable(0.81 * bound, implicit, force_to_frest),
            "{label}: unstable at 0.81 x bound"
        );
        assert!(
            !stable(1.22 * bound, implicit, force_to_frest),
            "{label}: stable at 1.22 x bound"
        );
        let err = relax(1e-5, implicit, force_to_frest).expect_err("a beat-resolving step fails");
        println!(
            "{label}: stable at {:.2e} s, not at {:.2e} s; at 1e-5 s: {err}",
            0.81 * bound,
            1.22 * bound
        );
    }
}
