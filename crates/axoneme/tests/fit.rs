//! The least-squares machinery of the dynein fit (Section 3.4): the residual and phase
//! origin against the observed beat, the reduced parameterisation of eq. 12, and the
//! recovery of known parameters from a beat simulated with them.

use metachron_axoneme::fit::{
    self, BeatParameters, BeatTarget, ConstantLoads, CycleSetup, FitParameters, SimulatedCycle,
    StrokeParameters, pair_weight,
};
use metachron_axoneme::observed::ObservedBeat;
use metachron_axoneme::{AxonemeConfig, CentrelineLoad, NewtonParameters, PairActivity};
use nalgebra::Vector3;
use std::f64::consts::PI;

const L: f64 = 7e-6;
const OMEGA: f64 = 2.0 * PI * 14.0;

/// Isotropic drag ζ Δs per station (ζ = 2.7e-3 N s/m², of the order of a slender body's in
/// water), the same every step.
fn drag(stations: usize) -> ConstantLoads {
    ConstantLoads(CentrelineLoad::isotropic_drag(2.7e-3, L, stations))
}

#[test]
fn observed_shapes_have_zero_residual_at_their_own_phase_origin() {
    let psi = 1.234;
    let period = 2.0 * PI / OMEGA;
    let times: Vec<f64> = (0..20).map(|l| period * (1.0 + l as f64 / 20.0)).collect();
    let shapes = times
        .iter()
        .map(|t| {
            ObservedBeat
                .shape(OMEGA * t + psi, 20)
                .into_iter()
                .map(|(x, h)| Vector3::new(h * L, x * L, 0.0))
                .collect()
        })
        .collect();
    let cycle = SimulatedCycle {
        times,
        shapes,
        newton_iterations: 0,
    };
    let r = fit::residuals(&cycle, &ObservedBeat, L, OMEGA, psi);
    assert_eq!(r.len(), 20 * 20 * 3);
    assert!(fit::rms_distance(&r) < 1e-12);
    let (found, rms) = fit::best_phase_shift(&cycle, &ObservedBeat, L, OMEGA, 72);
    assert!(
        (found - psi).abs() < 1e-6,
        "phase origin {found}, expected {psi}"
    );
    assert!(rms < 1e-6, "rms {rms}");
    // a quarter cycle off is far off
    let off = fit::rms_distance(&fit::residuals(
        &cycle,
        &ObservedBeat,
        L,
        OMEGA,
        psi + 0.5 * PI,
    ));
    assert!(off > 0.2, "quarter-cycle offset gives only {off}");
}

#[test]
fn reduced_parameterisation_spreads_one_profile_over_the_pairs() {
    // the pair weights are the in-plane sliding pattern: antisymmetric under the mirror
    // z -> -z (pair m <-> pair 8 - m) and summing to zero round the ring
    let sum: f64 = (0..9).map(pair_weight).sum();
    assert!(sum.abs() < 1e-14);
    for m in 0..9 {
        assert!((pair_weight(m) + pair_weight(8 - m)).abs() < 1e-14);
    }
    assert!(pair_weight(4).abs() < 1e-14 && pair_weight(1) > 0.8);
    // two knots: the natural spline is the straight line between them
    let p = BeatParameters::reduced(vec![3e-5, 1e-5], 2.0, 0.0);
    let f = p.forcing(11, L, OMEGA).unwrap();
    assert_eq!(f.waves.len(), 9);
    assert_eq!(f.angular_frequency, OMEGA);
    for (m, w) in f.waves.iter().enumerate() {
        assert_eq!(w.amplitude.len(), 11);
        assert_eq!((w.wavenumber, w.phase), (2.0, 0.0));
        for (i, a) in w.amplitude.iter().enumerate() {
            let expected = pair_weight(m) * (3e-5 - 2e-5 * i as f64 / 10.0);
            assert!(
                (a - expected).abs() < 1e-20,
                "pair {m} node {i}: {a} vs {expected}"
            );
        }
    }
    let bad = BeatParameters {
        knots: vec![1e-5],
        ..p
    };
    assert!(bad.forcing(11, L, OMEGA).is_err());
}

