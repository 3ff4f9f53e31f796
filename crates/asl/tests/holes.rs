//! Hole constraints (`HoleTreatment::Constraint`) against closed forms.
//!
//! A plane of constrained y-faces at depth `x_p` moving at `U` between the no-slip epithelium
//! and a lid at rest is the suddenly started plate between two walls: on each side the velocity
//! is the series solution of the heat equation with Dirichlet ends. The constraint must hold to
//! the solver tolerance, the velocity must converge to the series at second order (Crank-Nicolson
//! with `dt` proportional to `h`, started from the series at a time after the start), and at steady state the force of the constraint on the liquid
//! is the Couette shear on both sides, `mu U (1/x_p + 1/(H - x_p))` per unit area.

use metachron_asl::{
    AslParameters, Component, GridParameters, ImposedVelocity, Simulation, TimeScheme, TopBoundary,
};
use std::f64::consts::PI;

const H: f64 = 7e-6;
const U: f64 = 1e-4;

fn plate(cells: usize, plane: usize) -> (Simulation, Vec<ImposedVelocity>) {
    plate_with(cells, plane, TimeScheme::CrankNicolson)
}

fn plate_with(
    cells: usize,
    plane: usize,
    scheme: TimeScheme,
) -> (Simulation, Vec<ImposedVelocity>) {
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    p.grid = GridParameters {
        pcl_thickness: H,
        mucus_thickness: 0.0,
        pcl_cells: cells,
        mucus_cells: 0,
        ny: 4,
        nz: 4,
        length_y: 1e-6,
        length_z: 1e-6,
    };
    p.maxwell = None;
    p.numerics.time_scheme = scheme;
    let mut sim = Simulation::new(p).unwrap();
    let imposed: Vec<ImposedVelocity> = (0..4)
        .flat_map(|j| {
            (0..4).map(move |k| ImposedVelocity {
                component: Component::Y,
                index: [plane, j, k],
                value: U,
            })
        })
        .collect();
    sim.model_mut()
        .set_imposed_velocities(imposed.clone())
        .unwrap();
    (sim, imposed)
}

/// The started plate at `xp` between walls at 0 and `H`, at time `t`.
fn series(x: f64, xp: f64, nu: f64, t: f64) -> f64 {
    let (l, xi, steady, sign) = if x < xp {
        (xp, x, U * x / xp, true)
    } else {
        (H - xp, x - xp, U * (1.0 - (x - xp) / (H - xp)), false)
    };
    let mut u = steady;
    for n in 1..400 {
        let k = n as f64 * PI / l;
        let b = if sign {
            2.0 * U * if n % 2 == 0 { 1.0 } else { -1.0 } / (n as f64 * PI)
        } else {
            -2.0 * U / (n as f64 * PI)
        };
        u += b * (k * xi).sin() * (-nu * k * k * t).exp();
    }
    u
}

#[test]
fn started_plate_converges_at_second_order_and_holds_exactly() {
    started_plate(TimeScheme::CrankNicolson, 5e-4);
    started_plate(TimeScheme::Bdf2, 5e-4);
}

fn started_plate(scheme: TimeScheme, bound: f64) {
    let nu = 1e-3 / 1010.0;
    let xp = 0.25 * H;
    let t_start = 0.02 * xp * xp / nu;
    let t_end = 0.1 * xp * xp / nu;
    let mut errors = Vec::new();
    for (cells, plane) in [(10, 2), (30, 7), (90, 22)] {
        let (mut sim, imposed) = plate_with(cells, plane, scheme);
        let g = sim.model().grid().clone();
        assert!((g.x_centre(plane) - xp).abs() < 1e-12 * H);
        // Start from the series at t0 > 0: the sudden start itself is a jump of the boundary
        // data, which any one-step scheme resolves only to first order in dt.
        let mut v0 = sim.model().velocity().clone();
        v0.y.fill_with(|i, _, _| series(g.x_centre(i), xp, nu, t_start));
        for f in &imposed {
            v0.y.set(f.index[0], f.index[1], f.index[2], U);
        }
        sim.model_mut().set_velocity(&v0);
        sim.model_mut().set_time(t_start);
        let steps = 2 * cells;
        let dt = (t_end - t_start) / steps as f64;
        for _ in 0..steps {
            sim.step(dt).unwrap();
            let v = &sim.model().velocity().y;
            for f in &imposed {
                let got = v.get(f.index[0], f.index[1], f.index[2]);
                assert!((got - U).abs() < 1e-9 * U, "constraint slipped: {got:e}");
            }
        }
        let v = &sim.model().velocity().y;
        let err = (0..cells)
            .map(|i| (v.get(i, 1, 2) - series(g.x_centre(i), xp, nu, sim.time())).abs())
            .fold(0.0, f64::max)
            / U;
        errors.push(err);
    }
    let orders: Vec<f64> = errors
        .windows(2)
        .map(|e| (e[0] / e[1]).ln() / 3f64.ln())
        .collect();
    println!("started plate, {scheme:?}: max errors / U {errors:?}, orders {orders:.2?}");
    assert!(errors[2] < bound, "{errors:?}");
    assert!(orders.iter().all(|&o| o > 1.8), "orders {orders:?}");
}

