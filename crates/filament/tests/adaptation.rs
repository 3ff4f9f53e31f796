//! Phase adaptation of the reduced filament: the work of its active moment as a function of
//! the phase (`Filament::active_work_harmonics`), checked against quadrature and against the
//! active power; and the phase rules of `metachron_interface::phase` on two cilia that feel
//! each other in the Stokeslet fluid, with the work measured independently at the interface.

use metachron_filament::{
    Filament, FilamentConfig, FilamentState, FluidLoads, NodeLoads, ResistiveForceTheory, RftConfig,
};
use metachron_interface::phase::{
    LoadAdaptation, PhaseAdaptation, PhaseRule, PowerProfile, WorkHarmonics,
};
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

/// The liquid around a pair of cilia.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Liquid {
    /// The Stokeslet fluid: the cilia feel each other's flow.
    Stokeslet,
    /// Resistive-force theory: each cilium feels only its own motion.
    Rft,
}

/// How the phases of a pair change.
#[derive(Debug, Clone, Copy)]
enum Rule {
    /// They do not.
    Fixed,
    /// A rule on the work of the active moment.
    Work(PhaseRule),
    /// The load rule at `rate = λ ω`, λ given.
    Load(f64),
}

/// One beat cycle of a pair.
#[derive(Debug, Clone, Copy)]
struct Cycle {
    /// Work done on the liquid by both cilia over the cycle, `−Σ F·v dt` \[J\].
    liquid: f64,
    /// Active work of both cilia over the cycle, `Σ P dt` \[J\].
    active: f64,
    /// Active work of each cilium over the cycle \[J\].
    active_each: [f64; 2],
    /// Phase offset of cilium 2 less that of cilium 1 at the end of the cycle \[rad\].
    dphi: f64,
    /// Beat phase of each cilium at the end of the cycle \[rad\].
    psi: [f64; 2],
    /// Phase offset of cilium 2 less that of cilium 1, averaged over the cycle's steps
    /// \[rad\]: free of the modulation within a beat that the value at one instant carries.
    mean_dphi: f64,
    /// Beat phase of each cilium averaged over the cycle's steps \[rad\].
    mean_psi: [f64; 2],
}

/// The isolated airway cilium's power profile at `steps` steps per cycle in RFT.
fn reference(f: &Filament, steps: usize) -> PowerProfile {
    let rft = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let alone = f.isolated_power(&rft, steps).unwrap();
    PowerProfile::from_samples(&alone.samples).unwrap()
}

/// Two airway cilia `spacing` apart across the beat plane (bases along z, each beating in its
/// own plane) in `liquid`, Gauss-Seidel through the implicit interface at `steps` steps per
/// cycle, the phase of cilium 2 `lag` behind, with phase adaptation by `rule`. Per cycle the
/// work done on the liquid, `−Σ F·v dt` from the fluid's forces at the velocities it
/// received (the independent measure), the active work, the phase difference at its end.
fn pair(
    rule: Rule,
    lag: f64,
    spacing: f64,
    cycles: usize,
    steps: usize,
    liquid: Liquid,
) -> Vec<Cycle> {
    pair_at(rule, lag, [0.0, 0.0, spacing], cycles, steps, liquid)
}

