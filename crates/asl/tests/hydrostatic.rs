//! A fluid at rest under a potential body force $\vec f = \nabla\psi$, across the two layers with
//! their unequal cell depths: the exact solution is $\vec v = 0$, $p = \psi$ + const. Checks the
//! gauge projection (eq. 13) and the pressure recovery $p = -\rho\phi_t + \mu\nabla^2\phi$ to
//! round-off.

use metachron_asl::operators::gradient;
use metachron_asl::{
    AslParameters, Center, Field, GridParameters, Simulation, TopBoundary, VectorField,
};
use std::f64::consts::PI;

#[test]
fn potential_body_force_leaves_the_fluid_at_rest_with_exact_pressure() {
    // Free-slip walls: the gauge boundary values are then exact (no eq. 15 extrapolation),
    // so rest must be kept to round-off.
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    p.bottom = metachron_asl::BottomBoundary::FreeSlip;
    p.maxwell = None;
    // One viscosity in both layers: with a jump the gauge commutator
    // div(mu grad grad phi) - grad(mu lap phi) is not zero at the interface and is not
    // modelled (see the crate README, "Approximations").
    p.mucus_viscosity = p.pcl_viscosity;
    p.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny: 8,
        nz: 4,
        length_y: 16e-6,
        length_z: 8e-6,
        ..GridParameters::default()
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let (pa, h, ly, lz) = (10.0, g.depth(), g.length_y(), g.length_z());
    let psi = Field::<Center>::from_fn(&g, |i, j, k| {
        let [x, y, z] = g.position::<Center>(i, j, k);
        pa * (2.0 * PI * y / ly).cos() * (x / h).powi(2) + 0.3 * pa * (2.0 * PI * z / lz).sin()
    });
    let mut force = VectorField::zeros(&g);
    gradient(&g, &psi, &mut force);
    let fmax = force
        .x
        .max_abs()
        .max(force.y.max_abs())
        .max(force.z.max_abs());
    sim.model_mut().set_body_force_field(Some(force));
    let (dt, steps) = (1e-6, 20);
    for _ in 0..steps {
        sim.step(dt).unwrap();
    }
    let v = sim.model().velocity();
    let vmax = v.x.max_abs().max(v.y.max_abs()).max(v.z.max_abs());
    // Velocity the force would give a free fluid over the run.
    let scale = fmax * dt * steps as f64 / 1010.0;
    println!("max |v| = {vmax:e} (scale {scale:e})");
    assert!(
        vmax < 1e-10 * scale,
        "spurious velocity {vmax:e} vs {scale:e}"
    );
    let pr = sim.model().pressure();
    let mean = |f: &Field<Center>| f.data().iter().sum::<f64>() / f.data().len() as f64;
    let (mp, ms) = (mean(pr), mean(&psi));
    let err = pr
        .data()
        .iter()
        .zip(psi.data())
        .map(|(a, b)| ((a - mp) - (b - ms)).abs())
        .fold(0.0, f64::max)
        / pa;
    println!("pressure error / amplitude = {err:e}");
    assert!(err < 1e-8, "pressure error {err:e}");
}
