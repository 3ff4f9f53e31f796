//! The iterative solve (conjugate gradients preconditioned by the cilia's own blocks) against
//! the dense Cholesky of the same system, the isolated-cilium resistance against its closed
//! forms (the whole-matrix translation resistance of a lone cilium, and the drag of that
//! cilium translating), the iteration count as the array grows, and its errors.

mod common;

use metachron_stokeslet::{
    CiliumLoads, FarField, Periodicity, ResistanceEstimate, Solver, StokesletConfig,
    StokesletError, StokesletFluid, Vec3,
};

const NODES: usize = 21;

/// `count` bent cilia of 21 nodes, `spacing` apart along z, each bent a little differently in
/// its own plane z = const, with beat-like velocities (proportional to the height, along y).
fn array(count: usize, spacing: f64) -> (Vec<Vec<Vec3>>, Vec<Vec<Vec3>>) {
    let ds = 7e-6 / 20.0;
    let positions: Vec<Vec<Vec3>> = (0..count)
        .map(|i| {
            let mut p = vec![[0.0, 0.0, i as f64 * spacing]];
            for j in 1..NODES {
                let theta = (0.6 + 0.5 * (1.3 * i as f64).sin()) * (j as f64 - 0.5) / 20.0;
                let q = p[j - 1];
                p.push([q[0] + ds * theta.cos(), q[1] + ds * theta.sin(), q[2]]);
            }
            p
        })
        .collect();
    let velocities = positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let phase = (0.7 * i as f64).cos();
            p.iter()
                .map(|x| [2e-6 * phase, 1e-4 * phase * x[0] / 7e-6, 1e-6])
                .collect()
        })
        .collect();
    (positions, velocities)
}

fn conjugate_gradients(tolerance: f64) -> StokesletConfig {
    StokesletConfig {
        resistance: ResistanceEstimate::IsolatedCilium,
        solver: Solver::ConjugateGradients {
            tolerance,
            max_iterations: 200,
            far_field: None,
        },
        ..StokesletConfig::airway()
    }
}

fn evaluate(
    config: StokesletConfig,
    p: &[Vec<Vec3>],
    v: &[Vec<Vec3>],
) -> (Vec<CiliumLoads>, usize) {
    let mut fluid = StokesletFluid::new(config).unwrap();
    let mut out = vec![CiliumLoads::zeros(NODES); p.len()];
    fluid.evaluate(p, v, &mut out).unwrap();
    (out, fluid.iterations())
}

/// Largest force difference over the largest force.
fn relative_difference(a: &[CiliumLoads], b: &[CiliumLoads]) -> f64 {
    let (mut diff, mut max) = (0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        for (f, g) in x.force.iter().zip(&y.force) {
            for k in 0..3 {
                diff = diff.max((f[k] - g[k]).abs());
                max = max.max(g[k].abs());
            }
        }
    }
    diff / max
}

#[test]
fn conjugate_gradients_reach_the_cholesky_forces_at_the_tolerance() {
    let (p, v) = array(8, 2e-6);
    let cholesky = StokesletConfig {
        resistance: ResistanceEstimate::IsolatedCilium,
        ..StokesletConfig::airway()
    };
    let (exact, _) = evaluate(cholesky, &p, &v);
    let mut previous = f64::INFINITY;
    for tolerance in [1e-4, 1e-7, 1e-10] {
        let (iterated, iterations) = evaluate(conjugate_gradients(tolerance), &p, &v);
        let d = relative_difference(&iterated, &exact);
        println!("tolerance {tolerance:e}: {iterations} iterations, force error {d:.2e}");
        // The residual bounds the error through the condition number of the preconditioned
        // system, which is small (the interaction is weak beside a cilium's own block).
        assert!(d < 100.0 * tolerance, "tolerance {tolerance:e}: {d:e}");
        assert!(d < previous);
        previous = d;
        // Frest = F + R v with the same R in both.
        for (a, b) in iterated.iter().zip(&exact) {
            assert_eq!(a.resistance, b.resistance);
        }
    }
}

