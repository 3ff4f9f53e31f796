//! Timing at the paper's background grid (140 x 448 x 112 cells, Section 5): one Poisson solve,
//! one full time step, memory per cell and the effective memory bandwidth of the Poisson solve
//! against a plain parallel copy measured in the same run. Prints `key value` lines that
//! `bench/poisson_vs_numpy.sh` collects.
//!
//! Run: `RAYON_NUM_THREADS=2 cargo run --release -p metachron-asl --example paper_grid_benchmark`

use metachron_asl::{
    AslParameters, Center, Field, GridParameters, PoissonSolver, Simulation, TopBoundary,
    VectorField,
};
use rayon::prelude::*;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn peak_rss_bytes() -> Option<usize> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: usize = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn main() {
    let repeats: usize = std::env::var("ASL_BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    // The paper gives no air-shear values: 0.01 Pa amplitude, 4 s period (15 breaths/min) here.
    let params = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.01, 0.0],
        period: 4.0,
    });
    let gp: GridParameters = params.grid.clone();
    let cells = (gp.pcl_cells + gp.mucus_cells) * gp.ny * gp.nz;
    println!("threads {}", rayon::current_num_threads());
    println!("cells {cells}");

    // Plain parallel copy for the reference bandwidth (read + write).
    let n_copy = 64 << 20; // 64 Mi doubles = 512 MiB
    let src = vec![1.0f64; n_copy];
    let mut dst = vec![0.0f64; n_copy];
    let mut copy = Vec::new();
    for _ in 0..repeats {
        let t = Instant::now();
        dst.par_chunks_mut(1 << 16)
            .zip(src.par_chunks(1 << 16))
            .for_each(|(d, s)| d.copy_from_slice(s));
        copy.push(t.elapsed().as_secs_f64());
    }
    let copy_gbs = 16.0 * n_copy as f64 / median(copy) / 1e9;
    println!("copy_bandwidth_gb_s {copy_gbs:.2}");
    drop((src, dst));

    // Poisson solve.
    let grid = metachron_asl::CartesianGrid::new(&gp).unwrap();
    let mut poisson = PoissonSolver::new(&grid);
    let mut rhs = Field::<Center>::from_fn(&grid, |i, j, k| {
        ((i * 7 + j * 13 + k * 3) % 17) as f64 - 8.0
    });
    let mean = rhs.data().iter().sum::<f64>() / rhs.data().len() as f64;
    rhs.data_mut().iter_mut().for_each(|x| *x -= mean);
    let mut phi = Field::zeros(&grid);
    poisson.solve(&rhs, &mut phi); // warm-up
    let mut times = Vec::new();
    for _ in 0..repeats {
        let t = Instant::now();
        poisson.solve(&rhs, &mut phi);
        times.push(t.elapsed().as_secs_f64());
    }
    let tp = median(times);
    // Bytes moved per cell by one solve (DRAM traffic of the algorithm, plane-local FFT work
    // stays in cache): right-hand side read and solution written (8 + 8); the half spectrum
    // (nz/2+1 of nz complex values: 8.14 B per cell) written by the forward transforms, read
    // and written by the forward sweep, read and written by the backward sweep, read by the
    // inverse transforms (6 passes); the Thomas coefficients (4.07 B) written and read.
    let half = 16.0 * (gp.nz / 2 + 1) as f64 / gp.nz as f64;
    let bytes_per_cell = 16.0 + 6.0 * half + 2.0 * half / 2.0;
    println!("poisson_bytes_per_cell_moved {bytes_per_cell:.1}");
    println!("poisson_s {tp:.4}");
    let rms = (phi.data().iter().map(|x| x * x).sum::<f64>() / phi.data().len() as f64).sqrt();
    println!("poisson_checksum {rms:.12e}");
    println!(
        "poisson_bandwidth_gb_s {:.2}",
        bytes_per_cell * cells as f64 / tp / 1e9
    );
    println!(
        "poisson_solver_bytes_per_cell {:.1}",
        poisson.memory_bytes() as f64 / cells as f64
    );
    drop(poisson);

    // Full time step with all physics on (UCM mucus, convection, interface split).
    let mut sim = Simulation::new(params).unwrap();
    let g = sim.model().grid().clone();
    let mut v = VectorField::zeros(&g);
    // A divergence-free shear flow with y-z structure so every term works.
    v.y.fill_with(|i, _, k| {
        1e-5 * g.x_centre(i) / g.depth() * (1.0 + 0.1 * (k as f64 * 0.2).sin())
    });
    sim.model_mut().set_velocity(&v);
    let dt = 1e-4;
    sim.step(dt).unwrap(); // warm-up, plans the Crank-Nicolson operators
    let mut times = Vec::new();
    for _ in 0..repeats {
        let t = Instant::now();
        sim.step(dt).unwrap();
        times.push(t.elapsed().as_secs_f64());
    }
    let fastest = times.iter().cloned().fold(f64::INFINITY, f64::min);
    println!("step_s {:.4}", median(times));
    println!("step_min_s {fastest:.4}");
    println!(
        "state_bytes_per_cell {:.1}",
        sim.memory_bytes() as f64 / cells as f64
    );
    if let Some(rss) = peak_rss_bytes() {
        println!("peak_rss_bytes_per_cell {:.1}", rss as f64 / cells as f64);
    }
}