#[test]
fn steady_force_of_the_constraint_is_the_couette_shear() {
    let (mut sim, _) = plate(10, 2);
    let g = sim.model().grid().clone();
    let (mu, nu) = (1e-3, 1e-3 / 1010.0);
    let xp = g.x_centre(2);
    let settle = 12.0 * (H - xp).powi(2) / nu;
    let dt = 1e-6;
    sim.run_until(settle, dt).unwrap();
    let exact = mu * U * (1.0 / xp + 1.0 / (H - xp)) * g.length_y() * g.length_z();
    let force = sim.hole_force();
    let err = (force[1] - exact).abs() / exact;
    println!(
        "steady constraint force {:.6e} N, Couette {exact:.6e} N, error {err:.2e}",
        force[1]
    );
    assert!(err < 1e-6, "{err:e}");
    assert!(force[0].abs() < 1e-12 * exact && force[2].abs() < 1e-12 * exact);
}

#[test]
fn constraint_across_the_pcl_mucus_interface_holds_with_the_viscosity_jump() {
    // A column of cells moving in y from the PCL into the Maxwell mucus: the constrained solve
    // carries the interface terms of the full viscous stress and the holes together.
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    p.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny: 16,
        nz: 8,
        length_y: 4e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let mut imposed = Vec::new();
    for i in 2..6 {
        for f in ImposedVelocity::cell(&g, [i, 5, 2], [0.0, 1e-6, 0.0]) {
            if !imposed
                .iter()
                .any(|e: &ImposedVelocity| e.component == f.component && e.index == f.index)
            {
                imposed.push(f);
            }
        }
    }
    sim.model_mut()
        .set_imposed_velocities(imposed.clone())
        .unwrap();
    assert_eq!(sim.model().hole_constraints().hole_cells(), 4);
    let mut impulse = 0.0;
    for _ in 0..3 {
        sim.step(1e-5).unwrap();
        impulse += sim.hole_force()[1] * 1e-5;
        let v = sim.model().velocity();
        let h = sim.model().hole_constraints();
        for c in [Component::X, Component::Y, Component::Z] {
            let (faces, values) = h.faces(c);
            let data = match c {
                Component::X => v.x.data(),
                Component::Y => v.y.data(),
                Component::Z => v.z.data(),
            };
            for (&f, &want) in faces.iter().zip(values) {
                assert!(
                    (data[f] - want).abs() < 1e-13,
                    "{c:?} face {f}: {:e}",
                    data[f]
                );
            }
        }
        assert!(sim.last_interface_iterations() > 0);
    }
    // The liquid is dragged in +y: the momentum given to it points along the motion (the force
    // of single steps oscillates: Crank-Nicolson does not damp the stiff modes at
    // nu dt / h^2 = 160).
    assert!(impulse > 0.0, "{impulse:e}");
}

/// The constraint force on a column of hole cells started in a quiescent PCL, over 20 steps at
/// nu dt / h^2 = 160.
fn column_forces(scheme: TimeScheme) -> Vec<f64> {
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    p.grid = GridParameters {
        pcl_thickness: 4e-6,
        mucus_thickness: 0.0,
        pcl_cells: 16,
        mucus_cells: 0,
        ny: 16,
        nz: 8,
        length_y: 4e-6,
        length_z: 2e-6,
    };
    p.maxwell = None;
    p.numerics.time_scheme = scheme;
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let mut imposed: Vec<ImposedVelocity> = Vec::new();
    for i in 2..10 {
        for f in ImposedVelocity::cell(&g, [i, 5, 2], [0.0, 1e-6, 0.0]) {
            if !imposed
                .iter()
                .any(|e| e.component == f.component && e.index == f.index)
            {
                imposed.push(f);
            }
        }
    }
    sim.model_mut().set_imposed_velocities(imposed).unwrap();
    (0..20)
        .map(|_| {
            sim.step(1e-5).unwrap();
            sim.hole_force()[1]
        })
        .collect()
}

#[test]
fn bdf2_damps_the_ringing_of_the_constraint_force() {
    // A body started impulsively feels a force that decays monotonically. Crank-Nicolson's
    // amplification factor near -1 for the grid-scale modes makes it ring from step to step;
    // BDF2 damps them.
    let cn = column_forces(TimeScheme::CrankNicolson);
    let bdf = column_forces(TimeScheme::Bdf2);
    println!("constraint force, Crank-Nicolson {cn:?}\nconstraint force, BDF2 {bdf:?}");
    // Step-to-step ringing: the mean second difference over the last six steps, relative.
    let rings = |f: &[f64]| {
        let tail = &f[f.len() - 6..];
        tail.windows(3)
            .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
            .sum::<f64>()
            / (4.0 * tail[5])
    };
    let (r_cn, r_bdf) = (rings(&cn), rings(&bdf));
    println!("ringing: Crank-Nicolson {r_cn:.2e}, BDF2 {r_bdf:.2e}");
    assert!(r_cn > 5e-4, "Crank-Nicolson was expected to ring: {r_cn:e}");
    assert!(r_bdf < 1e-4, "BDF2 rings: {r_bdf:e}");
    // Both reach the same steady force (the same discrete steady problem).
    let (a, b) = (cn[cn.len() - 1], bdf[bdf.len() - 1]);
    assert!((a - b).abs() < 1e-3 * b, "steady forces {a:e} and {b:e}");
    assert!(bdf.iter().all(|&f| f > 0.0));
}
