//! Section 5 phase adaptation: the paper's dynein work W(φ) between two states, its
//! derivative, and the paper's update applied to the cilium phase; and the motors' mechanical
//! work over the same step (no ξ weight); the step's harmonics (α, β) of W.

use metachron_axoneme::{
    Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters,
};
use nalgebra::Matrix3;
use std::f64::consts::PI;

#[test]
fn dynein_work_matches_quadrature_and_update_moves_phase() {
    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = 4;
    let mut ax = Axoneme::new(&c).unwrap();
    let n = ax.station_count();
    let loads: Vec<CentrelineLoad> = (0..n)
        .map(|_| CentrelineLoad {
            resistance: Matrix3::identity() * 1e-9,
            ..CentrelineLoad::zero()
        })
        .collect();
    ax.set_centreline_loads(&loads).unwrap();
    let mut d = DyneinForcing::off(n);
    let omega = 2.0 * PI * 15.0;
    d.angular_frequency = omega;
    let k = 2.0 * PI / c.geometry.length;
    for (m, w) in d.waves.iter_mut().enumerate() {
        w.amplitude = (0..n)
            .map(|i| {
                if m < 4 {
                    1e-6 * (1.0 + i as f64)
                } else {
                    -1e-6
                }
            })
            .collect();
        w.wavenumber = k;
        w.phase = 0.1 * m as f64;
    }
    ax.set_dynein(&d).unwrap();
    ax.solve_static(0.0, 1, &NewtonParameters::default())
        .unwrap();
    let before = ax.dynein_slidings();
    let (t, dt) = (0.0, 1e-3);
    let mut bdf = Bdf2::new(NewtonParameters::default()).unwrap();
    ax.step(&mut bdf, t, dt).unwrap();
    let after = ax.dynein_slidings();
    let phi = 0.3;
    let (w, dw) = ax.phase_adaptation_work(&before, t, dt, phi).unwrap();
    // brute-force double integral over the stations and ξ
    let spacing = c.links.spacing;
    let stations = ax.link_stations().to_vec();
    let knots: Vec<f64> = (0..n)
        .map(|i| i as f64 * c.geometry.length / (n - 1) as f64)
        .collect();
    let spline = |m: usize, s: f64| {
        metachron_axoneme::spline::CubicSpline::natural(&knots, &d.waves[m].amplitude)
            .unwrap()
            .eval(s)
    };
    let mut brute = 0.0;
    // the motors' work at the cilium phase (no ξ weight), for `dynein_step_work`
    let mut brute_mechanical = 0.0;
    let nq = 4000;
    for (j, s) in stations.iter().enumerate() {
        let trib = if j + 1 == stations.len() {
            0.5 * spacing
        } else {
            spacing
        };
        for m in 0..9 {
            let idx = j * 9 + m;
            let dd = after[idx] - before[idx];
            for q in 0..nq {
                let xi = (q as f64 + 0.5) / nq as f64;
                let f =
                    spline(m, *s) * (k * s - omega * (t + xi * dt) + d.waves[m].phase + phi).cos();
                brute += f * trib * dd * xi / nq as f64;
                brute_mechanical += f * trib * dd / nq as f64;
            }
        }
    }
    let h = 1e-6;
    let fd = (ax.phase_adaptation_work(&before, t, dt, phi + h).unwrap().0
        - ax.phase_adaptation_work(&before, t, dt, phi - h).unwrap().0)
        / (2.0 * h);
    println!("W = {w:e} J (quadrature {brute:e}), W' = {dw:e} (finite difference {fd:e})");
    assert!(w != 0.0);
    assert!((w - brute).abs() < 1e-6 * w.abs());
    assert!((dw - fd).abs() < 1e-6 * dw.abs().max(w.abs()));
    // the step's two harmonics give W and W' at every phase (what the phase rules of
    // metachron_interface::phase take), whatever the cilium's own phase
    let (alpha, beta) = ax.phase_work_harmonics(&before, t, dt).unwrap();
    for p in [0.0, phi, -1.3, 2.9, 40.0] {
        let (wp, dwp) = ax.phase_adaptation_work(&before, t, dt, p).unwrap();
        let (sp, cp) = f64::sin_cos(p);
        assert!(
            (alpha * cp - beta * sp - wp).abs() <= 1e-12 * w.abs(),
            "W at {p}"
        );
        assert!(
            (-alpha * sp - beta * cp - dwp).abs() <= 1e-12 * w.abs(),
            "W' at {p}"
        );
    }
    ax.set_phase(phi).unwrap();
    let mechanical = ax.dynein_step_work(&before, t, dt).unwrap();
    println!(
        "motor work {mechanical:e} J (quadrature {brute_mechanical:e}), W/work {:.4}",
        w / mechanical
    );
    assert!((mechanical - brute_mechanical).abs() < 1e-6 * mechanical.abs());
    // ωΔt = 0.094: the ξ weight makes W about half the work
    assert!(
        (w / mechanical - 0.5).abs() < 0.05,
        "W / work = {}",
        w / mechanical
    );
    let (next, w_old) = ax.adapt_phase(&before, t, dt).unwrap();
    let expected = metachron_axoneme::phase::paper_phase_update(phi, w, dw).unwrap();
    println!("phase {phi} -> {next} (W = {w_old:e})");
    // the same W to round-off: set_phase folds φ into the drive phases, W takes it out again
    assert!((w_old - w).abs() <= 1e-12 * w.abs(), "{w_old:e} vs {w:e}");
    assert!((next - expected).abs() < 1e-15 && ax.phase() == next);
}
