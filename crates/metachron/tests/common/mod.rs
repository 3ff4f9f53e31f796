//! Shared helpers of the integration tests: where the FMUs are, running scenarios, reading
//! results.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// `target/fmu/<name>.fmu` (or `$METACHRON_FMU_DIR/<name>.fmu`); fails with instructions when
/// it is missing.
pub fn fmu(name: &str) -> PathBuf {
    let dir = std::env::var_os("METACHRON_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("target/fmu"));
    let path = dir.join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the test FMUs first with `cargo xtask fmu` in {} (or point METACHRON_FMU_DIR at a folder holding {name}.fmu)",
        path.display(),
        repo_root().display()
    );
    path
}

/// A scenario text for the oscillator-damper pair with absolute FMU paths.
pub fn pair_scenario(algorithm: &str, step: f64, stop: f64, extra: &str) -> String {
    format!(
        r#"
start_time = 0.0
stop_time = {stop:?}
step = {step:?}

[coupling]
algorithm = "{algorithm}"
{extra}

[[fmu]]
name = "oscillator"
path = "{osc}"
parameters = {{ m = 1.0, k = 4.0, x0 = 1.0, v0 = 0.0 }}

[[fmu]]
name = "damper"
path = "{damper}"
parameters = {{ c = 0.5 }}
"#,
        osc = fmu("Oscillator").display(),
        damper = fmu("Damper").display(),
    )
}

/// Reads a results CSV: header and rows.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).expect("results.csv");
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    (header, rows)
}

/// Closed form of m x'' + c x' + k x = 0 with m = 1, k = 4, c = 0.5, x(0) = 1, v(0) = 0:
/// (x, v) at t.
pub fn exact(t: f64) -> (f64, f64) {
    let (m, k, c, x0, v0) = (1.0_f64, 4.0_f64, 0.5_f64, 1.0_f64, 0.0_f64);
    let a = c / (2.0 * m);
    let w = (k / m - a * a).sqrt();
    let b = (v0 + a * x0) / w;
    let e = (-a * t).exp();
    let (s, co) = (w * t).sin_cos();
    let x = e * (x0 * co + b * s);
    let v = e * (-a * (x0 * co + b * s) + (-x0 * w * s + b * w * co));
    (x, v)
}
