//! Phase adaptation of the reduced filament: the work of its active moment as a function of
//! the phase (`Filament::active_work_harmonics`), checked against quadrature and against the
//! active power; and the phase rules of `metachron_interface::phase` on two cilia that feel
//! each other in the Stokeslet fluid, with the work measured independently at the interface.

use metachron_filament::{
    Filament, FilamentConfig, FilamentState, FluidLoads, NodeLoads, ResistiveForceTheory, RftConfig,
};
use metachron_interface::phase::{PhaseAdaptation, PhaseRule, WorkHarmonics};
use metachron_stokeslet::{CiliumLoads, StokesletConfig, StokesletFluid};
use std::f64::consts::{PI, TAU};

fn airway() -> Filament {
    Filament::new(FilamentConfig::airway()).unwrap()
}

/// One cilium in RFT over `cycles` cycles at `n` steps per cycle: the sum of the harmonics'
/// W at the own phase over the last cycle, and the integral of the active power over it.
fn cycle_work(n: usize, cycles: usize) -> (f64, f64) {
    let f = airway();
    let fluid = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let dt = 1.0 / (f.active().frequency * n as f64);
    let phi = 0.7;
    let mut state = FilamentState::new(&f, [0.0; 3], phi, 0.0).unwrap();
    let mut loads = FluidLoads::zeros(f.nodes());
    fluid
        .evaluate(0.0, state.positions(), state.velocities(), &mut loads)
        .unwrap();
    let (mut w, mut power) = (0.0, 0.0);
    for k in 0..n * cycles {
        let before = state.clone();
        let l = NodeLoads {
            force: &loads.force_at_rest,
            resistance: Some(&loads.resistance),
        };
        f.step(&mut state, dt, &l).unwrap();
        fluid
            .evaluate(
                state.time(),
                state.positions(),
                state.velocities(),
                &mut loads,
            )
            .unwrap();
        if k >= n * (cycles - 1) {
            let (alpha, beta) = f.active_work_harmonics(&before, &state).unwrap();
            w += WorkHarmonics { alpha, beta }.work(phi);
            power += state.active_power() * dt;
        }
    }
    (w, power)
}

#[test]
fn active_work_is_the_quadrature_of_its_definition_and_the_power_over_a_cycle() {
    let f = airway();
    let fluid = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let dt = 2e-3;
    let mut state = FilamentState::new(&f, [0.0; 3], 0.3, 0.0).unwrap();
    let mut loads = FluidLoads::zeros(f.nodes());
    for _ in 0..3 {
        fluid
            .evaluate(
                state.time(),
                state.positions(),
                state.velocities(),
                &mut loads,
            )
            .unwrap();
        let l = NodeLoads {
            force: &loads.force_at_rest,
            resistance: Some(&loads.resistance),
        };
        f.step(&mut state, dt, &l).unwrap();
    }
    let before = state.clone();
    fluid
        .evaluate(
            state.time(),
            state.positions(),
            state.velocities(),
            &mut loads,
        )
        .unwrap();
    let l = NodeLoads {
        force: &loads.force_at_rest,
        resistance: Some(&loads.resistance),
    };
    f.step(&mut state, dt, &l).unwrap();
    let (alpha, beta) = f.active_work_harmonics(&before, &state).unwrap();
    let w = WorkHarmonics { alpha, beta };
    // midpoint quadrature in ξ of the definition, at several phases
    let (h, length, active) = (f.segment_length(), 7.0e-6, f.active().clone());
    let omega = active.angular_frequency();
    let bend = |a: &[f64], b: usize| a[b] - if b == 0 { 0.0 } else { a[b - 1] };
    for phi in [0.0, 0.3, -2.0, 4.0] {
        let nq = 20_000;
        let mut brute = 0.0;
        for b in 0..f.segments() {
            let s = b as f64 * h;
            let d = bend(state.angles(), b) - bend(before.angles(), b);
            // m_1 from the moment itself: M at cos = 1 less M at cos = -1, halved
            let k = active.wavenumber;
            let m1 = 0.5
                * (active.moment(s, 0.0, length, -k * s)
                    - active.moment(s, 0.0, length, PI - k * s));
            for q in 0..nq {
                let xi = (q as f64 + 0.5) / nq as f64;
                let t = before.time() + xi * dt;
                brute += m1 * (active.wavenumber * s - omega * t + phi).cos() * d / nq as f64;
            }
        }
        assert!(
            (w.work(phi) - brute).abs() < 1e-8 * w.amplitude(),
            "phi {phi}: {} vs {brute}",
            w.work(phi)
        );
    }
    // over a periodic cycle W at the own phase is the active work, to second order in the
    // step: the static moment does no work over a cycle, and the power (M at t^{n+1} times
    // the BDF2 rate) and the mid-step W differ at O(Δt²)
    let (w200, p200) = cycle_work(200, 5);
    let (w400, p400) = cycle_work(400, 5);
    let (e200, e400) = ((w200 - p200) / p200, (w400 - p400) / p400);
    let order = (e200 / e400).abs().log2();
    println!(
        "cycle work: W {w200:.6e} vs power integral {p200:.6e} J at 200 steps/cycle \
         ({e200:.2e}), {e400:.2e} at 400, order {order:.2}"
    );
    assert!(e200.abs() < 1e-2 && e400.abs() < e200.abs());
    assert!(order > 1.8, "order {order}");
}

