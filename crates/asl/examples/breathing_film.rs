//! A two-layer airway-surface-liquid film under tidal-breathing air shear, on a small grid.
//!
//! The PCL (7 um, 1 mPa s) lies under 30 um of upper-convected Maxwell mucus (Section 3.1.6);
//! the air drags the surface with 0.01 Pa at a 1 s period (chosen: the paper gives no values).
//! After two periods the example prints the plane-averaged velocity and shear stress against
//! depth, and writes a ParaView snapshot and the profile as CSV into the system temp directory.
//!
//! Run: `cargo run --release -p metachron-asl --example breathing_film`

use metachron_asl::output::{DepthProfile, write_vtk};
use metachron_asl::{AslParameters, GridParameters, Simulation, TopBoundary};

fn main() -> Result<(), metachron_asl::AslError> {
    // Paper physics, coarse grid: 4 PCL cells and 8 mucus cells in depth, 8 x 4 across.
    let mut params = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.01, 0.0],
        period: 1.0,
    });
    params.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny: 8,
        nz: 4,
        length_y: 8e-6,
        length_z: 4e-6,
        ..GridParameters::default()
    };
    let mut sim = Simulation::new(params)?;

    // Crank-Nicolson has no viscous step limit: 500 steps per breathing period (the
    // advective limit, |v| dt / dy < 0.5 with 1 um cells, is what bounds dt).
    let dt = 2e-3;
    sim.run_until(2.0, dt)?;

    let profile = DepthProfile::plane_average(sim.model());
    println!(
        "t = {:.2} s, Courant number {:.2e}",
        sim.time(),
        sim.last_courant()
    );
    println!(
        "{:>10} {:>14} {:>14}",
        "x [um]", "v_y [um/s]", "tau_xy [mPa]"
    );
    for row in &profile.rows {
        println!(
            "{:10.2} {:14.4} {:14.6}",
            row.x * 1e6,
            row.velocity[1] * 1e6,
            row.stress[1] * 1e3
        );
    }

    let dir = std::env::temp_dir();
    write_vtk(sim.model(), &dir.join("asl_breathing_film.vtk"))?;
    profile.write_csv(&dir.join("asl_breathing_film.csv"))?;
    println!(
        "wrote {}",
        dir.join("asl_breathing_film.{vtk,csv}").display()
    );
    Ok(())
}
