//! A bad state stops the run with an error naming time, cell and variable (never a panic).

use metachron_asl::{
    AslError, AslParameters, GridParameters, ImposedVelocity, Simulation, TopBoundary, VectorField,
};

fn small(top: TopBoundary) -> Simulation {
    let mut p = AslParameters::paper(top);
    p.grid = GridParameters {
        pcl_cells: 2,
        mucus_cells: 4,
        ny: 4,
        nz: 4,
        length_y: 4e-6,
        length_z: 4e-6,
        ..GridParameters::default()
    };
    Simulation::new(p).unwrap()
}

const STILL: TopBoundary = TopBoundary::Lid {
    velocity: [0.0, 0.0],
};

#[test]
fn nan_is_reported_with_cell_and_variable() {
    let mut sim = small(STILL);
    let g = sim.model().grid().clone();
    let mut v = VectorField::zeros(&g);
    v.z.set(3, 2, 1, f64::NAN);
    sim.model_mut().set_velocity(&v);
    match sim.step(1e-6) {
        Err(AslError::NonFinite { cell, variable, .. }) => {
            assert_eq!(variable, "velocity_z");
            assert_eq!(cell, [3, 2, 1]);
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
}

#[test]
fn cfl_violation_is_reported() {
    let mut sim = small(STILL);
    let g = sim.model().grid().clone();
    let mut v = VectorField::zeros(&g);
    v.y.set(4, 1, 2, 1.0); // 1 m/s across 1 um cells
    sim.model_mut().set_velocity(&v);
    let err = sim.step(1e-5).unwrap_err();
    match err {
        AslError::CflViolation {
            cell,
            variable,
            courant,
            time,
            ..
        } => {
            assert_eq!((cell, variable), ([4, 1, 2], "velocity_y"));
            assert!((courant - 10.0).abs() < 1e-9);
            assert_eq!(time, 0.0);
        }
        other => panic!("expected CflViolation, got {other:?}"),
    }
    assert!(err.to_string().contains("velocity_y"));
}

#[test]
fn loss_of_positive_definiteness_is_reported() {
    let mut sim = small(STILL);
    let m = sim.model().parameters().maxwell.unwrap();
    let s = sim.model_mut().stress_mut().unwrap().stress_mut();
    // c_xx = 1 + tau_xx / G < 0 in mucus cell 1 (grid cell 3).
    s.components[0].set(1, 2, 3, -3.0 * m.modulus());
    match sim.step(1e-6) {
        Err(AslError::LossOfPositiveDefiniteness { cell, minor, .. }) => {
            assert_eq!(cell, [3, 2, 3]);
            assert_eq!(minor, 1);
        }
        other => panic!("expected LossOfPositiveDefiniteness, got {other:?}"),
    }
}

#[test]
fn imposed_cell_velocities_hold_and_bad_faces_are_rejected() {
    let mut sim = small(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    let g = sim.model().grid().clone();
    let imposed = ImposedVelocity::cell(&g, [1, 3, 3], [0.0, 1e-5, 0.0]);
    sim.model_mut()
        .set_imposed_velocities(imposed.to_vec())
        .unwrap();
    sim.step(1e-6).unwrap();
    // The constrained faces end the step at the imposed values, and the motion drives the fluid.
    let v = sim.model().velocity();
    for f in &imposed {
        let [i, j, k] = f.index;
        let got = match f.component {
            metachron_asl::Component::X => v.x.get(i, j, k),
            metachron_asl::Component::Y => v.y.get(i, j, k),
            metachron_asl::Component::Z => v.z.get(i, j, k),
        };
        assert!((got - f.value).abs() < 1e-12, "{f:?}: {got:e}");
    }
    let mut neighbours = 0;
    for j in [2, 5] {
        neighbours += usize::from(v.y.get(1, j, 3) > 1e-8);
    }
    assert_eq!(neighbours, 2, "the fluid next to the cell is dragged along");
    // The projected field stays divergence-free.
    let mut div = metachron_asl::Field::zeros(&g);
    metachron_asl::operators::divergence(&g, sim.model().velocity(), &mut div);
    assert!(div.max_abs() * g.dx(0) < 1e-12 * 1e-5);
    let bad = |component, index, value| {
        vec![ImposedVelocity {
            component,
            index,
            value,
        }]
    };
    for (list, what) in [
        (
            bad(metachron_asl::Component::X, [99, 0, 0], 0.0),
            "outside the grid",
        ),
        (
            bad(metachron_asl::Component::Y, [1, 0, 0], f64::NAN),
            "not finite",
        ),
        (
            [
                bad(metachron_asl::Component::Z, [1, 0, 0], 0.0),
                bad(metachron_asl::Component::Z, [1, 0, 0], 1.0),
            ]
            .concat(),
            "listed twice",
        ),
    ] {
        match sim.model_mut().set_imposed_velocities(list) {
            Err(AslError::InvalidParameter { name, reason }) => {
                assert_eq!(name, "imposed_velocity");
                assert!(reason.contains(what), "{reason}");
            }
            other => panic!("expected InvalidParameter for {what}, got {other:?}"),
        }
    }
    // The previous list is kept.
    assert_eq!(sim.model().imposed_velocities(), &imposed[..]);
}

#[test]
fn unknown_configuration_keys_are_rejected() {
    let p = AslParameters::paper(STILL);
    let mut json = serde_json::to_value(&p).unwrap();
    json["viscosty"] = serde_json::json!(1.0);
    assert!(serde_json::from_value::<AslParameters>(json).is_err());
    let back: AslParameters = serde_json::from_value(serde_json::to_value(&p).unwrap()).unwrap();
    assert_eq!(back, p);
}

#[test]
fn unconverged_interface_solve_is_reported() {
    // A cell moving across the interface excites every Fourier mode of the interface coupling;
    // one GMRES iteration cannot reach the default tolerance.
    let mut p = AslParameters::paper(STILL);
    p.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny: 16,
        nz: 8,
        length_y: 4e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    p.numerics.interface_max_iterations = 1;
    p.numerics.hole_treatment = metachron_asl::HoleTreatment::InitialValue;
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    sim.model_mut()
        .set_imposed_velocities(ImposedVelocity::cell(&g, [3, 5, 2], [1e-6, 1e-6, 0.0]).to_vec())
        .unwrap();
    match sim.step(1e-4) {
        Err(AslError::NotConverged {
            iterations,
            residual,
            time,
            ..
        }) => {
            assert_eq!(iterations, 1);
            assert!(residual > 1e-8, "relative residual {residual:e}");
            assert_eq!(time, 1e-4);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
}
