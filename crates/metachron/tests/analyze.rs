//! `metachron analyze OUT`: the analysis of a run folder (docs/phase.md) from the command line.

use std::f64::consts::TAU;
use std::process::Command;

#[test]
fn analyze_writes_the_summary_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    // 4 cilia along y in a steady symplectic wave, 2 cycles at 14 Hz, 40 rows per cycle
    let (n, f) = (4, 14.0);
    let mut text = String::from("time");
    for i in 1..=n {
        for j in 1..=2 {
            text += &format!(",\"c.cilium[{i}].r[{j},1]\",\"c.cilium[{i}].r[{j},2]\"");
        }
        text += &format!(",c.cilium[{i}].phase");
    }
    text += "\n";
    for k in 0..=80 {
        let t = k as f64 / (40.0 * f);
        text += &format!("{t}");
        for i in 0..n {
            let y = i as f64 * 2e-6;
            let psi = TAU * f * t - 0.5 * i as f64;
            text += &format!(",0,{y},7e-6,{},{psi}", y + 1e-6 * psi.cos());
        }
        text += "\n";
    }
    std::fs::write(dir.path().join("results.csv"), text).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_metachron"))
        .arg("analyze")
        .arg(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(stderr.contains("analysis of 4 cilia"), "{stderr}");
    assert!(stderr.contains("Symplectic"), "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    let wave = &summary["analysis"]["wave"];
    assert_eq!(wave["direction"], "symplectic");
    let lambda = wave["wavelength_spacings"].as_f64().unwrap();
    assert!((lambda - TAU / 0.5).abs() < 1e-9, "{lambda}");
    for png in ["kymograph.png", "snapshot.png"] {
        assert!(dir.path().join(png).is_file(), "{png}");
    }
    // a folder without results names the file
    let empty = tempfile::tempdir().unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_metachron"))
        .arg("analyze")
        .arg(empty.path())
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("results.csv"));
}
