//! Temporal order of the projection scheme (gauge variable, Crank-Nicolson, extrapolated
//! convection, eq. 15) on the decaying Taylor-Green vortex of the Navier-Stokes equations in the
//! periodic y-z plane (free-slip x-boundaries, one Maxwell-free mucus layer with convection):
//! $v_y = U\cos ky\,\sin kz\,e^{-2\nu k^2 t}$, $v_z = -U\sin ky\,\cos kz\,e^{-2\nu k^2 t}$.

mod common;

use common::orders;
use metachron_asl::{
    AslParameters, BottomBoundary, GridParameters, Simulation, TimeScheme, TopBoundary, VectorField,
};
use std::f64::consts::PI;

const L: f64 = 1e-4;
const U: f64 = 0.2;
const MU: f64 = 1e-3;
const RHO: f64 = 1000.0;
const T_END: f64 = 1e-4;

fn run(n: usize, steps: usize) -> (VectorField, VectorField) {
    run_with(n, steps, TimeScheme::CrankNicolson)
}

fn run_with(n: usize, steps: usize, scheme: TimeScheme) -> (VectorField, VectorField) {
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    p.maxwell = None;
    p.bottom = BottomBoundary::FreeSlip;
    p.mucus_viscosity = MU;
    p.density = RHO;
    p.numerics.time_scheme = scheme;
    p.grid = GridParameters {
        pcl_cells: 0,
        mucus_cells: 2,
        mucus_thickness: L / n as f64,
        ny: n,
        nz: n,
        length_y: L,
        length_z: L,
        ..GridParameters::default()
    };
    let k = 2.0 * PI / L;
    let nu = MU / RHO;
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let field = |t: f64| {
        let a = U * (-2.0 * nu * k * k * t).exp();
        let mut v = VectorField::zeros(&g);
        v.y.fill_with(|i, j, kk| {
            let [_, y, z] = g.position::<metachron_asl::YFace>(i, j, kk);
            a * (k * y).cos() * (k * z).sin()
        });
        v.z.fill_with(|i, j, kk| {
            let [_, y, z] = g.position::<metachron_asl::ZFace>(i, j, kk);
            -a * (k * y).sin() * (k * z).cos()
        });
        v
    };
    sim.model_mut().set_velocity(&field(0.0));
    let dt = T_END / steps as f64;
    for _ in 0..steps {
        sim.step(dt).unwrap();
    }
    (sim.model().velocity().clone(), field(sim.time()))
}

fn max_diff(a: &VectorField, b: &VectorField) -> f64 {
    let d = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    };
    d(a.y.data(), b.y.data()).max(d(a.z.data(), b.z.data()))
}

#[test]
fn decaying_taylor_green_vortex_is_second_order_in_time() {
    let n = 16;
    let runs: Vec<_> = [10usize, 20, 40, 80].iter().map(|&s| run(n, s)).collect();
    // Temporal error by successive halving (the spatial error is common to all runs).
    let temporal: Vec<f64> = runs
        .windows(2)
        .map(|w| max_diff(&w[0].0, &w[1].0) / U)
        .collect();
    let total: Vec<f64> = runs.iter().map(|r| max_diff(&r.0, &r.1) / U).collect();
    let p = orders(&temporal);
    println!("temporal differences {temporal:?}, orders {p:?}; errors vs exact {total:?}");
    for q in &p {
        assert!((1.85..2.3).contains(q), "observed temporal order {q}");
    }
    // Against the analytic solution: spatial error of 16 x 16 cells, (k h)^2 / 24 ~ 0.6 %.
    assert!(total[3] < 1e-2, "error vs exact {:e}", total[3]);
    assert!(temporal[2] < 1e-3);
    // The decay rate itself: the run must not be steady.
    assert!(runs[3].0.y.max_abs() < 0.5 * U);
}

#[test]
fn taylor_green_spatial_error_is_second_order() {
    // Fine time steps, grids 8, 16, 32: error vs the analytic solution.
    let errors: Vec<f64> = [8usize, 16, 32]
        .iter()
        .map(|&n| {
            let (v, e) = run(n, 10 * n);
            max_diff(&v, &e) / U
        })
        .collect();
    let p = orders(&errors);
    println!("errors {errors:?}, orders {p:?}");
    for q in p {
        assert!((1.85..2.3).contains(&q), "observed spatial order {q}");
    }
}

#[test]
fn bdf2_is_second_order_in_time_too() {
    let n = 16;
    let runs: Vec<_> = [10usize, 20, 40, 80]
        .iter()
        .map(|&s| run_with(n, s, TimeScheme::Bdf2))
        .collect();
    let temporal: Vec<f64> = runs
        .windows(2)
        .map(|w| max_diff(&w[0].0, &w[1].0) / U)
        .collect();
    let total: Vec<f64> = runs.iter().map(|r| max_diff(&r.0, &r.1) / U).collect();
    let p = orders(&temporal);
    println!("BDF2: temporal differences {temporal:?}, orders {p:?}; errors vs exact {total:?}");
    // The backward-Euler first step adds a dt^2 local error, so the global order is 2.
    for q in &p {
        assert!((1.85..2.3).contains(q), "observed temporal order {q}");
    }
    assert!(total[3] < 1e-2, "error vs exact {:e}", total[3]);
}
