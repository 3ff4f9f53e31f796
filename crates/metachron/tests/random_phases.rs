//! `random_phases = { seed = N }` of an `[[fmu]]` entry: every `cilium[i].phi` parameter not
//! given explicitly starts at `random_phase(seed, i)`, uniform in [0, 2π).

use std::path::Path;

use metachron::Scenario;
use metachron::scenario::{StartValue, random_phase};
use metachron::slave::{Causality, SlaveDescription, VariableInfo, VariableType};

fn description(cilia: usize) -> SlaveDescription {
    let mut variables = Vec::new();
    for i in 1..=cilia {
        for name in [format!("cilium[{i}].phi"), format!("cilium[{i}].base[2]")] {
            variables.push(VariableInfo {
                value_reference: variables.len() as u32,
                name,
                causality: Causality::Parameter,
                variable_type: VariableType::Real,
                start: Some("0".into()),
                unit: Some("rad".into()),
            });
        }
    }
    SlaveDescription {
        model_name: "Row".into(),
        variables,
        ..Default::default()
    }
}

fn phases(parameters: &str, cilia: usize) -> Result<Vec<(String, f64)>, String> {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("row.fmu"), b"").unwrap();
    let text = format!(
        "stop_time = 1.0\nstep = 0.1\n[[fmu]]\nname = \"cilia\"\npath = \"row.fmu\"\n{parameters}\n"
    );
    let scenario =
        Scenario::from_toml(&text, Path::new("s.toml"), dir.path()).map_err(|e| e.to_string())?;
    let d = description(cilia);
    let plan = scenario.resolve(&[&d]).map_err(|e| e.to_string())?;
    Ok(plan
        .start_values
        .iter()
        .map(|(r, v)| {
            let StartValue::Real(x) = v else {
                panic!("a Real start value")
            };
            (d.variables[r.variable].name.clone(), *x)
        })
        .collect())
}

#[test]
fn seeded_phases_per_cilium() {
    let p = phases("random_phases = { seed = 7 }", 64).unwrap();
    assert_eq!(p.len(), 64, "one phase per cilium, no other parameter");
    for (name, x) in &p {
        let i: u64 = name["cilium[".len()..name.len() - "].phi".len()]
            .parse()
            .unwrap();
        assert_eq!(*x, random_phase(7, i));
        assert!((0.0..std::f64::consts::TAU).contains(x));
    }
    // the same seed gives the same phases, whatever the number of cilia; another seed others
    let few = phases("random_phases = { seed = 7 }", 8).unwrap();
    assert_eq!(few[..], p[..8]);
    let other = phases("random_phases = { seed = 8 }", 8).unwrap();
    assert!(few.iter().zip(&other).all(|(a, b)| a.1 != b.1));
    // uniform: the Kuramoto order parameter of 4096 phases is about 1/sqrt(4096)
    let n = 4096;
    let (c, s) = (1..=n).fold((0.0, 0.0), |(c, s), i| {
        let x = random_phase(11, i);
        (c + x.cos(), s + x.sin())
    });
    let r = (c * c + s * s).sqrt() / n as f64;
    assert!(r < 3.0 / (n as f64).sqrt(), "order parameter {r}");
    // an explicit phase wins
    let mixed = phases(
        "parameters = { \"cilium[2].phi\" = 0.5 }\nrandom_phases = { seed = 7 }",
        3,
    )
    .unwrap();
    assert_eq!(mixed.len(), 3);
    assert!(mixed.contains(&("cilium[2].phi".into(), 0.5)));
    assert!(mixed.contains(&("cilium[3].phi".into(), random_phase(7, 3))));
}

#[test]
fn random_phases_need_phase_parameters_and_a_seed() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("row.fmu"), b"").unwrap();
    let text = "stop_time = 1.0\nstep = 0.1\n[[fmu]]\nname = \"cilia\"\npath = \"row.fmu\"\nrandom_phases = { seed = 7 }\n";
    let scenario = Scenario::from_toml(text, Path::new("s.toml"), dir.path()).unwrap();
    let error = scenario
        .resolve(&[&SlaveDescription::default()])
        .unwrap_err()
        .to_string();
    assert!(error.contains("fmu[0].random_phases"), "{error}");
    assert!(error.contains("cilium[i].phi"), "{error}");
    let error = phases("random_phases = { sede = 7 }", 2).unwrap_err();
    assert!(error.contains("unknown field `sede`"), "{error}");
}