/// [`pair`] with the base of cilium 2 at `base` (cilium 1 at the origin).
fn pair_at(
    rule: Rule,
    lag: f64,
    base: [f64; 3],
    cycles: usize,
    steps: usize,
    liquid: Liquid,
) -> Vec<Cycle> {
    let f = airway();
    let mut fluid = StokesletFluid::new(StokesletConfig::airway()).unwrap();
    let rft = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let freq = f.active().frequency;
    let dt = 1.0 / (freq * steps as f64);
    let bases = [[0.0, 0.0, 0.0], base];
    let mut states: Vec<FilamentState> = bases
        .iter()
        .enumerate()
        .map(|(i, b)| FilamentState::new(&f, *b, i as f64 * lag, 0.0).unwrap())
        .collect();
    let mut adapt: Vec<Option<PhaseAdaptation>> = (0..2)
        .map(|_| match rule {
            Rule::Work(r) => Some(PhaseAdaptation::new(r, 0.1 * TAU * freq, 1.0 / freq).unwrap()),
            _ => None,
        })
        .collect();
    // the load rule acts from the end of the first cycle (the start from rest is no load)
    let load = match rule {
        Rule::Load(lambda) => Some(
            LoadAdaptation::new(lambda * TAU * freq, reference(&f, steps), 1.0 / freq).unwrap(),
        ),
        _ => None,
    };
    let mut loads = vec![CiliumLoads::zeros(f.nodes()); 2];
    let mut eval = |states: &[FilamentState], out: &mut [CiliumLoads]| match liquid {
        Liquid::Stokeslet => {
            let r: Vec<_> = states.iter().map(|s| s.positions().to_vec()).collect();
            let v: Vec<_> = states.iter().map(|s| s.velocities().to_vec()).collect();
            fluid.evaluate(&r, &v, out).unwrap();
        }
        Liquid::Rft => {
            for (s, o) in states.iter().zip(out.iter_mut()) {
                let mut l = FluidLoads::zeros(f.nodes());
                rft.evaluate(s.time(), s.positions(), s.velocities(), &mut l)
                    .unwrap();
                (o.force, o.force_at_rest, o.resistance) = (l.force, l.force_at_rest, l.resistance);
            }
        }
    };
    eval(&states, &mut loads);
    let mut out = Vec::new();
    let (mut fluid_work, mut active_work, mut sum_dphi) = (0.0, [0.0; 2], 0.0);
    let mut sum_psi = [0.0; 2];
    for k in 1..=steps * cycles {
        for (i, s) in states.iter_mut().enumerate() {
            let before = s.clone();
            let l = NodeLoads {
                force: &loads[i].force_at_rest,
                resistance: Some(&loads[i].resistance),
            };
            f.step(s, dt, &l).unwrap();
            active_work[i] += s.active_power() * dt;
            if let Some(a) = &mut adapt[i] {
                let (alpha, beta) = f.active_work_harmonics(&before, s).unwrap();
                let next = a.update(s.phase_offset(), &WorkHarmonics { alpha, beta }, dt);
                s.set_phase_offset(next).unwrap();
            }
            if let Some(a) = &load {
                let psi = f.beat_phase(s);
                let next = a.update(s.phase_offset(), psi, s.active_power(), s.time(), dt);
                s.set_phase_offset(next).unwrap();
            }
        }
        eval(&states, &mut loads);
        sum_dphi += states[1].phase_offset() - states[0].phase_offset();
        for (sum, s) in sum_psi.iter_mut().zip(&states) {
            *sum += f.beat_phase(s);
        }
        for (s, l) in states.iter().zip(&loads) {
            for (v, force) in s.velocities().iter().zip(&l.force) {
                fluid_work -= (v[0] * force[0] + v[1] * force[1] + v[2] * force[2]) * dt;
            }
        }
        if k % steps == 0 {
            out.push(Cycle {
                liquid: fluid_work,
                active: active_work[0] + active_work[1],
                active_each: active_work,
                dphi: states[1].phase_offset() - states[0].phase_offset(),
                psi: [f.beat_phase(&states[0]), f.beat_phase(&states[1])],
                mean_dphi: sum_dphi / steps as f64,
                mean_psi: sum_psi.map(|p| p / steps as f64),
            });
            sum_psi = [0.0; 2];
            fluid_work = 0.0;
            active_work = [0.0; 2];
            sum_dphi = 0.0;
        }
    }
    out
}

/// The mean beat phase of the pair at the end of a cycle.
fn mean_psi(c: &Cycle) -> f64 {
    0.5 * (c.psi[0] + c.psi[1])
}

