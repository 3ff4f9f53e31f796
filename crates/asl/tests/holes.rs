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

/// A body lying on the epithelium: the hole cells of the two bottom layers over the whole
/// periodic plane (x from 0 to 2h), their x wall faces not listed (a cut of the hole region
/// clipped at the wall leaves them out by round-off, and they are never constrained), and the
/// y-faces of the layer above moving at `U` (the plane x_p = 5h/2). The values inside the body
/// carry the divergence of an interpolation error (`noise` on the x-faces between its layers).
fn body_on_the_wall(noise: f64, list_wall_faces: bool) -> (Simulation, Vec<ImposedVelocity>) {
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    let n = 8;
    p.grid = GridParameters {
        pcl_thickness: H,
        mucus_thickness: 0.0,
        pcl_cells: 28,
        mucus_cells: 0,
        ny: n,
        nz: n,
        length_y: 2e-6,
        length_z: 2e-6,
    };
    p.maxwell = None;
    p.numerics.time_scheme = TimeScheme::Bdf2;
    let sim = Simulation::new(p).unwrap();
    let mut imposed = Vec::new();
    for j in 0..n {
        for k in 0..n {
            let pattern =
                (2.0 * PI * j as f64 / n as f64).cos() + (2.0 * PI * k as f64 / n as f64).sin();
            let face = |component, i, value| ImposedVelocity {
                component,
                index: [i, j, k],
                value,
            };
            if list_wall_faces {
                imposed.push(face(Component::X, 0, noise * pattern));
            }
            imposed.push(face(Component::X, 1, noise * pattern));
            imposed.push(face(Component::X, 2, 0.0));
            for i in 0..3 {
                imposed.push(face(Component::Y, i, U));
            }
            for i in 0..2 {
                imposed.push(face(Component::Z, i, 0.0));
            }
        }
    }
    (sim, imposed)
}

#[test]
fn holes_against_the_wall_hold_and_give_couette_flow() {
    // The wall cells' x wall faces count as imposed (zero normal velocity by the boundary
    // condition): the two layers are one set of hole cells, the faces inside it are free, and
    // the constrained plane at x_p drives the steady Couette flow, linear from the wall to x_p
    // and from x_p to the lid. (Before, the wall layer was no hole cell, its five imposed faces
    // were all constrained with a net flux from `noise`, and the constrained system had no
    // solution: GMRES stalled, as in the prescribed beat at phase 0.)
    let noise = 1e-2 * U;
    let (mut sim, imposed) = body_on_the_wall(noise, false);
    sim.model_mut().set_imposed_velocities(imposed).unwrap();
    let holes = sim.model().hole_constraints().clone();
    assert_eq!(holes.hole_cells(), 2 * 8 * 8);
    assert_eq!(holes.hole_sets(), 1);
    assert_eq!(
        holes.faces(Component::X).0.len(),
        64,
        "only the top of the body"
    );
    assert_eq!(
        holes.faces(Component::Y).0.len(),
        64,
        "only the moving plane"
    );
    assert!(holes.faces(Component::Z).0.is_empty());
    // One BDF2 step of 1000 s is the steady problem (rho / dt is 1e-10 of mu / h^2).
    sim.step(1e3).unwrap();
    let iterations = sim.last_interface_iterations();
    let g = sim.model().grid().clone();
    let v = sim.model().velocity();
    let xp = g.x_centre(2);
    let mut slip: f64 = 0.0;
    for (c, data) in [(Component::X, v.x.data()), (Component::Y, v.y.data())] {
        let (faces, values) = holes.faces(c);
        for (&f, &want) in faces.iter().zip(values) {
            slip = slip.max((data[f] - want).abs());
        }
    }
    let mut error: f64 = 0.0;
    for i in 0..g.nx() {
        let x = g.x_centre(i);
        let exact = if x <= xp {
            U * x / xp
        } else {
            U * (H - x) / (H - xp)
        };
        for j in 0..8 {
            for k in 0..8 {
                error = error.max((v.y.get(i, j, k) - exact).abs());
                error = error.max(v.z.get(i, j, k).abs());
            }
        }
    }
    let v_x = v.x.max_abs();
    let exact = 1e-3 * U * (1.0 / xp + 1.0 / (H - xp)) * g.length_y() * g.length_z();
    let force_error = (sim.hole_force()[1] - exact).abs() / exact;
    println!(
        "body on the wall: {iterations} GMRES iterations, constraint held to {:.1e} U, \
         Couette error {:.1e} U, |v_x| {:.1e} U, force error {force_error:.1e}",
        slip / U,
        error / U,
        v_x / U
    );
    assert!(slip < 1e-9 * U, "constraint slipped by {slip:e}");
    assert!(error < 1e-8 * U, "Couette error {error:e}");
    assert!(v_x < 1e-8 * U, "normal velocity {v_x:e}");
    assert!(force_error < 1e-7, "{force_error:e}");
    assert!(iterations <= 20, "{iterations} iterations");
    // Listing the wall faces (with any value) changes nothing.
    let (mut listed, imposed) = body_on_the_wall(noise, true);
    listed.model_mut().set_imposed_velocities(imposed).unwrap();
    assert_eq!(listed.model().hole_constraints(), &holes);
}

