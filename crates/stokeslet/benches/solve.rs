//! One evaluation of the Stokeslet fluid (mobility assembly, Cholesky, the local resistance
//! of either kind and the forces) for rows of 8 and 64 upright, bent cilia of 21 nodes, 2 um
//! apart along z; and by conjugate gradients (isolated-cilium R), exact for 8 and 64 and with
//! the coarse far field for 64 and 256:
//! `cargo bench -p metachron-stokeslet --bench solve`.

use criterion::{Criterion, criterion_group, criterion_main};
use metachron_stokeslet::{
    CiliumLoads, FarField, ResistanceEstimate, Solver, StokesletConfig, StokesletFluid, Vec3,
};

fn cilia(count: usize) -> (Vec<Vec<Vec3>>, Vec<Vec<Vec3>>) {
    let ds = 7e-6 / 20.0;
    let positions: Vec<Vec<Vec3>> = (0..count)
        .map(|i| {
            let mut p = vec![[0.0, 0.0, i as f64 * 2e-6]];
            for j in 1..21 {
                let theta = (0.6 + 0.3 * (i as f64).sin()) * (j as f64 - 0.5) / 20.0;
                let q = p[j - 1];
                p.push([q[0] + ds * theta.cos(), q[1] + ds * theta.sin(), q[2]]);
            }
            p
        })
        .collect();
    let velocities = positions
        .iter()
        .map(|p| p.iter().map(|x| [0.0, 1e-4 * x[0] / 7e-6, 0.0]).collect())
        .collect();
    (positions, velocities)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("stokeslet evaluation");
    group.sample_size(10);
    for (name, resistance) in [
        (
            "cilium-translation R",
            ResistanceEstimate::CiliumTranslation,
        ),
        ("own-slope R", ResistanceEstimate::OwnSlope),
    ] {
        for count in [8, 64] {
            let (positions, velocities) = cilia(count);
            let mut config = StokesletConfig::airway();
            config.resistance = resistance;
            let mut fluid = StokesletFluid::new(config).unwrap();
            let mut out = vec![CiliumLoads::zeros(21); count];
            group.bench_function(format!("{count} cilia x 21 nodes, {name}"), |b| {
                b.iter(|| fluid.evaluate(&positions, &velocities, &mut out).unwrap())
            });
        }
    }
    for (count, far_field) in [
        (8, None),
        (64, None),
        (
            64,
            Some(FarField {
                distance: 10e-6,
                group: 4,
            }),
        ),
        (
            256,
            Some(FarField {
                distance: 10e-6,
                group: 4,
            }),
        ),
    ] {
        let (positions, velocities) = cilia(count);
        let config = StokesletConfig {
            resistance: ResistanceEstimate::IsolatedCilium,
            solver: Solver::ConjugateGradients {
                tolerance: 1e-8,
                max_iterations: 200,
                far_field,
            },
            ..StokesletConfig::airway()
        };
        let mut fluid = StokesletFluid::new(config).unwrap();
        let mut out = vec![CiliumLoads::zeros(21); count];
        fluid.evaluate(&positions, &velocities, &mut out).unwrap();
        let far = match far_field {
            Some(f) => format!(
                "far field beyond {:.0} um in groups of {}",
                f.distance * 1e6,
                f.group
            ),
            None => "exact".to_string(),
        };
        println!(
            "{count} cilia, {far}: {} iterations to 1e-8",
            fluid.iterations()
        );
        group.bench_function(
            format!("{count} cilia x 21 nodes, conjugate gradients to 1e-8, {far}"),
            |b| b.iter(|| fluid.evaluate(&positions, &velocities, &mut out).unwrap()),
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