#[test]
fn the_isolated_cilium_resistance_of_a_lone_cilium_is_its_translation_resistance() {
    // One cilium: its own block is the whole matrix, so the isolated estimate must equal the
    // whole-matrix translation resistance, and its sum is the cilium's translational drag.
    let (p, v) = array(1, 2e-6);
    let (isolated, _) = evaluate(conjugate_gradients(1e-12), &p, &v);
    let (whole, _) = evaluate(StokesletConfig::airway(), &p, &v);
    let scale = whole[0].resistance[5][1][1];
    for (a, b) in isolated[0].resistance.iter().zip(&whole[0].resistance) {
        for (ra, rb) in a.iter().zip(b) {
            for (x, y) in ra.iter().zip(rb) {
                assert!((x - y).abs() < 1e-10 * scale, "{x:e} vs {y:e}");
            }
        }
    }
    // The drag of the cilium translating along y: the force sum of the solve with every node
    // moving at 1 m/s along y equals sum_j R_j e_y.
    let unit: Vec<Vec<Vec3>> = vec![vec![[0.0, 1.0, 0.0]; NODES]];
    let (loads, _) = evaluate(conjugate_gradients(1e-13), &p, &unit);
    let drag: f64 = loads[0].force.iter().map(|f| -f[1]).sum();
    let from_r: f64 = isolated[0].resistance.iter().map(|r| r[1][1]).sum();
    assert!(
        (drag - from_r).abs() < 1e-9 * drag,
        "{drag:e} vs {from_r:e}"
    );
}

#[test]
fn the_iteration_count_grows_slowly_with_the_number_of_cilia() {
    let mut counts = Vec::new();
    for count in [4, 16, 64] {
        let (p, v) = array(count, 2e-6);
        let (_, iterations) = evaluate(conjugate_gradients(1e-10), &p, &v);
        println!("{count} cilia 2 um apart: {iterations} iterations to 1e-10");
        counts.push(iterations);
    }
    // 16x the cilia, at most 2x the iterations (measured: 13, 17, 21).
    assert!(counts[2] <= 2 * counts[0], "{counts:?}");
    let (p, v) = array(16, 1e-3);
    let (_, far) = evaluate(conjugate_gradients(1e-10), &p, &v);
    println!("16 cilia 1 mm apart: {far} iterations");
    // Far apart the preconditioner is the inverse, up to an interaction of order (a/d)^3.
    assert!(far <= 3, "{far}");
}

#[test]
fn periodic_arrays_agree_with_cholesky() {
    let (p, v) = array(4, 2e-6);
    let periodic = Some(Periodicity {
        y: None,
        z: Some(8e-6),
        cutoff: 80e-6,
    });
    let cholesky = StokesletConfig {
        resistance: ResistanceEstimate::IsolatedCilium,
        periodic: periodic.clone(),
        ..StokesletConfig::airway()
    };
    let (exact, _) = evaluate(cholesky, &p, &v);
    let (iterated, iterations) = evaluate(
        StokesletConfig {
            periodic,
            ..conjugate_gradients(1e-11)
        },
        &p,
        &v,
    );
    let d = relative_difference(&iterated, &exact);
    println!("periodic along z: {iterations} iterations, force error {d:.2e}");
    assert!(d < 1e-9, "{d:e}");
}