#[test]
fn a_pocket_of_liquid_enclosed_by_holes_is_made_compatible() {
    // A hollow box: the cells of a 4 x 4 x 4 block's outer layer are hole cells, the 2 x 2 x 2
    // cells inside keep the faces between them free, so they are a pocket of liquid that the
    // constrained faces enclose. Imposed values with a divergence (v_x = U (1 + x / 1 um)) must
    // be corrected in both sets, or the constrained step has no solution.
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    p.grid = GridParameters {
        pcl_thickness: 4e-6,
        mucus_thickness: 0.0,
        pcl_cells: 16,
        mucus_cells: 0,
        ny: 16,
        nz: 16,
        length_y: 4e-6,
        length_z: 4e-6,
    };
    p.maxwell = None;
    p.numerics.time_scheme = TimeScheme::Bdf2;
    // A compatible system converges to round-off; one without a solution stalls.
    p.numerics.interface_tolerance = 1e-12;
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let block = 4..8;
    let inside = |i: usize, j: usize, k: usize| [i, j, k].iter().all(|&n| (5..7).contains(&n));
    let mut imposed: Vec<ImposedVelocity> = Vec::new();
    for i in block.clone() {
        for j in block.clone() {
            for k in block.clone() {
                if inside(i, j, k) {
                    continue;
                }
                for f in ImposedVelocity::cell(&g, [i, j, k], [0.0; 3]) {
                    if imposed
                        .iter()
                        .any(|e| e.component == f.component && e.index == f.index)
                    {
                        continue;
                    }
                    let a = f.index[0];
                    let value = match f.component {
                        Component::X => U * (1.0 + g.x_face(a) / 1e-6),
                        Component::Y => 0.5 * U,
                        Component::Z => 0.0,
                    };
                    imposed.push(ImposedVelocity { value, ..f });
                }
            }
        }
    }
    sim.model_mut().set_imposed_velocities(imposed).unwrap();
    let holes = sim.model().hole_constraints().clone();
    assert_eq!(holes.hole_cells(), 64 - 8);
    assert_eq!(holes.hole_sets(), 1);
    assert_eq!(holes.pockets(), 1);
    // Net outward flux of the pocket and of the shell after the correction.
    let (ny, nz) = (g.ny(), g.nz());
    let plane = ny * nz;
    let (mut pocket, mut shell) = (0.0, 0.0);
    let area = g.dy() * g.dz();
    for (d, c) in [Component::X, Component::Y, Component::Z]
        .into_iter()
        .enumerate()
    {
        let (faces, values) = holes.faces(c);
        for (&f, &v) in faces.iter().zip(values) {
            let (i, j, k) = (f / plane, (f % plane) / nz, f % nz);
            let mut lower = [i, j, k];
            lower[d] -= 1;
            let (lo, hi) = (inside(lower[0], lower[1], lower[2]), inside(i, j, k));
            let in_block = |[a, b, c]: [usize; 3]| [a, b, c].iter().all(|n| block.contains(n));
            let (lo_shell, hi_shell) = (in_block(lower) && !lo, in_block([i, j, k]) && !hi);
            // Outward flux of each set through this face.
            pocket += area * v * (f64::from(u8::from(lo)) - f64::from(u8::from(hi)));
            shell += area * v * (f64::from(u8::from(lo_shell)) - f64::from(u8::from(hi_shell)));
        }
    }
    let scale = U * area;
    println!(
        "pocket: net flux {:.1e}, shell {:.1e} (of U h^2); largest correction {:.3e} U",
        pocket / scale,
        shell / scale,
        holes.flux_correction() / U
    );
    assert!(pocket.abs() < 1e-12 * scale && shell.abs() < 1e-12 * scale);
    sim.step(1e3).unwrap();
    let v = sim.model().velocity();
    let (mut slip, mut norm): (f64, f64) = (0.0, 0.0);
    for (c, data) in [
        (Component::X, v.x.data()),
        (Component::Y, v.y.data()),
        (Component::Z, v.z.data()),
    ] {
        let (faces, values) = holes.faces(c);
        for (&f, &want) in faces.iter().zip(values) {
            slip = slip.max((data[f] - want).abs());
            norm += want * want;
        }
    }
    println!(
        "pocket: {} GMRES iterations, constraint held to {:.1e} U (tolerance {:.1e} U)",
        sim.last_interface_iterations(),
        slip / U,
        1e-12 * norm.sqrt() / U
    );
    assert!(
        slip <= 1e-12 * norm.sqrt(),
        "constraint slipped by {slip:e}"
    );
}
