//! The ASL fluid FMU through its `FmuModel` methods, on its one-cilium packaging: an upright
//! cilium turning about its base.
//!
//! - `flux_y` against the momentum balance of the periodic layer (closed form below) with the
//!   node forces of an independent method, the regularized Stokeslets with wall images on the
//!   same periodic patch (`metachron-stokeslet`);
//! - the state (postcard, as the FMI state functions use it) and a clone restore the outputs
//!   bit for bit, and repeat the outputs of the next inputs;
//! - a base outside the patch is an error naming the variable.

use asl_fmu::AslFmu;
use metachron_fmi::{FmuModel, Logger, ModelError, Resources};
use metachron_stokeslet::{CiliumLoads, Periodicity, StokesletConfig, StokesletFluid};

const NODES: u32 = 21;
const L: f64 = 7e-6;
const MU: f64 = 1e-3;
const DEPTH: f64 = 14e-6;
const PATCH: f64 = 8e-6;

fn model() -> (AslFmu, u32) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let resources = Resources::new(Some(root.join("resources/single")));
    let config = AslFmu::load_config(&resources).unwrap();
    // Without the two snapshot parameters (String, Integer), which come last.
    let variables = AslFmu::variables(&config).len() as u32 - 2;
    let mut m = AslFmu::instantiate(&config, &Logger::silent()).unwrap();
    m.exit_initialization(&Logger::silent()).unwrap();
    (m, variables)
}

/// Value reference of `cilium[1].field[j,a]` (1-based), fields r, v, Frest, R, F.
fn vr(field: u32, j: u32, a: u32) -> u32 {
    let n = 3 * NODES;
    let offset = [0, n, 2 * n, 3 * n, 6 * n][field as usize];
    offset + 3 * (j - 1) + (a - 1)
}

/// The upright cilium in the middle of the patch, turning towards +y at `omega` \[rad/s\].
fn upright(m: &mut AslFmu, omega: f64) {
    for j in 1..=NODES {
        let s = L * (j - 1) as f64 / (NODES - 1) as f64;
        for (a, value) in [(1, s), (2, PATCH / 2.0), (3, PATCH / 2.0)] {
            m.set_real(vr(0, j, a), value).unwrap();
        }
        m.set_real(vr(1, j, 2), omega * s).unwrap();
    }
}

