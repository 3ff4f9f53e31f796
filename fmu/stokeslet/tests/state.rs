//! The FMU model through its `FmuModel` methods: a state (the postcard form the FMI state
//! functions use) restores the outputs bit for bit, the two cilia of the row interact (unlike
//! RFT), and a collision is an error naming cilia and nodes.

use metachron_fmi::{FmuModel, Logger, ModelError, Resources};
use stokeslet_fmu::StokesletFmu;

fn model(dir: &str) -> (StokesletFmu, usize) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let resources = Resources::new(Some(root.join("resources").join(dir)));
    let config = StokesletFmu::load_config(&resources).unwrap();
    let variables = StokesletFmu::variables(&config).len();
    let mut m = StokesletFmu::instantiate(&config, &Logger::silent()).unwrap();
    m.exit_initialization(&Logger::silent()).unwrap();
    (m, variables)
}

/// Value reference of `cilium[i].field[j,a]` (1-based), fields r, v, Frest, R, F of 21 nodes.
fn vr(i: u32, field: u32, j: u32, a: u32) -> u32 {
    let block = 63 + 63 + 63 + 189 + 63;
    let offset = [0, 63, 126, 189, 378][field as usize];
    (i - 1) * block + offset + 3 * (j - 1) + (a - 1)
}

#[test]
fn state_round_trip_and_interaction() {
    let (mut m, _) = model("row8");
    // Cilium 1 sweeps along +y, the others rest.
    for j in 2..=21 {
        m.set_real(vr(1, 1, j, 2), 1e-4 * (j - 1) as f64 / 20.0)
            .unwrap();
    }
    m.prepare_outputs().unwrap();
    let outputs: Vec<u64> = (0..vr(9, 0, 1, 1) + 2)
        .map(|v| m.get_real(v).to_bits())
        .collect();
    let bytes = postcard::to_allocvec(&m).unwrap();
    let mut restored: StokesletFmu = postcard::from_bytes(&bytes).unwrap();
    restored.prepare_outputs().unwrap();
    let again: Vec<u64> = (0..vr(9, 0, 1, 1) + 2)
        .map(|v| restored.get_real(v).to_bits())
        .collect();
    assert_eq!(outputs, again, "outputs after restoring the state");
    // The neighbour at rest is dragged along +y; the tip of cilium 1 is resisted.
    let on_tip = m.get_real(vr(1, 4, 21, 2));
    let on_neighbour: f64 = (2..=21).map(|j| m.get_real(vr(2, 4, j, 2))).sum();
    println!("F_y on the tip of cilium 1 {on_tip:e} N, total F_y on cilium 2 {on_neighbour:e} N");
    assert!(on_tip < 0.0 && on_neighbour > 0.0);
    // flux_y follows the forces: the sweeping cilium pushes liquid along +y.
    assert!(m.get_real(vr(9, 0, 1, 1) + 1) > 0.0);
}

#[test]
fn collision_is_an_error_naming_the_cilia() {
    let (mut m, _) = model("row8");
    // Bend the tip of cilium 2 onto node 21 of cilium 3 (2 um further along y).
    m.set_real(vr(2, 0, 21, 2), 4e-6).unwrap();
    match m.prepare_outputs() {
        Err(ModelError::Solver { message, .. }) => {
            println!("{message}");
            assert!(
                message.contains("node 21 of cilium 2") && message.contains("node 21 of cilium 3")
            );
        }
        other => panic!("expected a solver error, got {other:?}"),
    }
}

/// The row of 64 (conjugate gradients with the coarse far field): a state restores the
/// outputs bit for bit, and the outputs do not depend on the number of threads (every sum of
/// the iteration runs in a fixed order).
#[test]
fn the_iterative_packaging_restores_and_is_independent_of_the_threads() {
    let outputs = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let (mut m, _) = model("row64");
            // Every cilium sweeps along +y with its own speed.
            for i in 1..=64 {
                for j in 2..=21 {
                    let speed = 1e-4 * (0.3 * i as f64).cos() * (j - 1) as f64 / 20.0;
                    m.set_real(vr(i, 1, j, 2), speed).unwrap();
                }
            }
            m.prepare_outputs().unwrap();
            let read = |m: &StokesletFmu| -> Vec<u64> {
                (0..vr(65, 0, 1, 1) + 2)
                    .map(|v| m.get_real(v).to_bits())
                    .collect()
            };
            let first = read(&m);
            let bytes = postcard::to_allocvec(&m).unwrap();
            let mut restored: StokesletFmu = postcard::from_bytes(&bytes).unwrap();
            restored.prepare_outputs().unwrap();
            assert_eq!(first, read(&restored), "outputs after restoring the state");
            first
        })
    };
    assert_eq!(outputs(1), outputs(2), "1 thread against 2");
}