/// Two airway cilia 2 µm apart across the beat plane (bases along z, each beating in its own
/// plane) in the Stokeslet fluid, Gauss-Seidel through the implicit interface, with phase
/// adaptation by `rule` (or none). Returns per cycle the work done on the liquid by both
/// cilia, `−Σ F·v dt` from the fluid's forces at the velocities it received (the independent
/// measure), the active work (Σ power dt), and the phase difference at its end.
fn pair(
    rule: Option<PhaseRule>,
    lag: f64,
    spacing: f64,
    cycles: usize,
) -> Vec<(f64, f64, f64, f64)> {
    let f = airway();
    let mut fluid = StokesletFluid::new(StokesletConfig::airway()).unwrap();
    let steps = 200;
    let freq = f.active().frequency;
    let dt = 1.0 / (freq * steps as f64);
    let bases = [[0.0, 0.0, 0.0], [0.0, 0.0, spacing]];
    let mut states: Vec<FilamentState> = bases
        .iter()
        .enumerate()
        .map(|(i, b)| FilamentState::new(&f, *b, i as f64 * lag, 0.0).unwrap())
        .collect();
    let mut adapt: Vec<Option<PhaseAdaptation>> = (0..2)
        .map(|_| rule.map(|r| PhaseAdaptation::new(r, 0.1 * TAU * freq, 1.0 / freq).unwrap()))
        .collect();
    let mut loads = vec![CiliumLoads::zeros(f.nodes()); 2];
    let eval = |states: &[FilamentState], fluid: &mut StokesletFluid, out: &mut [CiliumLoads]| {
        let r: Vec<_> = states.iter().map(|s| s.positions().to_vec()).collect();
        let v: Vec<_> = states.iter().map(|s| s.velocities().to_vec()).collect();
        fluid.evaluate(&r, &v, out).unwrap();
    };
    eval(&states, &mut fluid, &mut loads);
    let mut out = Vec::new();
    let (mut fluid_work, mut active_work) = (0.0, 0.0);
    for k in 1..=steps * cycles {
        for (i, s) in states.iter_mut().enumerate() {
            let before = s.clone();
            let l = NodeLoads {
                force: &loads[i].force_at_rest,
                resistance: Some(&loads[i].resistance),
            };
            f.step(s, dt, &l).unwrap();
            active_work += s.active_power() * dt;
            if let Some(a) = &mut adapt[i] {
                let (alpha, beta) = f.active_work_harmonics(&before, s).unwrap();
                let next = a.update(s.phase_offset(), &WorkHarmonics { alpha, beta }, dt);
                s.set_phase_offset(next).unwrap();
            }
        }
        eval(&states, &mut fluid, &mut loads);
        for (s, l) in states.iter().zip(&loads) {
            for (v, force) in s.velocities().iter().zip(&l.force) {
                fluid_work -= (v[0] * force[0] + v[1] * force[1] + v[2] * force[2]) * dt;
            }
        }
        if k % steps == 0 {
            let dphi = states[1].phase_offset() - states[0].phase_offset();
            let psi = f.beat_phase(&states[0]) + f.beat_phase(&states[1]);
            out.push((fluid_work, active_work, dphi, psi / 2.0));
            fluid_work = 0.0;
            active_work = 0.0;
        }
    }
    out
}

