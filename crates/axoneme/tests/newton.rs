//! Newton's method on the BDF2 steps of the full axoneme (n_B = 20) where the symmetric part
//! of the tangent is not a good enough Newton matrix.
//!
//! The stroke fit of `fmu/axoneme/fits/stroke-dynein.toml`, in the isotropic drag of the `beat`
//! example at 80 steps per beat, reaches the start of the effective stroke at t = 0.0200 s.
//! There Newton with the symmetric part `(J + Jᵀ)/2` of the tangent does not contract (the
//! corrections stay near 1e-8 m for 25 iterations), at the step and at every half of it down to
//! 1/64: the skew part of `J` (follower motors, spins) is large against the softest modes of
//! the symmetric part, internal modes without drag and with little mass, which halving the
//! step hardly stiffens. Full Newton on `J` converges at the same steps (`docs/axoneme.md`,
//! "Time integration and Newton").

use metachron_axoneme::{
    Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters,
    slender_body_drag,
};

/// The `[dynein]` table of the stroke fit.
fn stroke_fit() -> DyneinForcing {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fmu/axoneme/fits/stroke-dynein.toml"
    );
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    table
        .remove("dynein")
        .unwrap_or_else(|| panic!("{path}: no [dynein] table"))
        .try_into()
        .unwrap_or_else(|e| panic!("{path}: [dynein]: {e}"))
}

/// The stroke fit steps through the start of the effective stroke with the default Newton
/// settings (the symmetric part, split down to 1/64 of a step, then the whole step again on
/// `J`), and lands where full Newton on `J` alone lands, within the time-discretization error
/// of the grid: the two runs split different steps, each where its Newton matrix needs it, so
/// they integrate on slightly different time grids. The bound, 1e-4 L, is a fifth of the
/// change of the fitted beat's RMS error between 40 and 80 steps per beat (5.6e-4 L,
/// `docs/axoneme.md`, "Result"). Half the step is no reference here: at 160 steps per beat
/// Newton fails at t = 0.01996 s on `J` as with the default settings.
#[test]
fn stroke_fit_steps_through_the_start_of_the_effective_stroke() {
    let config = AxonemeConfig::paper();
    let l = config.geometry.length;
    let mut ax = Axoneme::new(&config).unwrap();
    let n = ax.station_count();
    let zeta = slender_body_drag(1e-3, l, 0.5 * config.geometry.cilium_diameter);
    ax.set_centreline_loads(&CentrelineLoad::isotropic_drag(zeta, l, n))
        .unwrap();
    let forcing = stroke_fit();
    ax.set_dynein(&forcing).unwrap();
    ax.solve_static(0.0, 4, &NewtonParameters::default())
        .unwrap();
    let start = ax.state();
    let dt = 2.0 * std::f64::consts::PI / forcing.angular_frequency / 80.0;
    // past the step that ends at 0.0200 s (the 23rd of 80)
    let steps = 24;
    let run = |ax: &mut Axoneme, newton: NewtonParameters| {
        ax.set_state(&start).unwrap();
        let mut bdf = Bdf2::new(newton).unwrap();
        for k in 0..steps {
            let t = k as f64 * dt;
            ax.step(&mut bdf, t, dt)
                .unwrap_or_else(|e| panic!("step {k} from t = {t:.6e} s: {e}"));
        }
        *ax.centreline().last().unwrap()
    };
    let tip = run(&mut ax, NewtonParameters::default());
    let tip_j = run(
        &mut ax,
        NewtonParameters {
            jacobian_contraction: 0.0,
            symmetric_tangent: false,
            ..NewtonParameters::default()
        },
    );
    let diff = (tip - tip_j).norm();
    println!(
        "tip at t = {:.4e} s: ({:.6e}, {:.6e}) m; default Newton against full Newton on J: \
         {diff:.2e} m ({:.2e} L)",
        steps as f64 * dt,
        tip.x,
        tip.y,
        diff / l
    );
    assert!(
        diff < 1e-4 * l,
        "default and full Newton differ by {diff:e} m"
    );
    // the tip has moved well away from the start (the beat is under way)
    assert!(tip.x.abs() > 0.1 * l, "tip x {:e} m", tip.x);
}
