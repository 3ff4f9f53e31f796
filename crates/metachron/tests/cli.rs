//! `metachron run` end to end: the example scenario, the embedded default, and a failing run.

mod common;

use std::path::Path;
use std::process::Command;

use metachron::Scenario;

fn metachron() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_metachron"));
    c.current_dir(common::repo_root());
    c
}

#[test]
fn run_writes_results_summary_and_ssp() {
    common::fmu("Oscillator");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("od");
    let status = metachron()
        .args(["run", "examples/scenarios/oscillator-damper.toml", "--out"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let (header, rows) = common::read_csv(&out.join("results.csv"));
    assert_eq!(header, ["time", "oscillator.x", "oscillator.v", "damper.F"]);
    assert_eq!(rows.len(), 10_001);
    assert_eq!(rows[0], [0.0, 1.0, 0.0, -0.0]);
    let last = &rows[10_000];
    assert_eq!(last[0], 10.0);
    let (x, _) = common::exact(10.0);
    assert!((last[1] - x).abs() < 4e-4, "x(10) = {} vs {x}", last[1]);

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["completed"], true);
    assert_eq!(summary["steps"], 10_000);
    assert_eq!(summary["rejected_steps"], 0);
    assert_eq!(summary["iterations"], 10_000);
    assert_eq!(summary["algorithm"], "gauss-seidel");
    assert_eq!(summary["instances"][0]["instance"], "oscillator");
    assert!(summary["master_seconds"].as_f64().unwrap() > 0.0);

    let ssp = zip::ZipArchive::new(std::fs::File::open(out.join("system.ssp")).unwrap()).unwrap();
    let mut names: Vec<String> = ssp.file_names().map(|n| n.unwrap().into_owned()).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd",
            "resources/Damper.fmu",
            "resources/Oscillator.fmu"
        ]
    );
}

#[test]
fn run_without_scenario_uses_the_embedded_default() {
    common::fmu("Filament");
    common::fmu("Rft");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("default");
    let output = metachron()
        .args(["run", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(
        summary.contains("\"scenario\": \"one-cilium-beat\""),
        "{summary}"
    );
    assert!(summary.contains("\"steps\": 2000"), "{summary}");
    // 10 beat cycles, every 4th of 2000 points plus the first: 501 rows and a header.
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 502);
    let phase_end: f64 = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (phase_end - 20.0 * std::f64::consts::PI).abs() < 1e-9,
        "{phase_end}"
    );
    let png = std::fs::read(out.join("beat.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    // The fluid's flux over time.
    let png = std::fs::read(out.join("flux.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

/// `{out}` in a String parameter stands for the output folder.
#[test]
fn out_in_a_string_parameter_is_the_output_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let text = format!(
        "stop_time = 1.0\nstep = 0.5\n[[fmu]]\nname = \"a\"\npath = \"{}\"\n\
         parameters = {{ folder = \"{{out}}/snapshots\", k = 1.0 }}\n",
        common::fmu("Oscillator").display()
    );
    let mut scenario = Scenario::from_toml(&text, Path::new("s.toml"), Path::new("/")).unwrap();
    scenario.set_output_folder(&out);
    assert_eq!(
        scenario.fmus[0].parameters["folder"].as_str(),
        Some(format!("{}/snapshots", out.display()).as_str())
    );
    assert_eq!(scenario.fmus[0].parameters["k"].as_float(), Some(1.0));
}

/// A damper of c = 5000 N.s/m lagged explicitly over steps of 1 ms (c h / m = 5) makes
/// Gauss-Seidel unstable: the values overflow within a second (the stiff-drag problem of
/// issue 3). The run stops naming time, instance and variable, and keeps the rows before.
/// Aitken-relaxed strong coupling runs the same scenario to the end.
#[test]
fn an_unstable_run_stops_keeping_rows_and_aitken_survives_it() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("stiff.toml");
    std::fs::write(
        &scenario,
        common::pair_scenario("gauss-seidel", 1e-3, 1.0, "").replace("c = 0.5", "c = 5000.0"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let output = metachron()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "{stderr}");
    assert!(stderr.contains("metachron: error: "), "{stderr}");
    assert!(
        stderr.contains("stiff.toml: t = "),
        "names the scenario and the time: {stderr}"
    );
    assert!(
        stderr.contains("is inf") || stderr.contains("is NaN") || stderr.contains("is -inf"),
        "{stderr}"
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"completed\": false"), "{summary}");
    let (_, rows) = common::read_csv(&out.join("results.csv"));
    assert!(
        rows.len() > 100 && rows.len() < 1000,
        "rows before the failure are kept: {}",
        rows.len()
    );

    std::fs::write(
        &scenario,
        common::pair_scenario("aitken", 1e-3, 1.0, "").replace("c = 0.5", "c = 5000.0"),
    )
    .unwrap();
    let output = metachron()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let (_, rows) = common::read_csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 1001);
    // Overdamped: x creeps towards 0 with time constant c / k = 1250 s.
    let x = rows[1000][1];
    assert!(x > 0.99 && x < 1.0, "x(1) = {x}");
}

#[test]
fn a_discarded_step_is_explained_by_what_the_fmu_logged() {
    // Issue 15's report: the paper's phase rule jumps the phase of an isolated Axoneme so far
    // in one step that the next step's Newton iteration diverges; the FMU says so, and the
    // user must see it next to the master's error.
    let axoneme = common::fmu("Axoneme");
    let rft = common::fmu("Rft");
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("discard.toml");
    std::fs::write(
        &scenario,
        format!(
            r#"name = "discard"
start_time = 0.0
stop_time = 0.01
step = 3.5714285714285714e-4

[coupling]
algorithm = "gauss-seidel"
order = ["cilia", "fluid"]

[[fmu]]
name = "cilia"
path = "{}"
parameters = {{ phase_adaptation = true, phase_rule = "paper", "cilium[1].phi" = 0.5 }}

[[fmu]]
name = "fluid"
path = "{}"
"#,
            axoneme.display(),
            rft.display()
        ),
    )
    .unwrap();
    let out = metachron()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("[cilia] step of") && stderr.contains("Newton diverged"),
        "{stderr}"
    );
    assert!(
        stderr.contains("coupling.on_discard = \"halve\""),
        "{stderr}"
    );
}