#[test]
fn two_cilia_in_the_stokeslet_fluid() {
    let cycles = 8;
    let lag = PI / 2.0;
    let (gradient_rule, stokeslet) = (Rule::Work(PhaseRule::Gradient), Liquid::Stokeslet);
    let fixed = pair(Rule::Fixed, lag, 2e-6, cycles, 200, stokeslet);
    let gradient = pair(gradient_rule, lag, 2e-6, cycles, 200, stokeslet);
    // the same rule on the same two cilia 1 mm apart: each as if alone
    let alone = pair(gradient_rule, lag, 1e-3, cycles, 200, stokeslet);
    for (k, ((a, b), c)) in fixed.iter().zip(&gradient).zip(&alone).enumerate() {
        println!(
            "cycle {}: fixed: liquid {:.4e} J, active {:.4e} J | gradient: liquid {:.4e} J, \
             dphi {:.4}, psi {:.3} | alone: liquid {:.4e} J, dphi {:.4}",
            k + 1,
            a.liquid,
            a.active,
            b.liquid,
            b.dphi,
            mean_psi(b),
            c.liquid,
            c.dphi
        );
    }
    // the independent measure: over a periodic cycle of fixed phases the work done on the
    // liquid (fluid forces and node velocities at the interface) is the active work, to the
    // one-step lag of the Gauss-Seidel coupling
    let Cycle { liquid, active, .. } = fixed[cycles - 1];
    println!("fixed phases: liquid / active work {:.4}", liquid / active);
    assert!((liquid / active - 1.0).abs() < 0.03);
    // phase adaptation reduces the work done on the liquid per unit time (last 4 cycles) ...
    let last = |r: &[Cycle]| r[cycles - 4..].iter().map(|c| c.liquid).sum::<f64>();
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
    let psi = |r: &[Cycle]| mean_psi(&r[cycles - 1]) - mean_psi(&r[cycles - 5]);
    let per_beat = |r: &[Cycle]| last(r) / (psi(r) / TAU);
    let deficit = mean_psi(&fixed[cycles - 1]) - mean_psi(&gradient[cycles - 1]);
    println!(
        "beat phase behind the fixed beat after {cycles} cycles: {deficit:.3} rad (bound {:.3}); \
         work per beat cycle: fixed {:.4e} J, adapted {:.4e} J",
        0.1 * TAU * cycles as f64,
        per_beat(&fixed),
        per_beat(&gradient)
    );
    assert!(deficit > 0.0 && deficit <= 0.1 * TAU * cycles as f64 * (1.0 + 1e-9));
    // the interaction moves the phase difference; alone it stays (to the start transient)
    let drift = |r: &[Cycle]| r[cycles - 1].dphi - r[1].dphi;
    println!(
        "phase difference change, cycles 2-8: pair {:.2e} rad, alone {:.2e} rad",
        drift(&gradient),
        drift(&alone)
    );
    assert!(drift(&gradient).abs() > 10.0 * drift(&alone).abs());
}

/// The number of cycles after which the cycle-mean |Δφ| stays below `within` \[rad\].
fn cycles_to_lock(r: &[Cycle], within: f64) -> Option<usize> {
    match r.iter().rposition(|c| c.mean_dphi.abs() >= within) {
        None => Some(0),
        Some(k) if k + 1 < r.len() => Some(k + 1),
        Some(_) => None,
    }
}

