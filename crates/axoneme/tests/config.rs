//! Configuration (serde, unknown keys rejected, omitted keys from the paper's set) and bad
//! input reported as error values.

use metachron_axoneme::{
    Axoneme, AxonemeConfig, AxonemeError, CentrelineLoad, DyneinForcing, NewtonParameters,
};
use nalgebra::Vector3;

#[test]
fn scenario_file_fills_omitted_fields_from_the_paper_and_rejects_typos() {
    let text = r#"
        elements_per_microtubule = 10
        [microtubule]
        bending_stiffness = 4.2e-24
        [links]
        nexin = 1e-3
    "#;
    let c: AxonemeConfig = toml::from_str(text).unwrap();
    let paper = AxonemeConfig::paper();
    assert_eq!(c.elements_per_microtubule, 10);
    assert_eq!(c.microtubule.bending_stiffness, 4.2e-24);
    assert_eq!(c.microtubule.density, paper.microtubule.density);
    assert_eq!(c.links.nexin, 1e-3);
    assert_eq!(c.links.membrane_link, paper.links.membrane_link);
    assert_eq!(c.geometry, paper.geometry);
    // round trip
    let back: AxonemeConfig = toml::from_str(&toml::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
    // a typo is an error, at top level and in a section
    assert!(toml::from_str::<AxonemeConfig>("element_per_microtubule = 10").is_err());
    assert!(toml::from_str::<AxonemeConfig>("[links]\nnexxin = 1e-3").is_err());
}

#[test]
fn bad_input_is_an_error_value() {
    let mut c = AxonemeConfig::paper();
    c.microtubule.bending_stiffness = -1.0;
    match Axoneme::new(&c) {
        Err(AxonemeError::InvalidParameter { name, .. }) => assert_eq!(name, "bending_stiffness"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
    let mut c = AxonemeConfig::paper();
    c.geometry.doublet_circle_diameter = 300e-9;
    assert!(matches!(
        Axoneme::new(&c),
        Err(AxonemeError::InvalidParameter {
            name: "doublet_circle_diameter",
            ..
        })
    ));
    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = 0;
    assert!(Axoneme::new(&c).is_err());

    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = 4;
    let mut ax = Axoneme::new(&c).unwrap();
    let mut d = DyneinForcing::off(3);
    assert!(matches!(
        ax.set_dynein(&d),
        Err(AxonemeError::LengthMismatch {
            expected: 5,
            actual: 3,
            ..
        })
    ));
    d = DyneinForcing::off(5);
    d.waves.pop();
    assert!(matches!(
        ax.set_dynein(&d),
        Err(AxonemeError::LengthMismatch { expected: 9, .. })
    ));
    d = DyneinForcing::off(5);
    d.waves[2].phase = f64::NAN;
    assert!(ax.set_dynein(&d).is_err());
    assert!(matches!(
        ax.set_centreline_loads(&[CentrelineLoad::zero(); 3]),
        Err(AxonemeError::LengthMismatch { .. })
    ));
    let mut loads = vec![CentrelineLoad::zero(); 5];
    loads[2].force = Vector3::new(f64::INFINITY, 0.0, 0.0);
    assert!(ax.set_centreline_loads(&loads).is_err());
    assert!(ax.beam_node(11, 0).is_none() && ax.membrane_node(5, 0).is_none());

    // Newton divergence names the load factor, iterations and residual
    let mut loads = vec![CentrelineLoad::zero(); 5];
    loads[4].force = Vector3::new(0.0, 1e-9, 0.0);
    ax.set_centreline_loads(&loads).unwrap();
    let newton = NewtonParameters {
        max_iterations: 1,
        ..NewtonParameters::default()
    };
    match ax.solve_static(0.0, 1, &newton) {
        Err(
            e @ AxonemeError::StaticDiverged {
                time,
                load_factor,
                iteration,
                residual,
            },
        ) => {
            println!("{e}");
            assert!(time == 0.0 && load_factor > 0.0 && load_factor <= 1.0);
            assert!(iteration == 1 && residual > 0.0);
            assert!(e.to_string().contains("lower the dynein amplitude"));
        }
        other => panic!("expected StaticDiverged, got {other:?}"),
    }
}
