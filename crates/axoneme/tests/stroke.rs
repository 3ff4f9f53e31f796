//! The stroke forcing in the structure (`metachron_axoneme::stroke`): its first harmonic is
//! eq. 12 with k = 0, the cilium's phase shifts it in time, the switching activity bends the
//! axoneme in the beat plane like the signed one with no out-of-plane bend, and the motors'
//! work over a periodic beat is the work done on the fluid.
//!
//! `cargo test --release -p metachron-axoneme --test stroke -- --nocapture`

use metachron_axoneme::fit::in_plane_wave;
use metachron_axoneme::{
    Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters, PairActivity,
    StrokeForcing,
};
use std::f64::consts::PI;

const OMEGA: f64 = 2.0 * PI * 14.0;

fn axoneme(elements: usize) -> (Axoneme, f64) {
    let mut config = AxonemeConfig::paper();
    config.elements_per_microtubule = elements;
    let ax = Axoneme::new(&config).unwrap();
    (ax, config.geometry.length)
}

fn drag(ax: &mut Axoneme, l: f64) {
    let n = ax.station_count();
    let zeta = metachron_axoneme::slender_body_drag(1e-3, l, 112.5e-9);
    ax.set_centreline_loads(&CentrelineLoad::isotropic_drag(zeta, l, n))
        .unwrap();
}

/// Stroke forcing with the given profiles of `f` at the nodes, eq. 12 off.
fn stroke(
    nodes: usize,
    activity: PairActivity,
    mean: f64,
    harmonics: &[(f64, f64)],
    taper: bool,
) -> DyneinForcing {
    let profile = |v: f64| -> Vec<f64> {
        (0..nodes)
            .map(|i| {
                let s = i as f64 / (nodes - 1) as f64;
                if taper { v * (0.6 + 0.8 * s) } else { v }
            })
            .collect()
    };
    let mut d = DyneinForcing::off(nodes);
    d.angular_frequency = OMEGA;
    d.stroke = Some(StrokeForcing {
        activity,
        mean: profile(mean),
        cosine: harmonics.iter().map(|h| profile(h.0)).collect(),
        sine: harmonics.iter().map(|h| profile(h.1)).collect(),
    });
    d
}

/// `f = P(s) cos τ` carried signed is eq. 12 with `p^(m) = w_m P`, k = 0: the same forces, so
/// the same steps, to rounding, and the same motor work; a sine harmonic is the cosine a
/// quarter beat later.
#[test]
fn first_harmonic_is_eq_12_with_zero_wavenumber() {
    let (mut a, l) = axoneme(6);
    let (mut b, _) = axoneme(6);
    let n = a.station_count();
    let p: Vec<f64> = (0..n)
        .map(|i| 3e-4 * (0.6 + 0.8 * i as f64 / (n - 1) as f64))
        .collect();
    a.set_dynein(&in_plane_wave(&p, 0.0, OMEGA)).unwrap();
    b.set_dynein(&stroke(n, PairActivity::Signed, 0.0, &[(3e-4, 0.0)], true))
        .unwrap();
    drag(&mut a, l);
    drag(&mut b, l);
    let newton = NewtonParameters::default();
    a.solve_static(0.0, 2, &newton).unwrap();
    b.solve_static(0.0, 2, &newton).unwrap();
    let dt = 2.0 * PI / OMEGA / 20.0;
    let (mut ba, mut bb) = (Bdf2::new(newton).unwrap(), Bdf2::new(newton).unwrap());
    let (mut wa, mut wb) = (0.0, 0.0);
    for k in 0..5 {
        let t = k as f64 * dt;
        let (pa, pb) = (a.dynein_slidings(), b.dynein_slidings());
        a.step(&mut ba, t, dt).unwrap();
        b.step(&mut bb, t, dt).unwrap();
        wa += a.dynein_step_work(&pa, t, dt).unwrap();
        wb += b.dynein_step_work(&pb, t, dt).unwrap();
        let (ca, cb) = (a.centreline(), b.centreline());
        let diff = ca
            .iter()
            .zip(&cb)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
        assert!(
            diff < 1e-9 * l,
            "step {k}: centrelines differ by {diff:e} m"
        );
    }
    println!("eq. 12 (k = 0) vs stroke: motor work {wa:e} vs {wb:e} J");
    assert!(wa.abs() > 1e-20, "no work done: {wa:e}");
    assert!((wa - wb).abs() < 1e-9 * wa.abs(), "{wa:e} vs {wb:e}");

    // phase: (c, s) = (0, 1) at τ is (1, 0) at τ - π/2, i.e. a cilium phase φ = π/2 later
    let static_tip = |forcing: &DyneinForcing, phase: f64, time: f64| {
        let (mut ax, _) = axoneme(6);
        ax.set_dynein(forcing).unwrap();
        ax.set_phase(phase).unwrap();
        ax.solve_static(time, 2, &newton).unwrap();
        *ax.centreline().last().unwrap()
    };
    let t = 0.3 * 2.0 * PI / OMEGA;
    let sine = static_tip(
        &stroke(n, PairActivity::Signed, 0.0, &[(0.0, 3e-4)], true),
        0.0,
        t,
    );
    let cosine = static_tip(
        &stroke(n, PairActivity::Signed, 0.0, &[(3e-4, 0.0)], true),
        0.5 * PI,
        t,
    );
    let moved = static_tip(
        &stroke(n, PairActivity::Signed, 0.0, &[(3e-4, 0.0)], true),
        0.0,
        t,
    );
    println!("sine harmonic at t vs cosine at phase pi/2: {sine:?} vs {cosine:?}");
    assert!((sine - cosine).norm() < 1e-12 * l, "{sine:?} vs {cosine:?}");
    assert!(
        (sine - moved).norm() > 1e-3 * l,
        "the phase changes nothing"
    );
}

