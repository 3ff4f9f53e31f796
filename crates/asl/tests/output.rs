//! Snapshots and profiles: the VTK file has the layout ParaView expects, the CSV the rows.

use metachron_asl::output::{DepthProfile, Probe, write_vtk};
use metachron_asl::{AslParameters, GridParameters, Simulation, TopBoundary};

#[test]
fn vtk_snapshot_and_profiles_are_written() {
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.01, 0.0],
        period: 4.0,
    });
    p.grid = GridParameters {
        pcl_cells: 2,
        mucus_cells: 4,
        ny: 3,
        nz: 2,
        length_y: 3e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    let mut sim = Simulation::new(p).unwrap();
    let mut probe = Probe::new([5, 0, 0]);
    for _ in 0..5 {
        sim.step(1e-3).unwrap();
        probe.record(sim.model());
    }
    let dir = std::env::temp_dir().join(format!("asl-output-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let vtk = dir.join("snapshot.vtk");
    write_vtk(sim.model(), &vtk).unwrap();
    let bytes = std::fs::read(&vtk).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    assert!(text.starts_with("# vtk DataFile Version 3.0"));
    assert!(text.contains("DIMENSIONS 7 4 3"));
    assert!(text.contains("CELL_DATA 36"));
    // Coordinates (7 + 4 + 3) + velocity 3 + pressure 1 + tensor 9 per cell, 4 bytes each.
    let payload = 4 * ((7 + 4 + 3) + 36 * (3 + 1 + 9));
    assert!(bytes.len() > payload && bytes.len() < payload + 400);

    let profile = DepthProfile::plane_average(sim.model());
    assert_eq!(profile.rows.len(), 6);
    // The surface is driven along +y: the top moves fastest.
    assert!(profile.rows[5].velocity[1] > profile.rows[0].velocity[1]);
    assert!(profile.rows[5].velocity[1] > 0.0);
    let csv = dir.join("profile.csv");
    profile.write_csv(&csv).unwrap();
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        2 + 6
    );
    let column = DepthProfile::column(sim.model(), 1, 1);
    assert_eq!(column.rows.len(), 6);
    let series = dir.join("probe.csv");
    probe.write_csv(&series).unwrap();
    assert_eq!(
        std::fs::read_to_string(&series).unwrap().lines().count(),
        2 + 5
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
