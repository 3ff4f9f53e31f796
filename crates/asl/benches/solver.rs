//! Criterion benchmarks at the paper's background grid (140 x 448 x 112 cells, Section 5):
//! one Poisson solve and one full time step (UCM mucus, convection, interface split).
//!
//! `RAYON_NUM_THREADS=2 cargo bench -p metachron-asl --bench solver`

use criterion::{Criterion, criterion_group, criterion_main};
use metachron_asl::{
    AslParameters, CartesianGrid, Center, Field, PoissonSolver, Simulation, TopBoundary,
    VectorField,
};
use std::hint::black_box;
use std::time::Duration;

fn paper() -> AslParameters {
    // The paper gives no air-shear values: 0.01 Pa amplitude, 4 s period here.
    AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.01, 0.0],
        period: 4.0,
    })
}

fn poisson(c: &mut Criterion) {
    let grid = CartesianGrid::new(&paper().grid).unwrap();
    let mut solver = PoissonSolver::new(&grid);
    let mut rhs = Field::<Center>::from_fn(&grid, |i, j, k| {
        ((i * 7 + j * 13 + k * 3) % 17) as f64 - 8.0
    });
    let mean = rhs.data().iter().sum::<f64>() / rhs.data().len() as f64;
    rhs.data_mut().iter_mut().for_each(|x| *x -= mean);
    let mut phi = Field::zeros(&grid);
    let mut group = c.benchmark_group("paper_grid");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(5));
    group.bench_function("poisson_solve", |b| {
        b.iter(|| solver.solve(black_box(&rhs), &mut phi))
    });
    group.finish();
}

fn full_step(c: &mut Criterion) {
    let mut sim = Simulation::new(paper()).unwrap();
    let g = sim.model().grid().clone();
    let mut v = VectorField::zeros(&g);
    v.y.fill_with(|i, _, k| {
        1e-5 * g.x_centre(i) / g.depth() * (1.0 + 0.1 * (k as f64 * 0.2).sin())
    });
    sim.model_mut().set_velocity(&v);
    let mut group = c.benchmark_group("paper_grid");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(30));
    group.bench_function("full_step", |b| {
        b.iter(|| sim.step(black_box(1e-4)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, poisson, full_step);
criterion_main!(benches);