/// The load rule (`"load"`, `metachron_interface::phase::LoadAdaptation`) on the pair of
/// `two_cilia_in_the_stokeslet_fluid`: in the Stokeslet fluid 2 µm apart the phase
/// difference falls to 0 (in phase) from a quarter cycle either way and from near antiphase;
/// the same pair 1 mm apart, and in RFT, keeps its phase difference. Phase differences are
/// cycle means (the value at one instant carries the rule's modulation within a beat).
#[test]
fn two_cilia_phase_lock_under_the_load_rule() {
    let (cycles, steps, lambda) = (20, 200, 0.5);
    let (stokeslet, near) = (Liquid::Stokeslet, 2e-6);
    let load = Rule::Load(lambda);
    let print = |name: &str, r: &[Cycle]| {
        let d: Vec<String> = r.iter().map(|c| format!("{:.4}", c.mean_dphi)).collect();
        println!("{name}: cycle-mean dphi {}", d.join(" "));
    };
    // the averaged theory: with fixed phases `lag` apart the rule would change the phase
    // difference by lambda 2 pi (W_behind - W_ahead) / W_alone per cycle, W the active work
    // per cycle; a quarter cycle apart the cilium ahead does more than alone, the one behind
    // less, so the one behind speeds up
    let period = 1.0 / airway().active().frequency;
    let clock = std::time::Instant::now();
    let rft = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let isolated = airway().isolated_power(&rft, steps).unwrap();
    println!(
        "isolated reference: periodic to {:.1e} after {} cycles, {:.1} ms",
        isolated.change,
        isolated.cycles,
        1e3 * clock.elapsed().as_secs_f64()
    );
    assert!(isolated.change < 1e-6);
    let alone = reference(&airway(), steps).mean() * period;
    let predict = |lag: f64| {
        let fixed = pair(Rule::Fixed, lag, near, 3, steps, stokeslet);
        let [ahead, behind] = fixed[2].active_each;
        (ahead, behind, lambda * TAU * (behind - ahead) / alone)
    };
    let (ahead, behind, predicted) = predict(PI / 2.0);
    println!(
        "fixed phases a quarter cycle apart: active work per cycle {ahead:.4e} J ahead, \
         {behind:.4e} J behind, {alone:.4e} J alone; predicted change of dphi per cycle \
         {predicted:.4} rad"
    );
    assert!(behind < alone && alone < ahead && predicted < 0.0);
    // the pair in the Stokeslet fluid from a quarter cycle either way and from near antiphase
    for lag in [PI / 2.0, -PI / 2.0, 3.0] {
        let r = pair(load, lag, near, cycles, steps, stokeslet);
        print(&format!("Stokeslet, 2 um, lag {lag:.4}"), &r);
        let to_lock = cycles_to_lock(&r, 0.1);
        let rate = (r[cycles - 1].mean_dphi / r[cycles - 6].mean_dphi).powf(0.2);
        println!("  cycles to |dphi| < 0.1 rad: {to_lock:?}; contraction per cycle {rate:.4}");
        // in phase, monotonically, geometrically at the end
        assert!(r[cycles - 1].mean_dphi.abs() < 0.1);
        assert!(
            r[1..]
                .windows(2)
                .all(|w| w[1].mean_dphi.abs() < w[0].mean_dphi.abs())
        );
        assert!(rate > 0.0 && rate < 0.8, "contraction {rate}");
        assert!(to_lock.is_some_and(|k| k <= 19));
        if lag == PI / 2.0 {
            // cycle 2 to 3 against the averaged theory at their mean phase difference:
            // slower, since a cilium that speeds up also spends more power
            let change = r[2].mean_dphi - r[1].mean_dphi;
            let at = 0.5 * (r[2].mean_dphi + r[1].mean_dphi);
            let (.., predicted) = predict(at);
            println!(
                "  cycle 2 to 3: change {change:.4} rad, predicted at {at:.4}: {predicted:.4}"
            );
            assert!(change / predicted > 0.5 && change / predicted < 1.0);
        }
    }
    // the controls: the same pair 1 mm apart, and in RFT
    let apart = pair(load, PI / 2.0, 1e-3, cycles, steps, stokeslet);
    let local = pair(load, PI / 2.0, near, cycles, steps, Liquid::Rft);
    print("Stokeslet, 1 mm", &apart);
    print("RFT, 2 um", &local);
    let change = |r: &[Cycle]| {
        r[2..]
            .iter()
            .map(|c| (c.mean_dphi - r[2].mean_dphi).abs())
            .fold(0.0, f64::max)
    };
    let (c_apart, c_local) = (change(&apart), change(&local));
    println!("largest change of dphi after cycle 3: 1 mm {c_apart:.2e} rad, RFT {c_local:.2e} rad");
    assert!(c_apart < 1e-3 && c_local < 1e-4);
    // alone in RFT the cilium beats as the reference: at omega
    let omega = TAU * airway().active().frequency;
    let frequency = |r: &[Cycle], i: usize| {
        (r[cycles - 1].mean_psi[i] - r[2].mean_psi[i]) / ((cycles - 3) as f64 * period * omega)
            - 1.0
    };
    for i in 0..2 {
        println!(
            "cilium {}: beat frequency / omega - 1, cycles 3-20: RFT {:.2e}, 1 mm {:.2e}",
            i + 1,
            frequency(&local, i),
            frequency(&apart, i)
        );
        assert!(frequency(&local, i).abs() < 1e-6);
    }
    // the rate is sublinear in lambda, and independent of the step to first order (the
    // one-step lag of the Gauss-Seidel coupling)
    let base = pair(load, PI / 2.0, near, 10, steps, stokeslet);
    let half = pair(
        Rule::Load(0.5 * lambda),
        PI / 2.0,
        near,
        10,
        steps,
        stokeslet,
    );
    let fine = pair(load, PI / 2.0, near, 10, 2 * steps, stokeslet);
    let finer = pair(load, PI / 2.0, near, 10, 4 * steps, stokeslet);
    let decay = |r: &[Cycle]| (r[1].mean_dphi / r[9].mean_dphi).ln() / 8.0;
    let (d, dh, df, dff) = (decay(&base), decay(&half), decay(&fine), decay(&finer));
    let order = ((d - df) / (df - dff)).log2();
    println!(
        "decay rate per cycle, cycles 2-10: lambda {lambda}: {d:.4} at {steps} steps, {df:.4} at \
         {}, {dff:.4} at {} (order {order:.2}); lambda {}: {dh:.4} ({:.3} of it)",
        2 * steps,
        4 * steps,
        0.5 * lambda,
        dh / d
    );
    assert!((d - dff).abs() < 0.05 * dff && order > 0.8);
    assert!(dh / d > 0.5 && dh / d < 0.7);
}

