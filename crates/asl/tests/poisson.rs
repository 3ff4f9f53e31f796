//! Fast Poisson solver: exact solve of the discrete system, second-order convergence on a
//! manufactured solution, and a divergence-free velocity after projection.

mod common;

use common::{Lcg, orders};
use metachron_asl::operators::{divergence, gradient};
use metachron_asl::{CartesianGrid, Center, Field, GridParameters, PoissonSolver, VectorField};
use std::f64::consts::PI;

/// Two layers with the paper's thicknesses (7 um + 30 um), so the spacing jumps at the interface.
fn grid(n: usize, ny: usize, nz: usize) -> CartesianGrid {
    CartesianGrid::new(&GridParameters {
        pcl_thickness: 7e-6,
        mucus_thickness: 30e-6,
        pcl_cells: n,
        mucus_cells: 4 * n,
        ny,
        nz,
        length_y: 40e-6,
        length_z: 30e-6,
    })
    .unwrap()
}

/// Volume-weighted mean of a cell field.
fn mean(g: &CartesianGrid, f: &Field<Center>) -> f64 {
    let mut s = 0.0;
    let mut v = 0.0;
    for i in 0..g.nx() {
        for x in f.plane(i) {
            s += x * g.dx(i);
            v += g.dx(i);
        }
    }
    s / v
}

#[test]
fn discrete_system_is_solved_to_round_off() {
    let g = grid(4, 12, 10);
    let mut rng = Lcg(7);
    let mut f = Field::<Center>::zeros(&g);
    for x in f.data_mut() {
        *x = rng.next();
    }
    let m = mean(&g, &f);
    for x in f.data_mut() {
        *x -= m;
    }
    let mut solver = PoissonSolver::new(&g);
    let mut phi = Field::zeros(&g);
    solver.solve(&f, &mut phi);
    // Residual with the independent staggered operators D G.
    let mut grad = VectorField::zeros(&g);
    let mut lap = Field::zeros(&g);
    gradient(&g, &phi, &mut grad);
    divergence(&g, &grad, &mut lap);
    let scale = f.max_abs();
    let res = lap
        .data()
        .iter()
        .zip(f.data())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale;
    println!("relative residual {res:e}");
    assert!(res < 1e-11, "relative residual {res:e}");
    assert!(phi.max_abs() > 0.0);
}

#[test]
fn manufactured_solution_converges_at_second_order() {
    let (h, ly, lz) = (37e-6, 40e-6, 30e-6);
    let exact = |x: f64, y: f64, z: f64| {
        (PI * x / h).cos() * (2.0 * PI * y / ly).cos() * (2.0 * PI * z / lz + 0.3).sin()
            + 0.5 * (2.0 * PI * x / h).cos()
    };
    let source = |x: f64, y: f64, z: f64| {
        let k2 = (PI / h).powi(2) + (2.0 * PI / ly).powi(2) + (2.0 * PI / lz).powi(2);
        -k2 * (PI * x / h).cos() * (2.0 * PI * y / ly).cos() * (2.0 * PI * z / lz + 0.3).sin()
            - 0.5 * (2.0 * PI / h).powi(2) * (2.0 * PI * x / h).cos()
    };
    let mut errors = Vec::new();
    for n in [2, 4, 8] {
        let g = grid(n, 4 * n, 4 * n);
        let f = Field::<Center>::from_fn(&g, |i, j, k| {
            let [x, y, z] = g.position::<Center>(i, j, k);
            source(x, y, z)
        });
        let mut solver = PoissonSolver::new(&g);
        let mut phi = Field::zeros(&g);
        solver.solve(&f, &mut phi);
        let ex = Field::<Center>::from_fn(&g, |i, j, k| {
            let [x, y, z] = g.position::<Center>(i, j, k);
            exact(x, y, z)
        });
        let shift = mean(&g, &phi) - mean(&g, &ex);
        let err = phi
            .data()
            .iter()
            .zip(ex.data())
            .map(|(a, b)| (a - shift - b).abs())
            .fold(0.0, f64::max);
        errors.push(err);
    }
    let p = orders(&errors);
    println!("max errors {errors:?}, observed orders {p:?}");
    // Amplitude 1.5: 0.3% error at 40 x 32 x 32 cells.
    assert!(errors[2] < 5e-3, "error {:e}", errors[2]);
    for q in p {
        assert!((1.9..2.2).contains(&q), "observed order {q}");
    }
}

#[test]
fn projected_velocity_is_divergence_free_to_round_off() {
    let g = grid(4, 16, 8);
    let mut rng = Lcg(11);
    let mut a = VectorField::zeros(&g);
    for x in
        a.x.data_mut()
            .iter_mut()
            .chain(a.y.data_mut())
            .chain(a.z.data_mut())
    {
        *x = rng.next();
    }
    // No flow through the epithelium and the top.
    a.x.plane_mut(0).fill(0.0);
    a.x.plane_mut(g.nx()).fill(0.0);
    let mut div = Field::<Center>::zeros(&g);
    divergence(&g, &a, &mut div);
    let before = div.max_abs();
    for d in div.data_mut() {
        *d = -*d;
    }
    let mut solver = PoissonSolver::new(&g);
    let mut phi = Field::zeros(&g);
    solver.solve(&div, &mut phi);
    let mut v = VectorField::zeros(&g);
    gradient(&g, &phi, &mut v);
    v.axpy(1.0, &a);
    divergence(&g, &v, &mut div);
    let after = div.max_abs();
    println!("max |div| before {before:e}, after {after:e}");
    assert!(before > 1e5);
    assert!(after < 1e-11 * before, "divergence {after:e} vs {before:e}");
}