#[test]
fn two_cilia_in_the_stokeslet_fluid() {
    let cycles = 8;
    let lag = PI / 2.0;
    let fixed = pair(None, lag, 2e-6, cycles);
    let gradient = pair(Some(PhaseRule::Gradient), lag, 2e-6, cycles);
    // the same rule on the same two cilia 1 mm apart: each as if alone
    let alone = pair(Some(PhaseRule::Gradient), lag, 1e-3, cycles);
    for (k, ((a, b), c)) in fixed.iter().zip(&gradient).zip(&alone).enumerate() {
        println!(
            "cycle {}: fixed: liquid {:.4e} J, active {:.4e} J | gradient: liquid {:.4e} J, \
             dphi {:.4}, psi {:.3} | alone: liquid {:.4e} J, dphi {:.4}",
            k + 1,
            a.0,
            a.1,
            b.0,
            b.2,
            b.3,
            c.0,
            c.2
        );
    }
    // the independent measure: over a periodic cycle of fixed phases the work done on the
    // liquid (fluid forces and node velocities at the interface) is the active work, to the
    // one-step lag of the Gauss-Seidel coupling
    let (liquid, active, ..) = fixed[cycles - 1];
    println!("fixed phases: liquid / active work {:.4}", liquid / active);
    assert!((liquid / active - 1.0).abs() < 0.03);
    // phase adaptation reduces the work done on the liquid per unit time (last 4 cycles) ...
    let last = |r: &[(f64, f64, f64, f64)]| r[cycles - 4..].iter().map(|c| c.0).sum::<f64>();
    let (w_fixed, w_adapt, w_alone) = (last(&fixed), last(&gradient), last(&alone));
    println!(
        "work on the liquid over cycles 5-8: fixed {w_fixed:.4e} J, adapted {w_adapt:.4e} J \
         ({:+.2} %), adapted alone {w_alone:.4e} J ({:+.2} %)",
        100.0 * (w_adapt / w_fixed - 1.0),
        100.0 * (w_alone / w_fixed - 1.0)
    );
    assert!(w_adapt < w_fixed && w_alone < w_fixed);
    // ... by beating slower: the rule descends W at up to its rate bound, 0.1 ω, so the beat
    // phase falls behind by at most 0.1 x 2π per cycle (per beat cycle the work is not lower)
    let psi = |r: &[(f64, f64, f64, f64)]| r[cycles - 1].3 - r[cycles - 5].3;
    let per_beat = |r: &[(f64, f64, f64, f64)]| last(r) / (psi(r) / TAU);
    let deficit = fixed[cycles - 1].3 - gradient[cycles - 1].3;
    println!(
        "beat phase behind the fixed beat after {cycles} cycles: {deficit:.3} rad (bound {:.3}); \
         work per beat cycle: fixed {:.4e} J, adapted {:.4e} J",
        0.1 * TAU * cycles as f64,
        per_beat(&fixed),
        per_beat(&gradient)
    );
    assert!(deficit > 0.0 && deficit <= 0.1 * TAU * cycles as f64 * (1.0 + 1e-9));
    // the interaction moves the phase difference; alone it stays (to the start transient)
    let drift = |r: &[(f64, f64, f64, f64)]| r[cycles - 1].2 - r[1].2;
    println!(
        "phase difference change, cycles 2-8: pair {:.2e} rad, alone {:.2e} rad",
        drift(&gradient),
        drift(&alone)
    );
    assert!(drift(&gradient).abs() > 10.0 * drift(&alone).abs());
}