#[test]
fn bad_settings_and_a_solve_that_does_not_converge_are_errors() {
    let refuse = |config: StokesletConfig, name: &str| match StokesletFluid::new(config) {
        Err(StokesletError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
        other => panic!("{name}: {other:?}"),
    };
    refuse(conjugate_gradients(0.0), "solver.tolerance");
    refuse(conjugate_gradients(1.0), "solver.tolerance");
    refuse(conjugate_gradients(f64::NAN), "solver.tolerance");
    refuse(
        StokesletConfig {
            solver: Solver::ConjugateGradients {
                tolerance: 1e-10,
                max_iterations: 0,
                far_field: None,
            },
            ..conjugate_gradients(1e-10)
        },
        "solver.max_iterations",
    );
    refuse(
        StokesletConfig {
            resistance: ResistanceEstimate::CiliumTranslation,
            ..conjugate_gradients(1e-10)
        },
        "resistance",
    );
    let (p, v) = array(8, 2e-6);
    let mut fluid = StokesletFluid::new(StokesletConfig {
        solver: Solver::ConjugateGradients {
            tolerance: 1e-14,
            max_iterations: 2,
            far_field: None,
        },
        ..conjugate_gradients(1e-10)
    })
    .unwrap();
    let mut out = vec![CiliumLoads::zeros(NODES); 8];
    let before = out.clone();
    match fluid.evaluate(&p, &v, &mut out) {
        Err(e @ StokesletError::NotConverged(n)) => {
            assert_eq!(n.iterations, 2);
            assert!(n.residual > 1e-14 && n.residual.is_finite());
            let message = e.to_string();
            assert!(message.contains("max_iterations"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(out, before, "outputs changed by a failed evaluation");
}

#[test]
fn the_solver_table_parses_and_refuses_unknown_keys() {
    #[derive(serde::Deserialize)]
    struct Table {
        solver: Solver,
    }
    let parse = |text: &str| toml::from_str::<Table>(text).map(|t| t.solver);
    let good = parse(
        "[solver.conjugate-gradients]\ntolerance = 1e-10\nmax_iterations = 50\n\
         far_field = { distance = 1e-5, group = 4 }",
    )
    .unwrap();
    assert_eq!(
        good,
        Solver::ConjugateGradients {
            tolerance: 1e-10,
            max_iterations: 50,
            far_field: Some(FarField {
                distance: 1e-5,
                group: 4
            }),
        }
    );
    assert_eq!(parse("solver = \"cholesky\"").unwrap(), Solver::Cholesky);
    for bad in [
        "solver = \"gmres\"",
        "[solver.conjugate-gradients]\ntolerance = 1e-10",
        "[solver.conjugate-gradients]\ntolerance = 1e-10\nmax_iterations = 5\nextra = 1",
        "[solver.conjugate-gradients]\ntolerance = 1e-10\nmax_iterations = 5\n\
         far_field = { distance = 1e-5 }",
    ] {
        assert!(parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn the_coarse_far_field_converges_to_the_exact_interaction() {
    let (p, v) = array(64, 2e-6);
    let (exact, _) = evaluate(conjugate_gradients(1e-12), &p, &v);
    let distances = [5e-6, 10e-6, 20e-6, 40e-6];
    let mut errors = Vec::new();
    for group in [2, 4] {
        let mut row = Vec::new();
        for distance in distances {
            let config = StokesletConfig {
                solver: Solver::ConjugateGradients {
                    tolerance: 1e-12,
                    max_iterations: 200,
                    far_field: Some(FarField { distance, group }),
                },
                ..conjugate_gradients(1e-12)
            };
            let (coarse, iterations) = evaluate(config, &p, &v);
            let d = relative_difference(&coarse, &exact);
            println!(
                "group {group}, distance {distance:e}: error {d:.2e}, {iterations} iterations"
            );
            row.push(d);
        }
        // Observed order of the decay in the distance d (sizes 1/d).
        let inverse = distances.map(|d| 1.0 / d);
        let orders = common::orders(&inverse, &row);
        println!("group {group}: orders {orders:.2?}");
        // Measured 1.7-2.5: the aggregation error of a group of extent l at distance d is
        // l/d of an interaction that falls as 1/d^3, summed over the row beyond d.
        assert!(orders.iter().all(|&o| o > 1.5), "{orders:?}");
        errors.push(row);
    }
    for (fine, coarse) in errors[0].iter().zip(&errors[1]) {
        assert!(
            fine < coarse,
            "groups of 2 must beat groups of 4: {fine:e} vs {coarse:e}"
        );
    }
    // Groups of 4 beyond 10 um (the preset): 1.4e-3 of the largest force.
    assert!(errors[1][1] < 2e-3, "{:e}", errors[1][1]);
}
