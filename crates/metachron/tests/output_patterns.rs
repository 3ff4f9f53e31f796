//! `[output] variables` patterns (`"cilia.cilium[*].r[*,1]"`, docs/scenario.md): their
//! expansion against the row of 8 cilia (FilamentRow8, RftRow8), its column order (cilium by
//! cilium, as the explicit lists of the wave scenarios), names given twice, and the errors.

mod common;

use std::path::Path;

use metachron::{RunOptions, Scenario, Simulation, run_to_dir};

/// The row of 8 cilia in resistive-force fluid for `steps` steps, recording `variables`
/// (a TOML list's items) every step.
fn row8(variables: &str, steps: u32) -> String {
    format!(
        r#"
stop_time = {stop:?}
step = 3.5714285714285714e-4

[coupling]
algorithm = "gauss-seidel"
order = ["cilia", "fluid"]

[[fmu]]
name = "cilia"
path = "{cilia}"

[[fmu]]
name = "fluid"
path = "{fluid}"

[output]
variables = [{variables}]
"#,
        stop = f64::from(steps) * 3.5714285714285714e-4,
        cilia = common::fmu("FilamentRow8").display(),
        fluid = common::fmu("RftRow8").display(),
    )
}

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml(text, Path::new("row8.toml"), Path::new("/")).expect("parses")
}

/// The `results.csv` columns after `time`.
fn columns(variables: &str) -> Vec<String> {
    Simulation::new(scenario(&row8(variables, 1)))
        .expect("resolves")
        .columns()
}

fn refused(variables: &str) -> String {
    Simulation::new(scenario(&row8(variables, 1)))
        .expect_err("the scenario must be refused")
        .to_string()
}

/// The patterns of the wave scenarios (wave64-rft.toml and the others).
const WAVE: &str = r#""fluid.flux_y",
  "cilia.cilium[*].phase", "cilia.cilium[*].power", "cilia.cilium[*].r[1,3]",
  "cilia.cilium[*].r[*,1]", "cilia.cilium[*].r[*,2]""#;

/// What the wave scenarios listed name by name before patterns, for 8 cilia of 21 nodes.
fn wave_explicit() -> Vec<String> {
    let mut names = vec!["fluid.flux_y".to_owned()];
    for i in 1..=8 {
        names.push(format!("cilia.cilium[{i}].phase"));
        names.push(format!("cilia.cilium[{i}].power"));
        names.push(format!("cilia.cilium[{i}].r[1,3]"));
        for j in 1..=21 {
            names.push(format!("cilia.cilium[{i}].r[{j},1]"));
            names.push(format!("cilia.cilium[{i}].r[{j},2]"));
        }
    }
    names
}

fn quoted(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    quoted.join(", ")
}

#[test]
fn patterns_expand_cilium_by_cilium_as_the_explicit_list() {
    let explicit = wave_explicit();
    assert_eq!(explicit.len(), 1 + 8 * 45);
    assert_eq!(columns(WAVE), explicit);
    assert_eq!(columns(&quoted(&explicit)), explicit);
}

