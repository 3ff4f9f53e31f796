//! Kernels and whole steps of the full axoneme (n_B = 20: 220 beams, ~2400 DOFs): one tangent
//! assembly + block-tridiagonal LU solve (one Newton iteration), and one implicit BDF2 step in a
//! resistive fluid with a travelling dynein wave.

use criterion::{Criterion, criterion_group, criterion_main};
use metachron_axoneme::{
    Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters,
    slender_body_drag,
};
use std::hint::black_box;

/// Resistive-force drag per station (N·s/m): ζ ≈ 4πμ/(ln(2L/a)+0.5) per unit length, μ = 1e-3 Pa s.
fn rft_loads(ax: &Axoneme) -> Vec<CentrelineLoad> {
    let g = &ax.config().geometry;
    let zeta = slender_body_drag(1e-3, g.length, 0.5 * g.cilium_diameter);
    CentrelineLoad::isotropic_drag(zeta, g.length, ax.station_count())
}

fn beating(ax: &Axoneme) -> DyneinForcing {
    // every pair with its in-plane sliding weight (a large beat: tip angle about 0.4 rad)
    metachron_axoneme::fit::in_plane_wave(
        &vec![6e-4; ax.station_count()],
        std::f64::consts::PI / ax.config().geometry.length,
        2.0 * std::f64::consts::PI * 15.0,
    )
}

fn bench(c: &mut Criterion) {
    let mut ax = Axoneme::new(&AxonemeConfig::paper()).unwrap();
    let loads = rft_loads(&ax);
    ax.set_centreline_loads(&loads).unwrap();
    ax.set_dynein(&beating(&ax)).unwrap();
    // one Newton iteration (tangent assembly + block LU + update) of the static problem, at
    // its equilibrium (from the straight state the full load needs load steps)
    ax.solve_static(0.0, 4, &NewtonParameters::default())
        .unwrap();
    c.bench_function("axoneme n_B=20: one Newton iteration", |b| {
        b.iter(|| black_box(ax.structure_mut().newton_iteration(0.0).unwrap()))
    });
    let mut ax = Axoneme::new(&AxonemeConfig::paper()).unwrap();
    ax.set_centreline_loads(&loads).unwrap();
    ax.set_dynein(&beating(&ax)).unwrap();
    // start from the equilibrium under the t = 0 forces (no impulsive onset of the motors)
    ax.solve_static(0.0, 4, &NewtonParameters::default())
        .unwrap();
    let mut bdf = Bdf2::new(NewtonParameters::default()).unwrap();
    let dt = 1.0 / 15.0 / 200.0;
    let mut t = 0.0;
    c.bench_function(
        "axoneme n_B=20: one BDF2 step (1/200 beat, RFT drag)",
        |b| {
            b.iter(|| {
                ax.step(&mut bdf, t, dt).unwrap();
                t += dt;
            })
        },
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