#[test]
fn per_pair_refinement_starts_at_the_reduced_forcing_and_acts_pair_by_pair() {
    let reduced = BeatParameters::reduced(vec![3e-5, 1e-5], 2.0, 0.4);
    let mut p = reduced.per_pair();
    assert!(p.is_per_pair() && !reduced.is_per_pair());
    assert_eq!(
        p.forcing(11, L, OMEGA).unwrap(),
        reduced.forcing(11, L, OMEGA).unwrap()
    );
    // pair 4 (no in-plane sliding) gets a force, pair 7 another wavenumber
    p.pair_amplitudes[4] = 0.5;
    p.pair_wavenumbers[7] = 3.0;
    let f = p.forcing(11, L, OMEGA).unwrap();
    let r = reduced.forcing(11, L, OMEGA).unwrap();
    for m in 0..9 {
        let w = &f.waves[m];
        assert_eq!(w.wavenumber, if m == 7 { 3.0 } else { 2.0 });
        for (i, a) in w.amplitude.iter().enumerate() {
            let profile = 3e-5 - 2e-5 * i as f64 / 10.0;
            let expected = if m == 4 {
                0.5 * profile
            } else {
                r.waves[m].amplitude[i]
            };
            assert!((a - expected).abs() < 1e-20, "pair {m} node {i}: {a}");
        }
    }
    let short = BeatParameters {
        pair_wavenumbers: vec![2.0; 8],
        ..p
    };
    assert!(short.forcing(11, L, OMEGA).is_err());
}

/// A beat given by shapes at an odd number n of equally spaced phases from `phase0`,
/// trigonometric interpolation between (the Dirichlet kernel
/// `D(x) = sin(n x/2)/(n sin(x/2))`): smooth in phase, exact at the samples.
struct SampledBeat {
    phase0: f64,
    shapes: Vec<Vec<(f64, f64)>>,
}

impl BeatTarget for SampledBeat {
    fn shape(&self, phase: f64, stations: usize) -> Vec<(f64, f64)> {
        let n = self.shapes.len();
        assert!(n % 2 == 1 && self.shapes[0].len() == stations + 1);
        let mut out = vec![(0.0, 0.0); stations + 1];
        for (l, shape) in self.shapes.iter().enumerate() {
            let x = phase - self.phase0 - 2.0 * PI * l as f64 / n as f64;
            let half = 0.5 * x;
            let w = if half.sin().abs() < 1e-12 {
                (n as f64 * half).cos() / half.cos()
            } else {
                (n as f64 * half).sin() / (n as f64 * half.sin())
            };
            for (o, p) in out.iter_mut().zip(shape) {
                o.0 += w * p.0;
                o.1 += w * p.1;
            }
        }
        out
    }
}

/// Levenberg-Marquardt recovers the parameters of a beat simulated with them (20 steps per
/// beat: at 10 the BDF2 steps of the larger motions split, which makes the cycle a
/// non-smooth function of the parameters and stalls the fit near 5e-4 L).
#[test]
fn fit_recovers_the_parameters_of_a_simulated_beat() {
    let mut config = AxonemeConfig::paper();
    config.elements_per_microtubule = 6;
    let setup = CycleSetup {
        config,
        angular_frequency: OMEGA,
        steps_per_beat: 20,
        transient_beats: 0,
        samples: 5,
        newton: NewtonParameters::default(),
    };
    let truth = BeatParameters::reduced(vec![9e-5, 3e-5], PI / L, 0.5);
    let cycle =
        fit::simulate_cycle(&setup, &truth.forcing(7, L, OMEGA).unwrap(), &drag(7)).unwrap();
    let target = SampledBeat {
        phase0: OMEGA * cycle.times[0] + truth.phase_shift,
        shapes: cycle
            .shapes
            .iter()
            .map(|s| s.iter().map(|p| (p.y / L, p.x / L)).collect())
            .collect(),
    };
    let tip_sweep = cycle.shapes.iter().map(|s| s[6].y).fold(f64::MIN, f64::max)
        - cycle.shapes.iter().map(|s| s[6].y).fold(f64::MAX, f64::min);
    assert!(
        tip_sweep > 0.01 * L,
        "the target beat barely moves: {tip_sweep} m"
    );
    let start = BeatParameters::reduced(vec![6.6e-5, 4.5e-5], 0.7 * PI / L, 0.3);
    let mut rms = Vec::new();
    let report = fit::fit(&setup, &target, &start, &drag(7), 6, 1e-9, &mut |p| {
        eprintln!("  iteration {}: RMS {:.3e} L", p.iteration, p.rms);
        rms.push(p.rms)
    })
    .unwrap();
    eprintln!(
        "fit of a simulated beat: RMS {:.3e} -> {:.3e} L in {} iterations, {} simulations; {:?}",
        rms[0], report.rms, report.iterations, report.simulations, report.parameters
    );
    assert!(
        rms.windows(2).all(|w| w[1] < w[0]),
        "RMS not decreasing: {rms:?}"
    );
    assert!(
        rms[0] > 1e-3,
        "the start is too close to test anything: {}",
        rms[0]
    );
    assert!(
        report.rms < 1e-3 * rms[0],
        "RMS after the fit {}",
        report.rms
    );
    let p = &report.parameters;
    for (a, b) in p.knots.iter().zip(&truth.knots) {
        assert!((a - b).abs() < 1e-3 * b, "knot {a} vs {b}");
    }
    assert!(
        (p.wavenumber * L - PI).abs() < 1e-3 * PI,
        "k L = {}",
        p.wavenumber * L
    );
    assert!(
        (p.phase_shift - 0.5).abs() < 1e-3,
        "psi = {}",
        p.phase_shift
    );
}

