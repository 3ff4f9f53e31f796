//! How much of a velocity imposed on background faces holds at the end of a background step,
//! for the two treatments of the holes.
//!
//! Section 4.3, step 3 of the paper writes the cilium solution into the background nodes inside
//! the cilium grids and then advances the background from those values
//! (`HoleTreatment::InitialValue`). `HoleTreatment::Constraint` (the default) makes them
//! constraints of the step's implicit solve instead. This example imposes v_y = 1e-4 m/s on the
//! y-faces of a column of cells (a cilium-sized line of holes, x from 0.25 to 6 um) in a
//! quiescent PCL and reports, after one step of dt, the mean velocity left on those faces over
//! the imposed value, for diffusion numbers nu dt / h^2 from 0.01 to the paper's ~4000, and the
//! GMRES iterations of the constrained step:
//!
//!     cargo run --release -p metachron-overset --example hole_retention

use metachron_asl::{
    AslParameters, Component, GridParameters, HoleTreatment, ImposedVelocity, Simulation,
    TopBoundary,
};

fn main() {
    let mut params = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    params.grid = GridParameters {
        pcl_thickness: 7e-6,
        mucus_thickness: 0.0,
        pcl_cells: 28,
        mucus_cells: 0,
        ny: 32,
        nz: 32,
        length_y: 8e-6,
        length_z: 8e-6,
    };
    params.maxwell = None;
    let h: f64 = 0.25e-6;
    let nu = params.pcl_viscosity / params.density;
    let imposed: Vec<ImposedVelocity> = (1..24)
        .map(|i| ImposedVelocity {
            component: Component::Y,
            index: [i, 16, 16],
            value: 1e-4,
        })
        .collect();
    println!("nu dt / h^2 | dt [s]   | left, initial value | left, constraint | GMRES iterations");
    for dt in [1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 2.38e-4] {
        let mut left = [0.0; 2];
        let mut iterations = 0;
        for (n, treatment) in [HoleTreatment::InitialValue, HoleTreatment::Constraint]
            .into_iter()
            .enumerate()
        {
            let mut p = params.clone();
            p.numerics.hole_treatment = treatment;
            let mut sim = Simulation::new(p).expect("valid parameters");
            sim.model_mut()
                .set_imposed_velocities(imposed.clone())
                .expect("faces inside the grid");
            sim.step(dt).expect("step");
            iterations = sim.last_interface_iterations();
            let v = &sim.model().velocity().y;
            left[n] = imposed
                .iter()
                .map(|f| v.get(f.index[0], f.index[1], f.index[2]))
                .sum::<f64>()
                / (imposed.len() as f64 * 1e-4);
        }
        println!(
            "{:>11.3e} | {dt:.2e} | {:>+19.6} | {:>+16.12} | {iterations}",
            nu * dt / (h * h),
            left[0],
            left[1]
        );
    }
}