/// The switching activity bends the axoneme in the beat plane as the signed one does and
/// not out of it: at a small bend force the tips agree to the nonlinearity of the response,
/// and the out-of-plane tip deflection is a small fraction of the in-plane one.
#[test]
fn switching_bends_in_the_beat_plane_like_the_signed_activity() {
    let newton = NewtonParameters::default();
    let tip = |activity: PairActivity, f: f64| {
        let (mut ax, _) = axoneme(10);
        let n = ax.station_count();
        ax.set_dynein(&stroke(n, activity, f, &[], false)).unwrap();
        ax.solve_static(0.0, 2, &newton).unwrap();
        *ax.centreline().last().unwrap()
    };
    for f in [5e-5, -5e-5] {
        let (signed, switching) = (
            tip(PairActivity::Signed, f),
            tip(PairActivity::Switching, f),
        );
        let deflection = signed.y.abs();
        let in_plane = ((switching.y - signed.y).powi(2) + (switching.x - signed.x).powi(2)).sqrt();
        println!(
            "f = {f:e} N/m: tip signed {signed:?}, switching {switching:?}; in-plane difference {:.3e} of the deflection, out-of-plane {:.3e}",
            in_plane / deflection,
            switching.z.abs() / deflection
        );
        assert!(deflection > 1e-7, "the tip barely moves: {deflection:e} m");
        assert!(
            in_plane < 0.02 * deflection,
            "in-plane tips differ by {in_plane:e} m"
        );
        assert!(
            switching.z.abs() < 0.01 * deflection,
            "out-of-plane tip deflection {:e} m",
            switching.z
        );
    }
}

/// Over a periodic beat of the switching activity the motors' work (with the force's time
/// integral split where the motors switch) is the work done on the fluid up to the time
/// discretisation, whose error is second order in the step also across the switches. Most
/// of the motors' power here is reversible (the strain energy swings by about 100 times the
/// net work over the beat), so the gap is measured against the swing.
#[test]
fn switching_motor_work_over_a_beat_is_the_work_done_on_the_fluid() {
    let gaps: Vec<f64> = [40, 80]
        .iter()
        .map(|&steps| {
            let (gap, swing, phase_step) = switching_beat_balance(steps);
            assert!(
                gap.abs() < phase_step * phase_step * swing,
                "gap {gap:e} J at {steps} steps per beat"
            );
            gap
        })
        .collect();
    let order = (gaps[0] / gaps[1]).log2();
    println!("observed order of the gap: {order:.2}");
    assert!(order > 1.8, "order {order}");
}

