//! Scenario files with mistakes: each error names the file, the key, the variable and what
//! was expected.

mod common;

use std::path::Path;

use metachron::{Scenario, Simulation};

fn parse(text: &str) -> String {
    Scenario::from_toml(text, Path::new("bad.toml"), Path::new("/"))
        .expect_err("the scenario must be refused")
        .to_string()
}

fn resolve(text: &str) -> String {
    let scenario =
        Scenario::from_toml(text, Path::new("bad.toml"), Path::new("/")).expect("parses");
    Simulation::new(scenario)
        .expect_err("the scenario must be refused")
        .to_string()
}

#[test]
fn unknown_key_is_refused() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "").replace("stop_time", "stpo_time");
    let message = parse(&text);
    assert!(message.starts_with("bad.toml: "), "{message}");
    assert!(message.contains("unknown field `stpo_time`"), "{message}");
    assert!(
        message.contains("stop_time"),
        "expected keys listed: {message}"
    );
}

#[test]
fn wrong_type_is_refused() {
    let text =
        common::pair_scenario("jacobi", 0.01, 1.0, "").replace("step = 0.01", "step = \"fast\"");
    let message = parse(&text);
    assert!(message.starts_with("bad.toml: "), "{message}");
    assert!(message.contains("step"), "{message}");
    assert!(message.contains("expected f64"), "{message}");
}

#[test]
fn unknown_algorithm_lists_the_choices() {
    let message = parse(&common::pair_scenario("gauss-seidle", 0.01, 1.0, ""));
    assert!(
        message.contains("unknown variant `gauss-seidle`"),
        "{message}"
    );
    assert!(message.contains("`gauss-seidel`"), "{message}");
}

#[test]
fn bad_values_name_the_key() {
    let message = parse(&common::pair_scenario("jacobi", -0.01, 1.0, ""));
    assert_eq!(
        message,
        "bad.toml: key `step`: expected a positive communication step [s], found -0.01"
    );
    let message = parse(&common::pair_scenario(
        "jacobi",
        0.01,
        1.0,
        "order = [\"damper\", \"oscillator\"]",
    ));
    // Each algorithm's table has only its own keys (serde, deny_unknown_fields).
    assert!(
        message.starts_with("bad.toml: TOML parse error at line 6, column 1"),
        "{message}"
    );
    assert!(
        message.contains("unknown field `order`, expected `on_discard` or `min_step`"),
        "{message}"
    );
    let message = parse(&common::pair_scenario(
        "gauss-seidel",
        0.01,
        1.0,
        "order = [\"osc\", \"damper\"]",
    ));
    assert_eq!(
        message,
        "bad.toml: key `coupling.order[0]`: no FMU instance named `osc`; did you mean `oscillator`? (instances: oscillator, damper)"
    );
}

#[test]
fn missing_fmu_file_is_named() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "").replace("Damper.fmu", "Dampr.fmu");
    let message = parse(&text);
    assert!(
        message.starts_with("bad.toml: key `fmu[1].path`: FMU file not found: "),
        "{message}"
    );
    assert!(message.contains("Dampr.fmu"), "{message}");
    assert!(message.contains("cargo xtask fmu"), "{message}");
}

#[test]
fn unknown_parameter_lists_close_matches() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "").replace("k = 4.0", "kk = 4.0");
    let message = resolve(&text);
    assert!(
        message.starts_with(
            "bad.toml: key `fmu[0].parameters.kk`: instance `oscillator` (Oscillator) has no parameter or input named `kk`; did you mean `k`?"
        ),
        "{message}"
    );
    assert!(
        message.contains("x0") && message.contains("F"),
        "candidates listed: {message}"
    );
}

#[test]
fn unknown_connection_variable_is_named() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "")
        + "\n[[connection]]\nfrom = \"damper.Force\"\nto = \"oscillator.F\"\n";
    let message = resolve(&text);
    assert!(
        message.starts_with(
            "bad.toml: key `connection[0].from`: instance `damper` (Damper) has no output named `Force`"
        ),
        "{message}"
    );
    assert!(message.contains("(outputs: F, E)"), "{message}");

    let text = common::pair_scenario("jacobi", 0.01, 1.0, "")
        + "\n[[connection]]\nfrom = \"oscillator.x\"\nto = \"oscillator.v\"\n";
    let message = resolve(&text);
    assert!(
        message.starts_with("bad.toml: key `connection[0].to`: instance `oscillator` (Oscillator) has no input named `v`"),
        "an output is not an input: {message}"
    );
}

