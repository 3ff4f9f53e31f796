//! A clamped filament released from a small bend in its first mode, in resistive-force drag,
//! relaxes as exp(-t / tau) with tau = zeta_n L^4 / (12.362 EI) (Euler-Bernoulli beam in
//! local drag: beta_1 L = 1.8751, (beta_1 L)^4 = 12.362).
//! Structure and RFT fluid are coupled in process through the implicit-resistance interface,
//! exactly as the FMI master will couple the two FMUs.

use metachron_filament::{
    CoupledRow, CouplingScheme, Filament, FilamentConfig, FilamentState, ResistiveForceTheory,
    RftConfig,
};

/// Slope of the first clamped-free mode shape, d phi / ds, normalised to phi(L) = 1.
fn first_mode_slope(s: f64, l: f64) -> f64 {
    let bl: f64 = 1.875_104_068_711_961;
    let b = bl / l;
    let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
    let shape = |x: f64| (b * x).cosh() - (b * x).cos() - sigma * ((b * x).sinh() - (b * x).sin());
    let slope =
        |x: f64| b * ((b * x).sinh() + (b * x).sin() - sigma * ((b * x).cosh() - (b * x).cos()));
    slope(s) / shape(l)
}

/// Measured relaxation time \[s\] and the predicted one, for `segments` segments.
fn relaxation_time(segments: usize, steps_per_tau: usize) -> (f64, f64) {
    let mut cfg = FilamentConfig::airway();
    cfg.filament.segments = segments;
    cfg.active.amplitude = vec![0.0, 0.0];
    cfg.active.mean = vec![0.0, 0.0];
    let (l, ei) = (cfg.filament.length, cfg.filament.bending_rigidity);
    let filament = Filament::new(cfg).unwrap();
    let fluid = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let tau = fluid.zeta_normal() * l.powi(4) / (12.362 * ei);
    // Tip deflection 1% of L: amplitude nonlinearity O(1e-4).
    let amplitude = 0.01 * l;
    let h = filament.segment_length();
    let angles = (0..segments)
        .map(|j| (amplitude * first_mode_slope((j as f64 + 0.5) * h, l)).atan())
        .collect();
    let state = FilamentState::from_angles(&filament, [0.0; 3], 0.0, 0.0, angles).unwrap();
    let mut row = CoupledRow::from_states(
        filament,
        fluid,
        CouplingScheme::ImplicitResistance,
        vec![state],
    )
    .unwrap();
    let dt = tau / steps_per_tau as f64;
    let tip_y = |row: &CoupledRow| row.cilia()[0].state.positions()[segments][1];
    // Fit ln y(t) on [0.5 tau, 2.5 tau] by least squares: higher modes (39x faster) are gone.
    let (mut sx, mut sy, mut sxx, mut sxy, mut count) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for n in 1..=(5 * steps_per_tau / 2) {
        row.step(dt).unwrap();
        let t = n as f64 * dt;
        if n >= steps_per_tau / 2 {
            let y = tip_y(&row).ln();
            sx += t;
            sy += y;
            sxx += t * t;
            sxy += t * y;
            count += 1.0;
        }
    }
    let slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
    (-1.0 / slope, tau)
}

#[test]
fn first_mode_relaxes_with_the_beam_time_constant_within_three_percent() {
    let (measured, predicted) = relaxation_time(20, 400);
    let err = (measured - predicted).abs() / predicted;
    println!(
        "tau measured {measured:.6e} s, predicted {predicted:.6e} s, relative error {err:.3e}"
    );
    assert!(err < 0.03, "relative error {err}");
}

#[test]
fn relaxation_time_error_decreases_at_second_order_in_segments() {
    let e: Vec<f64> = [10, 20]
        .iter()
        .map(|&n| {
            let (m, p) = relaxation_time(n, 400);
            (m - p).abs() / p
        })
        .collect();
    let order = (e[0] / e[1]).log2();
    println!(
        "relative errors N=10 {:.3e}, N=20 {:.3e}: observed order {order:.3}",
        e[0], e[1]
    );
    assert!(order > 1.7, "observed order {order}");
}
