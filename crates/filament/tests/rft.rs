//! Resistive-force theory: drag coefficients, the affine force law F = Frest - R v, and the
//! background shear, validated on a passive cilium bent by shear flow (cantilever under a
//! linearly increasing load, tip deflection 11 q0 L^4 / (120 EI)).

use metachron_filament::{
    CoupledRow, CouplingScheme, DragCoefficients, Filament, FilamentConfig, FilamentState,
    FluidLoads, ResistiveForceTheory, RftConfig,
};

fn rft(coefficients: DragCoefficients, shear_rate: f64) -> ResistiveForceTheory {
    ResistiveForceTheory::new(RftConfig {
        coefficients,
        shear_rate,
        ..RftConfig::airway()
    })
    .unwrap()
}

#[test]
fn drag_coefficients_follow_gray_hancock_and_lighthill() {
    let (mu, a, lambda) = (1e-3, 112.5e-9, 7e-6);
    let pi = std::f64::consts::PI;
    let gh = rft(DragCoefficients::GrayHancock { wavelength: lambda }, 0.0);
    let l = (2.0 * lambda / a).ln();
    assert!((gh.zeta_normal() - 4.0 * pi * mu / (l + 0.5)).abs() < 1e-15);
    assert!((gh.zeta_tangential() - 2.0 * pi * mu / (l - 0.5)).abs() < 1e-15);
    let li = rft(DragCoefficients::Lighthill { wavelength: lambda }, 0.0);
    let l = (2.0 * 0.09 * lambda / a).ln();
    assert!((li.zeta_normal() - 4.0 * pi * mu / (l + 0.5)).abs() < 1e-15);
    assert!((li.zeta_tangential() - 2.0 * pi * mu / l).abs() < 1e-15);
    // Documented airway values.
    assert!(
        (li.zeta_normal() - 4.31e-3).abs() < 1e-5,
        "{}",
        li.zeta_normal()
    );
    assert!(
        (li.zeta_tangential() - 2.60e-3).abs() < 1e-5,
        "{}",
        li.zeta_tangential()
    );
    // A slender body drags about twice as much sideways as lengthways.
    for m in [&gh, &li] {
        let ratio = m.zeta_normal() / m.zeta_tangential();
        assert!(ratio > 1.4 && ratio < 2.0, "ratio {ratio}");
    }
}

#[test]
fn force_is_affine_in_velocity_with_the_reported_resistance() {
    let m = rft(
        DragCoefficients::Given {
            tangential: 1.0,
            normal: 2.0,
        },
        3.0,
    );
    // A straight cilium along x (wall normal), 3 segments of 1 m: node shares 0.5, 1, 1, 0.5.
    let r: Vec<[f64; 3]> = (0..4).map(|i| [i as f64, 0.0, 0.0]).collect();
    let v: Vec<[f64; 3]> = (0..4).map(|i| [0.1 * i as f64, 0.2, -0.3]).collect();
    let mut out = FluidLoads::zeros(4);
    m.evaluate(0.0, &r, &v, &mut out).unwrap();
    for i in 0..4 {
        let share = if i == 0 || i == 3 { 0.5 } else { 1.0 };
        let u_y = 3.0 * r[i][0];
        // Tangential along x (zeta_t = 1), normal in y and z (zeta_n = 2).
        let want = [
            -share * v[i][0],
            -2.0 * share * (v[i][1] - u_y),
            -2.0 * share * v[i][2],
        ];
        for (a, want) in want.iter().enumerate() {
            assert!((out.force[i][a] - want).abs() < 1e-14, "node {i} comp {a}");
            let rv: f64 = (0..3).map(|b| out.resistance[i][a][b] * v[i][b]).sum();
            assert!((out.force[i][a] - (out.force_at_rest[i][a] - rv)).abs() < 1e-14);
        }
    }
    // Flux: the cilium pushes the fluid with -F at height x, Q = sum(-x F_y) / (pi mu).
    let q = m.flux_y(&r, &out.force);
    let want: f64 =
        (0..4).map(|i| -r[i][0] * out.force[i][1]).sum::<f64>() / (std::f64::consts::PI * 1e-3);
    assert!((q - want).abs() < 1e-12 * want.abs());
}

#[test]
fn bad_fluid_input_is_a_named_error() {
    let m = rft(DragCoefficients::Lighthill { wavelength: 7e-6 }, 0.0);
    let r = vec![[0.0; 3]; 3];
    let v = vec![[0.0; 3]; 3];
    let mut out = FluidLoads::zeros(3);
    // Coincident nodes: no tangent.
    assert!(m.evaluate(0.0, &r, &v, &mut out).is_err());
    let r: Vec<[f64; 3]> = (0..3).map(|i| [i as f64, 0.0, 0.0]).collect();
    let mut bad = v.clone();
    bad[2][0] = f64::INFINITY;
    assert!(matches!(
        m.evaluate(1.5, &r, &bad, &mut out),
        Err(metachron_filament::FilamentError::NonFiniteInput {
            node: 2,
            quantity: "velocities",
            ..
        })
    ));
    assert!(matches!(
        m.evaluate(0.0, &r, &v[..2], &mut out),
        Err(metachron_filament::FilamentError::WrongLength {
            quantity: "velocities",
            ..
        })
    ));
}

#[test]
fn passive_cilium_in_shear_flow_deflects_as_a_cantilever_under_triangular_load() {
    let mut cfg = FilamentConfig::airway();
    cfg.active.amplitude = vec![0.0, 0.0];
    cfg.active.mean = vec![0.0, 0.0];
    let (l, ei) = (cfg.filament.length, cfg.filament.bending_rigidity);
    let filament = Filament::new(cfg).unwrap();
    let probe = rft(DragCoefficients::Lighthill { wavelength: l }, 0.0);
    // Shear for a tip deflection of 1e-4 L: load q(x) = zeta_n * shear * x, q0 = zeta_n shear L.
    let shear = 1e-4 * 120.0 * ei / (11.0 * probe.zeta_normal() * l.powi(4));
    let fluid = rft(DragCoefficients::Lighthill { wavelength: l }, shear);
    let q0 = fluid.zeta_normal() * shear * l;
    let exact = 11.0 * q0 * l.powi(4) / (120.0 * ei);
    let state = FilamentState::new(&filament, [0.0; 3], 0.0, 0.0).unwrap();
    let mut row = CoupledRow::from_states(
        filament,
        fluid,
        CouplingScheme::ImplicitResistance,
        vec![state],
    )
    .unwrap();
    // Steady state: steps of the first relaxation time (42 ms), 60 of them.
    for _ in 0..60 {
        row.step(0.042).unwrap();
    }
    let tip = row.cilia()[0].state.positions()[20][1];
    let err = (tip - exact).abs() / exact;
    println!(
        "shear {shear:.3e} 1/s: tip {tip:.6e} m, exact {exact:.6e} m, relative error {err:.3e}"
    );
    assert!(err < 0.01, "relative error {err}");
}
