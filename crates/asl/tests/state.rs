//! Snapshots of the model state: rolling back and stepping again repeats the steps bit for
//! bit (the Schwarz iteration of the overset coupling and the FMU state rely on it).

use metachron_asl::{
    AslError, AslParameters, GridParameters, ImposedVelocity, Simulation, TimeScheme, TopBoundary,
};

fn sim(scheme: TimeScheme, ny: usize) -> Simulation {
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.02, 0.01],
        period: 0.25,
    });
    p.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny,
        nz: 8,
        length_y: 4e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    p.numerics.time_scheme = scheme;
    let mut s = Simulation::new(p).unwrap();
    let g = s.model().grid().clone();
    let mut imposed: Vec<ImposedVelocity> = Vec::new();
    for i in 2..6 {
        for f in ImposedVelocity::cell(&g, [i, 5, 2], [0.0, 1e-6, 0.0]) {
            if !imposed
                .iter()
                .any(|e| e.component == f.component && e.index == f.index)
            {
                imposed.push(f);
            }
        }
    }
    s.model_mut().set_imposed_velocities(imposed).unwrap();
    s
}

#[test]
fn rolling_back_repeats_the_steps_bit_for_bit() {
    for scheme in [TimeScheme::CrankNicolson, TimeScheme::Bdf2] {
        let mut a = sim(scheme, 16);
        for _ in 0..3 {
            a.step(1e-4).unwrap();
        }
        let snapshot = a.model().state();
        for _ in 0..3 {
            a.step(1e-4).unwrap();
        }
        let first = a.model().state();
        a.model_mut().restore(&snapshot).unwrap();
        assert!(a.model().state() == snapshot);
        for _ in 0..3 {
            a.step(1e-4).unwrap();
        }
        assert!(
            a.model().state() == first,
            "{scheme:?}: the repeated steps differ"
        );
        // Into a fresh model of the same parameters.
        let mut b = sim(scheme, 16);
        b.model_mut().restore(&snapshot).unwrap();
        for _ in 0..3 {
            b.step(1e-4).unwrap();
        }
        assert!(
            b.model().state() == first,
            "{scheme:?}: a fresh model differs"
        );
        assert!(first.time() > snapshot.time());
    }
}

#[test]
fn a_snapshot_of_another_grid_is_refused() {
    let a = sim(TimeScheme::Bdf2, 16);
    let mut b = sim(TimeScheme::Bdf2, 8);
    let before = b.model().state();
    match b.model_mut().restore(&a.model().state()) {
        Err(AslError::InvalidParameter { name, .. }) => assert_eq!(name, "state"),
        other => panic!("expected a refusal, got {other:?}"),
    }
    assert!(b.model().state() == before);
}