#[test]
fn flux_follows_the_momentum_balance_and_the_state_restores_bit_for_bit() {
    let (mut m, variables) = model();
    let omega = 1e-4 / L;
    upright(&mut m, omega);
    let t0 = std::time::Instant::now();
    m.prepare_outputs().unwrap();
    let first_solve = t0.elapsed().as_secs_f64();
    let flux_vr = variables - 4;
    let flux = m.get_real(flux_vr);
    let schwarz = m.get_real(variables - 1);
    // Averaged over the periodic patch, steady Stokes along y reads mu u'' = -f(x), with
    // u(0) = 0 (no-slip) and u'(D) = 0 (stress-free top): u(x) = (1/mu) int f(s) min(x, s) ds,
    // and the flux through a plane y = const is Q = L_z int u dx
    // = (1 / (mu L_y)) sum_n g_n (x_n D - x_n^2 / 2) for forces g_n on the liquid at heights
    // x_n. The liquid gets -F.
    let positions: Vec<[f64; 3]> = (1..=NODES)
        .map(|j| std::array::from_fn(|a| m.get_real(vr(0, j, a as u32 + 1))))
        .collect();
    let velocities: Vec<[f64; 3]> = (1..=NODES)
        .map(|j| std::array::from_fn(|a| m.get_real(vr(1, j, a as u32 + 1))))
        .collect();
    let balance = |force_y: &dyn Fn(usize) -> f64| -> f64 {
        positions
            .iter()
            .enumerate()
            .map(|(n, x)| -force_y(n) * (x[0] * DEPTH - x[0] * x[0] / 2.0) / (MU * PATCH))
            .sum()
    };
    let mut config = StokesletConfig::airway();
    config.periodic = Some(Periodicity {
        y: Some(PATCH),
        z: Some(PATCH),
        cutoff: 10.0 * PATCH,
    });
    let mut loads = vec![CiliumLoads::zeros(NODES as usize)];
    StokesletFluid::new(config)
        .unwrap()
        .evaluate(std::slice::from_ref(&positions), &[velocities], &mut loads)
        .unwrap();
    let independent = balance(&|n| loads[0].force[n][1]);
    let own = balance(&|n| m.get_real(vr(4, n as u32 + 1, 2)));
    let error = (flux - independent).abs() / independent.abs();
    println!(
        "flux_y {flux:e} m3/s; momentum balance with the Stokeslet forces {independent:e} m3/s \
         (relative difference {error:.3e}), with the FMU's own node forces {own:e} m3/s \
         ({:.3e}: the coarse cilium grid's force error); {schwarz} Schwarz iterations, \
         {first_solve:.1} s",
        (flux - own).abs() / own.abs()
    );
    assert!(flux > 0.0, "the stroke pushes liquid along +y");
    assert!(
        error < 0.05,
        "flux_y against the momentum balance: {error:e}"
    );

    // The state: outputs restored bit for bit, through postcard and through a clone.
    let outputs =
        |m: &AslFmu| -> Vec<u64> { (0..variables).map(|v| m.get_real(v).to_bits()).collect() };
    let before = outputs(&m);
    let t_state = std::time::Instant::now();
    let bytes = postcard::to_allocvec(&m).unwrap();
    let serialize = t_state.elapsed().as_secs_f64();
    let cloned = m.clone();
    // Move on to another instant (the warm start changes), then come back.
    upright(&mut m, 0.9 * omega);
    let t1 = std::time::Instant::now();
    m.prepare_outputs().unwrap();
    println!(
        "next instant (omega x 0.9) from the warm start: {} Schwarz iterations, {:.1} s",
        m.get_real(variables - 1),
        t1.elapsed().as_secs_f64()
    );
    let next = outputs(&m);
    // A restored state has the outputs of its instant, and gives the same outputs at the next
    // inputs (the warm start is part of the state).
    let restored: AslFmu = postcard::from_bytes(&bytes).unwrap();
    for (what, mut state) in [("serialized", restored), ("cloned", cloned)] {
        state.prepare_outputs().unwrap();
        assert_eq!(before, outputs(&state), "outputs of the {what} state");
        upright(&mut state, 0.9 * omega);
        let t_next = std::time::Instant::now();
        state.prepare_outputs().unwrap();
        println!(
            "the {what} state at the next inputs (solvers built again): {:.1} s",
            t_next.elapsed().as_secs_f64()
        );
        assert_eq!(next, outputs(&state), "the {what} state at the next inputs");
    }
    let t_restore = std::time::Instant::now();
    let _: AslFmu = postcard::from_bytes(&bytes).unwrap();
    println!(
        "state: {} bytes serialized in {:.1} us, deserialized in {:.1} us",
        bytes.len(),
        serialize * 1e6,
        t_restore.elapsed().as_secs_f64() * 1e6
    );
}

#[test]
fn a_base_outside_the_patch_is_an_error_naming_the_variable() {
    let (mut m, _) = model();
    m.set_real(vr(0, 1, 2), 9e-6).unwrap();
    match m.prepare_outputs() {
        Err(ModelError::InvalidValue {
            variable, expected, ..
        }) => {
            println!("{variable}: {expected}");
            assert_eq!(variable, "cilium[1].r[1,:]");
            assert!(expected.contains("patch"));
        }
        other => panic!("expected an invalid value, got {other:?}"),
    }
}

/// The fuzzer's case (seed 1592651789): a node thrown to 1e300 m made the grid generator
/// panic ("least-squares stencil spans 3D", `fmi2Fatal` through the C boundary); now the
/// node is refused by name before any grid is built, and so is one above the liquid.
#[test]
fn a_node_far_from_its_cilium_is_an_error_naming_the_variable() {
    for (value, axis) in [(1e300, 1), (-1e300, 1), (f64::MAX, 2), (3e-5, 1)] {
        let (mut m, _) = model();
        m.set_real(vr(0, 10, axis), value).unwrap();
        match m.prepare_outputs() {
            Err(ModelError::InvalidValue {
                variable, expected, ..
            }) => {
                assert_eq!(variable, "cilium[1].r[10,:]", "{value:e}");
                assert!(expected.contains("1.5 cilium lengths"), "{expected}");
            }
            other => panic!("{value:e}: expected an invalid value, got {other:?}"),
        }
    }
}