#[test]
fn parameter_of_wrong_type_is_refused() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "").replace("c = 0.5", "c = \"soft\"");
    let message = resolve(&text);
    assert_eq!(
        message,
        "bad.toml: key `fmu[1].parameters.c`: expected a number (Real) for `damper.c`, found string `\"soft\"`"
    );
}

#[test]
fn unknown_output_variable_is_named() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "")
        + "\n[output]\nvariables = [\"oscillator.y\"]\n";
    let message = resolve(&text);
    assert!(
        message.starts_with("bad.toml: key `output.variables[0]`: instance `oscillator` (Oscillator) has no variable named `y`"),
        "{message}"
    );
}

#[test]
fn example_and_embedded_scenarios_parse() {
    common::fmu("Oscillator");
    let root = common::repo_root();
    for name in [
        "oscillator-damper",
        "cilia-beat",
        "cilia-row8",
        "axoneme-beat",
        "cilia-release-iqn-ils",
    ] {
        let file = root.join(format!("examples/scenarios/{name}.toml"));
        Scenario::from_file(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    }
    Scenario::default_scenario(&root).expect("embedded default scenario");
}

#[test]
fn unknown_nested_key_is_refused() {
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "").replacen(
        "parameters = {",
        "paramters = {",
        1,
    );
    let message = parse(&text);
    assert!(message.contains("unknown field `paramters`"), "{message}");
    assert!(
        message.contains("`parameters`"),
        "expected keys listed: {message}"
    );
    let text = common::pair_scenario("jacobi", 0.01, 1.0, "tolerance = 1e-6");
    let message = parse(&text);
    assert!(message.contains("unknown field `tolerance`"), "{message}");
}

#[test]
fn coupling_keys_belong_to_their_algorithm() {
    let message = parse(&common::pair_scenario(
        "aitken",
        0.01,
        1.0,
        "max_columns = 20",
    ));
    assert!(message.contains("unknown field `max_columns`"), "{message}");
    assert!(message.contains("`initial_relaxation`"), "{message}");
    let message = parse(&common::pair_scenario(
        "iqn-ils",
        0.01,
        1.0,
        "reused_windows = -1",
    ));
    assert!(
        message.contains("line 6") && message.contains("integer `-1`, expected usize"),
        "{message}"
    );
    let message = parse(&common::pair_scenario(
        "iqn-ils",
        0.01,
        1.0,
        "tolerance = 0.0",
    ));
    assert_eq!(
        message,
        "bad.toml: key `coupling.tolerance`: expected a positive number, found 0"
    );
    let message = parse(
        &common::pair_scenario("jacobi", 0.01, 1.0, "").replace("algorithm = \"jacobi\"", ""),
    );
    assert!(message.contains("missing field `algorithm`"), "{message}");
}

#[test]
fn unknown_scaling_quantity_lists_the_coupled_ones() {
    let message = resolve(&common::pair_scenario(
        "iqn-ils",
        0.01,
        1.0,
        "scaling = { Fr = 1.0 }",
    ));
    assert_eq!(
        message,
        "bad.toml: key `coupling.scaling.Fr`: expected the name of a coupled quantity; did you mean `F`? (quantities: F, v), found `Fr`"
    );
}

/// A row of 8 filaments on a one-cilium fluid: auto_connect would wire cilium 1 and leave
/// cilia 2 to 8 without a fluid. The scenario is refused, naming both FMUs' cilia.
#[test]
fn structure_and_fluid_with_other_cilia_are_refused() {
    let scenario = |structure: &str, fluid: &str| {
        format!(
            "stop_time = 0.001\nstep = 0.0005\n\n[coupling]\nalgorithm = \"gauss-seidel\"\n\n\
             [[fmu]]\nname = \"row\"\npath = \"{}\"\n\n[[fmu]]\nname = \"fluid\"\npath = \"{}\"\n",
            common::fmu(structure).display(),
            common::fmu(fluid).display()
        )
    };
    let message = resolve(&scenario("FilamentRow8", "Rft"));
    assert_eq!(
        message,
        "bad.toml: key `fmu[1].path`: expected an FMU with the cilia of `row` (FilamentRow8) with \
         8 cilia of 21 nodes, since auto_connect wires the cilia interface by name and would \
         leave the rest unconnected (use the packaging for that many cilia and nodes, or \
         [[connection]]s for the part you mean), found `fluid` (Rft) with 1 cilium of 21 nodes"
    );
    // The matching packagings resolve.
    let text = scenario("FilamentRow8", "RftRow8");
    let scenario =
        Scenario::from_toml(&text, Path::new("ok.toml"), Path::new("/")).expect("parses");
    Simulation::new(scenario).expect("FilamentRow8 with RftRow8 resolves");
}
