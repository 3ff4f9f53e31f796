//! Configuration files and bad input: the TOML blocks of docs/interface.md are the presets,
//! typos are rejected, and every bad input is a named error that leaves the state unchanged.

use metachron_filament::{
    Filament, FilamentConfig, FilamentError, FilamentState, NodeLoads, ResistiveForceTheory,
    RftConfig,
};

fn toml_blocks() -> Vec<String> {
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/interface.md"
    ))
    .expect("docs/interface.md");
    doc.split("```toml")
        .skip(1)
        .map(|b| b.split("```").next().unwrap().to_string())
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-7 * a.abs().max(b.abs())
}

#[test]
fn interface_doc_toml_blocks_are_the_presets() {
    let blocks = toml_blocks();
    assert_eq!(blocks.len(), 2);
    let s: FilamentConfig = toml::from_str(&blocks[0]).unwrap();
    let p = FilamentConfig::airway();
    assert_eq!(s.filament, p.filament);
    assert_eq!(s.integration, p.integration);
    assert_eq!(s.active.frequency, p.active.frequency);
    assert!(
        close(s.active.wavenumber, p.active.wavenumber),
        "{}",
        s.active.wavenumber
    );
    for (a, b) in s
        .active
        .amplitude
        .iter()
        .chain(&s.active.mean)
        .zip(p.active.amplitude.iter().chain(&p.active.mean))
    {
        assert!(close(*a, *b), "{a} vs {b}");
    }
    let f: RftConfig = toml::from_str(&blocks[1]).unwrap();
    assert_eq!(f, RftConfig::airway());
    // Round trip through TOML.
    let text = toml::to_string(&p).unwrap();
    assert_eq!(toml::from_str::<FilamentConfig>(&text).unwrap(), p);
}

#[test]
fn unknown_or_missing_keys_are_errors() {
    let blocks = toml_blocks();
    let typo = blocks[0].replace("density", "densty");
    let err = toml::from_str::<FilamentConfig>(&typo)
        .unwrap_err()
        .to_string();
    assert!(err.contains("densty"), "{err}");
    let missing = blocks[1].replace("shear_rate = 0.0", "");
    assert!(toml::from_str::<RftConfig>(&missing).is_err());
}

#[test]
fn invalid_parameters_name_the_field() {
    let mut c = FilamentConfig::airway();
    c.filament.bending_rigidity = -1.0;
    assert!(matches!(
        Filament::new(c).unwrap_err(),
        FilamentError::InvalidParameter {
            name: "filament.bending_rigidity",
            ..
        }
    ));
    let mut c = FilamentConfig::airway();
    c.active.amplitude = vec![1.0];
    assert!(matches!(
        Filament::new(c).unwrap_err(),
        FilamentError::InvalidParameter {
            name: "active.amplitude",
            ..
        }
    ));
    let mut f = RftConfig::airway();
    f.viscosity = f64::NAN;
    assert!(matches!(
        ResistiveForceTheory::new(f).unwrap_err(),
        FilamentError::InvalidParameter {
            name: "fluid.viscosity",
            ..
        }
    ));
}

#[test]
fn bad_step_input_is_a_named_error_and_leaves_the_state_unchanged() {
    let filament = Filament::new(FilamentConfig::airway()).unwrap();
    let mut state = FilamentState::new(&filament, [0.0, 1e-6, 0.0], 0.0, 0.0).unwrap();
    let before = state.clone();
    let force = vec![[0.0; 3]; filament.nodes()];
    let ok = NodeLoads {
        force: &force,
        resistance: None,
    };
    assert!(matches!(
        filament.step(&mut state, 0.0, &ok),
        Err(FilamentError::InvalidStep { .. })
    ));
    let short = vec![[0.0; 3]; 3];
    assert!(matches!(
        filament.step(
            &mut state,
            1e-4,
            &NodeLoads {
                force: &short,
                resistance: None
            }
        ),
        Err(FilamentError::WrongLength {
            quantity: "force",
            expected: 21,
            got: 3
        })
    ));
    let mut nan = force.clone();
    nan[7][1] = f64::NAN;
    assert!(matches!(
        filament.step(
            &mut state,
            1e-4,
            &NodeLoads {
                force: &nan,
                resistance: None
            }
        ),
        Err(FilamentError::NonFiniteInput {
            node: 7,
            quantity: "force",
            ..
        })
    ));
    // A huge force: the tip would move faster than max_node_speed.
    let mut huge = force.clone();
    huge[20][1] = 1.0;
    let err = filament.step(
        &mut state,
        1e-6,
        &NodeLoads {
            force: &huge,
            resistance: None,
        },
    );
    assert!(
        matches!(
            err,
            Err(FilamentError::BlowUp { .. } | FilamentError::NewtonDidNotConverge { .. })
        ),
        "{err:?}"
    );
    assert_eq!(state, before);
    assert!(FilamentState::new(&filament, [1e-7, 0.0, 0.0], 0.0, 0.0).is_err());
}

#[test]
fn saved_state_continues_bit_identically() {
    let filament = Filament::new(FilamentConfig::airway()).unwrap();
    let fluid = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let mut state = FilamentState::new(&filament, [0.0; 3], 0.3, 0.0).unwrap();
    let mut loads = metachron_filament::FluidLoads::zeros(filament.nodes());
    fluid
        .evaluate(0.0, state.positions(), state.velocities(), &mut loads)
        .unwrap();
    let dt = 1.0 / 14.0 / 200.0;
    let advance =
        |state: &mut FilamentState, loads: &mut metachron_filament::FluidLoads, n: usize| {
            for _ in 0..n {
                let l = NodeLoads {
                    force: &loads.force_at_rest,
                    resistance: Some(&loads.resistance),
                };
                filament.step(state, dt, &l).unwrap();
                fluid
                    .evaluate(state.time(), state.positions(), state.velocities(), loads)
                    .unwrap();
            }
        };
    advance(&mut state, &mut loads, 37);
    let saved = toml::to_string(&state).unwrap();
    let saved_loads = loads.clone();
    advance(&mut state, &mut loads, 25);
    let mut restored: FilamentState = toml::from_str(&saved).unwrap();
    let mut restored_loads = saved_loads;
    advance(&mut restored, &mut restored_loads, 25);
    assert_eq!(restored, state);
    assert_eq!(restored_loads, loads);
}