#[test]
fn a_pattern_alone_gives_its_indices_in_order() {
    // `r[*,*]`: node by node, each node's components (indices left to right); a literal
    // index fixes that index.
    let all = columns(r#""cilia.cilium[2].r[*,*]""#);
    let expected: Vec<String> = (1..=21)
        .flat_map(|j| (1..=3).map(move |k| format!("cilia.cilium[2].r[{j},{k}]")))
        .collect();
    assert_eq!(all, expected);
    let z = columns(r#""cilia.cilium[*].r[21,3]""#);
    let expected: Vec<String> = (1..=8)
        .map(|i| format!("cilia.cilium[{i}].r[21,3]"))
        .collect();
    assert_eq!(z, expected);
    // Patterns apart (an explicit name between them) do not interleave.
    let apart = columns(r#""cilia.cilium[*].phase", "fluid.flux_y", "cilia.cilium[*].power""#);
    let mut expected: Vec<String> = (1..=8)
        .map(|i| format!("cilia.cilium[{i}].phase"))
        .collect();
    expected.push("fluid.flux_y".to_owned());
    expected.extend((1..=8).map(|i| format!("cilia.cilium[{i}].power")));
    assert_eq!(apart, expected);
}

#[test]
fn a_variable_named_twice_is_recorded_once_at_its_first_place() {
    let cols = columns(
        r#""cilia.cilium[3].phase", "cilia.cilium[*].phase", "cilia.cilium[1].phase", "cilia.cilium[3].phase""#,
    );
    let expected: Vec<String> = [3, 1, 2, 4, 5, 6, 7, 8]
        .iter()
        .map(|i| format!("cilia.cilium[{i}].phase"))
        .collect();
    assert_eq!(cols, expected);
    // Two overlapping patterns in one run: each variable once.
    let cols = columns(r#""cilia.cilium[1].r[*,1]", "cilia.cilium[1].r[*,*]""#);
    let expected: Vec<String> = (1..=21)
        .flat_map(|j| (1..=3).map(move |k| format!("cilia.cilium[1].r[{j},{k}]")))
        .collect();
    assert_eq!(cols, expected);
}

#[test]
fn a_pattern_matching_nothing_names_file_key_pattern_and_forms() {
    let message = refused(r#""fluid.flux_y", "cilia.cilium[*].phse""#);
    assert!(
        message.starts_with(
            "row8.toml: key `output.variables[1]`: instance `cilia` (FilamentRow8) has no variable (but Strings) matching `cilium[*].phse`, `*` standing for one index; did you mean `cilium[*].phase`"
        ),
        "{message}"
    );
    assert!(
        message.contains("cilium[*].r[*,*]") && message.contains("cilium[*].phi"),
        "the name forms are listed: {message}"
    );
    // Indices out of range, an index too many, a pattern on the wrong instance.
    for (variables, key, pattern) in [
        (
            r#""cilia.cilium[*].r[*,4]""#,
            "output.variables[0]",
            "cilium[*].r[*,4]",
        ),
        (
            r#""cilia.cilium[9].r[*,1]""#,
            "output.variables[0]",
            "cilium[9].r[*,1]",
        ),
        (
            r#""cilia.cilium[*].phase[*]""#,
            "output.variables[0]",
            "cilium[*].phase[*]",
        ),
        (
            r#""cilia.cilium[*].phase", "fluid.cilium[*].phase""#,
            "output.variables[1]",
            "cilium[*].phase",
        ),
    ] {
        let message = refused(variables);
        assert!(
            message.starts_with(&format!("row8.toml: key `{key}`: instance `")),
            "{message}"
        );
        assert!(
            message.contains(&format!("matching `{pattern}`")),
            "{message}"
        );
    }
}

#[test]
fn a_star_that_is_not_a_whole_index_is_refused_when_read() {
    for bad in [
        "cilia.cilium[1*].phase",
        "cilia.cilium[*1].phase",
        "cilia.cilium*.phase",
        "cilia.cilium[*].r[**,1]",
        "cilia.*",
    ] {
        let text = row8(&format!("\"fluid.flux_y\", {bad:?}"), 1);
        let message = Scenario::from_toml(&text, Path::new("row8.toml"), Path::new("/"))
            .expect_err("refused")
            .to_string();
        assert_eq!(
            message,
            format!(
                "row8.toml: key `output.variables[1]`: expected a name whose `*`s are whole indices inside `[...]`, e.g. `cilia.cilium[*].r[*,1]`, found {bad:?}"
            )
        );
    }
}

#[test]
fn a_run_with_patterns_writes_the_results_of_the_explicit_list() {
    let dir = tempfile::tempdir().unwrap();
    let run = |variables: &str, name: &str| {
        let out = dir.path().join(name);
        run_to_dir(scenario(&row8(variables, 6)), &out, &RunOptions::default()).expect("runs");
        std::fs::read(out.join("results.csv")).unwrap()
    };
    let patterns = run(WAVE, "patterns");
    let explicit = run(&quoted(&wave_explicit()), "explicit");
    assert_eq!(patterns, explicit, "results.csv byte for byte");
    let text = String::from_utf8(patterns).unwrap();
    assert_eq!(text.lines().count(), 1 + 7, "the header and 7 rows");
    assert!(
        text.starts_with("time,fluid.flux_y,cilia.cilium[1].phase,cilia.cilium[1].power,\"cilia.cilium[1].r[1,3]\",\"cilia.cilium[1].r[1,1]\","),
        "{}",
        &text[..200]
    );
}