/// The stroke parameters (a time mean and one harmonic, two knots each: 6 unknowns, ψ held)
/// of a beat simulated with them are recovered from a start 30 % off (signed activity). The
/// switching activity is left out: a motor that switches on within a step makes the discrete
/// cycle a non-smooth function of the parameters, and Levenberg-Marquardt stalls near 1e-3 L
/// from such a start (8 iterations: 4.1e-3 L to 8.1e-4 L).
#[test]
fn fit_recovers_the_stroke_parameters_of_a_simulated_beat() {
    let mut config = AxonemeConfig::paper();
    config.elements_per_microtubule = 6;
    let setup = CycleSetup {
        config,
        angular_frequency: OMEGA,
        steps_per_beat: 20,
        transient_beats: 0,
        samples: 5,
        newton: NewtonParameters::default(),
    };
    // c₀, c₁, s₁ at the base and the tip (N/m)
    let truth = StrokeParameters {
        activity: PairActivity::Signed,
        harmonics: 1,
        values: vec![2e-5, 4e-5, 9e-5, 3e-5, -3e-5, 5e-5],
        phase_shift: 0.5,
    };
    let cycle =
        fit::simulate_cycle(&setup, &truth.forcing(7, L, OMEGA).unwrap(), &drag(7)).unwrap();
    let target = SampledBeat {
        phase0: OMEGA * cycle.times[0] + truth.phase_shift,
        shapes: cycle
            .shapes
            .iter()
            .map(|s| s.iter().map(|p| (p.y / L, p.x / L)).collect())
            .collect(),
    };
    let start = StrokeParameters {
        values: truth
            .values
            .iter()
            .enumerate()
            .map(|(i, v)| v * if i % 2 == 0 { 1.3 } else { 0.7 })
            .collect(),
        ..truth.clone()
    };
    let mut rms = Vec::new();
    let report = fit::fit(&setup, &target, &start, &drag(7), 6, 1e-9, &mut |p| {
        rms.push(p.rms)
    })
    .unwrap();
    eprintln!(
        "stroke fit of a simulated beat: RMS {:.3e} -> {:.3e} L in {} iterations, {} simulations; {:?}",
        rms[0], report.rms, report.iterations, report.simulations, report.parameters.values
    );
    assert!(rms[0] > 1e-3, "the start is too close: {}", rms[0]);
    assert!(
        rms.windows(2).all(|w| w[1] < w[0]),
        "RMS not decreasing: {rms:?}"
    );
    assert!(
        report.rms < 1e-4 * rms[0],
        "RMS after the fit {}",
        report.rms
    );
    for (a, b) in report.parameters.values.iter().zip(&truth.values) {
        assert!((a - b).abs() < 1e-3 * b.abs(), "knot {a} vs {b}");
    }
    assert_eq!(report.parameters.phase_shift, 0.5);
}