/// The load rule on two cilia 10 µm apart along the beat direction (y, the effective stroke;
/// more than a cilium length, so that a tip never reaches the neighbour): from a quarter cycle
/// either way the cycle-mean phase difference converges to the same value, not 0: the
/// downstream cilium locks about 0.32 rad behind, a symplectic lag.
#[test]
fn two_cilia_along_the_stroke_lock_at_a_lag_under_the_load_rule() {
    let (cycles, steps) = (60, 200);
    let along = [0.0, 10e-6, 0.0];
    let ends: Vec<f64> = [1.5, -1.5]
        .into_iter()
        .map(|lag| {
            let r = pair_at(
                Rule::Load(0.5),
                lag,
                along,
                cycles,
                steps,
                Liquid::Stokeslet,
            );
            let d: Vec<String> = r
                .iter()
                .step_by(5)
                .map(|c| format!("{:.4}", c.mean_dphi))
                .collect();
            println!(
                "along y, 10 um, from {lag}: cycle-mean dphi every 5 cycles {}",
                d.join(" ")
            );
            r[cycles - 1].mean_dphi
        })
        .collect();
    println!(
        "after {cycles} cycles: {:.4} and {:.4} rad",
        ends[0], ends[1]
    );
    // approached from above and from below: the locked value lies between the two
    assert!(ends[1] < ends[0] && ends[0] - ends[1] < 0.01);
    assert!(ends[1] > 0.25 && ends[0] < 0.4);
}