/// (motors - fluid, strain swing, ωΔt) over the second beat at `steps` steps per beat.
fn switching_beat_balance(steps: usize) -> (f64, f64, f64) {
    let (mut ax, l) = axoneme(6);
    let n = ax.station_count();
    ax.set_dynein(&stroke(
        n,
        PairActivity::Switching,
        1e-4,
        &[(3e-4, 1e-4), (-5e-5, 8e-5)],
        true,
    ))
    .unwrap();
    drag(&mut ax, l);
    let newton = NewtonParameters::default();
    ax.solve_static(0.0, 2, &newton).unwrap();
    let h = 2.0 * PI / OMEGA / steps as f64;
    let mut bdf = Bdf2::new(newton).unwrap();
    let (mut motors, mut fluid, mut swing) = (0.0, 0.0, (f64::INFINITY, f64::NEG_INFINITY));
    let mut power = ax.structure().load_power();
    let mut start = 0.0;
    for k in 0..2 * steps {
        if k == steps {
            (motors, fluid) = (0.0, 0.0);
            start = ax.structure().strain_energy();
        }
        let t = k as f64 * h;
        let before = ax.dynein_slidings();
        ax.step(&mut bdf, t, h).unwrap();
        let next = ax.structure().load_power();
        if k >= steps {
            motors += ax.dynein_step_work(&before, t, h).unwrap();
            fluid -= 0.5 * h * (power + next);
            let e = ax.structure().strain_energy();
            swing = (swing.0.min(e), swing.1.max(e));
        }
        power = next;
    }
    let strain = ax.structure().strain_energy() - start;
    let swing = swing.1 - swing.0;
    let phase_step = 2.0 * PI / steps as f64;
    let gap = motors - fluid;
    println!(
        "switching beat, second beat at {steps} steps: motors {motors:e} J, fluid {fluid:e} J, (motors - fluid)/fluid {:.3e}, (motors - fluid)/swing {:.3e} ({:.3} (omega dt)^2), strain change {strain:.1e} J of a swing {swing:.1e} J",
        gap / fluid,
        gap / swing,
        gap / swing / (phase_step * phase_step),
    );
    assert!(fluid > 0.0);
    assert!(strain.abs() < 1e-6 * swing, "not periodic");
    (gap, swing, phase_step)
}

/// The stroke-forced beat is a stable cycle: started from rest (the static equilibrium at
/// t = 0) and from a perturbed state, the two runs return to the same cycle: the difference
/// falls by a factor of 1000 within the second beat and is still falling. The perturbation: 100 times the drag over the first quarter beat, which holds the
/// cilium back (its relaxation time `ζL²/K`, K the sliding stiffness of the nexin links,
/// becomes a third of the beat), so that at the quarter beat its tip is far from the cycle's.
/// With the drag of water the bend relaxes in about 3e-4 s against the 71 ms beat; a slower
/// remainder decays over the beat.
#[test]
fn stroke_beat_returns_to_the_same_cycle_from_a_perturbed_start() {
    let steps = 40;
    let newton = NewtonParameters::default();
    let period = 2.0 * PI / OMEGA;
    let h = period / steps as f64;
    let run = |hold: f64| -> Vec<nalgebra::Vector3<f64>> {
        let (mut ax, l) = axoneme(6);
        let n = ax.station_count();
        ax.set_dynein(&stroke(
            n,
            PairActivity::Switching,
            1e-4,
            &[(3e-4, 1e-4), (-5e-5, 8e-5)],
            true,
        ))
        .unwrap();
        let zeta = metachron_axoneme::slender_body_drag(1e-3, l, 112.5e-9);
        ax.solve_static(0.0, 2, &newton).unwrap();
        let mut bdf = Bdf2::new(newton).unwrap();
        // the tip after every step
        let mut tips = Vec::new();
        for k in 0..2 * steps {
            let factor = if k < steps / 4 { hold } else { 1.0 };
            ax.set_centreline_loads(&CentrelineLoad::isotropic_drag(factor * zeta, l, n))
                .unwrap();
            ax.step(&mut bdf, k as f64 * h, h).unwrap();
            tips.push(*ax.centreline().last().unwrap());
        }
        tips
    };
    let (rest, perturbed) = (run(1.0), run(100.0));
    let l = 7e-6;
    let diff = |k: usize| (rest[k] - perturbed[k]).norm() / l;
    let first = diff(steps / 4 - 1);
    let after: Vec<f64> = (steps / 4..2 * steps).map(diff).collect();
    let second_beat = after[after.len() - steps..]
        .iter()
        .fold(0.0f64, |a, b| a.max(*b));
    let (start2, end2) = (diff(steps), diff(2 * steps - 1));
    let sweep = rest.iter().map(|p| p.y).fold(f64::MIN, f64::max)
        - rest.iter().map(|p| p.y).fold(f64::MAX, f64::min);
    println!(
        "tip from rest vs from the perturbed state: {first:.3e} L at the end of the perturbation, then {:.3e}, {:.3e}, {:.3e} L one, two, three steps later, at most {second_beat:.3e} L over the second beat, {start2:.3e} L at its start and {end2:.3e} L at its end (tip sweep {:.3} L)",
        after[0],
        after[1],
        after[2],
        sweep / l
    );
    assert!(sweep > 0.05 * l, "the beat barely moves");
    assert!(first > 1e-2, "the perturbation is too small: {first}");
    assert!(
        second_beat < 1e-3 * first && end2 < 0.1 * start2,
        "not returning to the same cycle: {second_beat:e}, {start2:e} -> {end2:e}"
    );
}
