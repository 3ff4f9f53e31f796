//! Checkpoint and restart: a run killed with SIGKILL and resumed gives the results of an
//! uninterrupted run byte for byte; a checkpoint of another scenario or FMU build, or a
//! damaged one, is refused with what differs.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use metachron::checkpoint::{self, Checkpoint};
use metachron::output::CsvRecorder;
use metachron::{RunOptions, Scenario, Simulation, resume_dir};

fn metachron() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_metachron"));
    c.current_dir(common::repo_root());
    c
}

/// The paper's explicit splitting made stable by IQN-ILS (examples/scenarios/
/// cilia-release-iqn-ils.toml) over 4000 steps of 1e-5 s: strong coupling, so the resumed
/// run needs the algorithm's state (IQN-ILS columns of the last 10 steps, automatic scales)
/// as well as the FMU states to continue bit for bit.
fn iqn_scenario(dir: &Path) -> PathBuf {
    let text = format!(
        r#"
name = "checkpoint-iqn-ils"
stop_time = 4e-2
step = 1e-5

[coupling]
algorithm = "iqn-ils"
tolerance = 1e-8
reused_windows = 10
filter = "qr2"
filter_limit = 1e-2

[[fmu]]
name = "cilia"
path = "{cilia}"
parameters = {{ "cilium[1].theta0" = 0.02 }}

[[fmu]]
name = "fluid"
path = "{fluid}"
parameters = {{ implicit_interface = false }}

[output]
every = 10
"#,
        cilia = common::fmu("FilamentPassive").display(),
        fluid = common::fmu("Rft").display(),
    );
    let path = dir.join("iqn.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn run(scenario: &Path, out: &Path, extra: &[&str]) {
    let output = metachron()
        .arg("run")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .args(extra)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn a_run_killed_with_sigkill_resumes_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = iqn_scenario(dir.path());
    let reference = dir.path().join("reference");
    run(&scenario, &reference, &[]);
    assert!(
        !reference.join(checkpoint::FILE).exists(),
        "no checkpoint without --checkpoint-every"
    );

    // Checkpoints every 1000 steps (100 rows, more than the 64 KiB row buffer): rows after
    // the checkpoint reach the file before the kill, and the resumed run must drop them.
    let out = dir.path().join("killed");
    let mut child = metachron()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--checkpoint-every", "1000"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let checkpoint_file = out.join(checkpoint::FILE);
    let csv = out.join("results.csv");
    let started = Instant::now();
    let written = loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut stderr = String::new();
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut stderr)
                .ok();
            panic!(
                "the run ended ({status}) before it could be killed after a checkpoint; lengthen the scenario. {stderr}"
            );
        }
        // The rename makes the checkpoint appear complete or not at all.
        if let Ok(c) = Checkpoint::read(&checkpoint_file)
            && std::fs::metadata(&csv).map(|m| m.len()).unwrap_or(0) > c.results_bytes
        {
            break c;
        }
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no checkpoint"
        );
        std::thread::sleep(Duration::from_millis(2));
    };
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(!status.success(), "killed, not finished: {status}");
    let at_kill = Checkpoint::read(&checkpoint_file).unwrap();
    assert!(at_kill.point >= written.point && at_kill.point < 4000);
    assert!(at_kill.point.is_multiple_of(1000) && at_kill.point > 0);
    let killed_len = std::fs::metadata(&csv).unwrap().len();
    assert!(
        killed_len > at_kill.results_bytes || at_kill.point > written.point,
        "rows after the checkpoint are on disk ({killed_len} bytes, checkpoint at {})",
        at_kill.results_bytes
    );
    assert!(!out.join("summary.json").exists());

    // What a kill during the writing of a checkpoint leaves; the resume removes it.
    let partial = out.join(".checkpoint-interrupted.tmp");
    std::fs::write(&partial, b"half a checkpoint").unwrap();
    let output = metachron()
        .arg("resume")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let expected = std::fs::read(reference.join("results.csv")).unwrap();
    let resumed = std::fs::read(&csv).unwrap();
    assert_eq!(
        expected.iter().filter(|&&b| b == b'\n').count(),
        401 + 1,
        "header and 401 rows"
    );
    assert!(
        resumed == expected,
        "results.csv after resume differs from the uninterrupted run ({} vs {} bytes)",
        resumed.len(),
        expected.len()
    );
    let summary = |d: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap()
    };
    let (a, b) = (summary(&reference), summary(&out));
    for key in ["completed", "steps", "rejected_steps", "iterations", "rows"] {
        assert_eq!(a[key], b[key], "summary.json `{key}`");
    }
    assert!(
        !checkpoint_file.exists(),
        "the checkpoint is removed when the run completes"
    );
    assert!(!partial.exists(), "the partial checkpoint is removed");
}

/// A run of the oscillator-damper pair through the library, from copies of the FMUs in
/// `dir`, leaving its last checkpoint in `out` (`run_to_dir` removes it at the end).
fn checkpointed_pair(dir: &Path) -> (PathBuf, PathBuf) {
    for name in ["Oscillator", "Damper"] {
        std::fs::copy(common::fmu(name), dir.join(format!("{name}.fmu"))).unwrap();
    }
    let text = common::pair_scenario("aitken", 0.01, 2.0, "")
        .replace(
            &common::fmu("Oscillator").display().to_string(),
            "Oscillator.fmu",
        )
        .replace(&common::fmu("Damper").display().to_string(), "Damper.fmu");
    let scenario = dir.join("pair.toml");
    std::fs::write(&scenario, text).unwrap();
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let mut sim = Simulation::new(Scenario::from_file(&scenario).unwrap()).unwrap();
    let cp = sim
        .checkpointing(50, &out.join(checkpoint::FILE))
        .expect("every FMU can serialize its state");
    let mut recorder = CsvRecorder::create(&out.join("results.csv"), &sim.columns()).unwrap();
    let (summary, error) = sim.run_checkpointed(Some(&mut recorder), false, Some(&cp), None);
    assert!(error.is_none() && summary.completed, "{error:?}");
    let c = Checkpoint::read(&out.join(checkpoint::FILE)).unwrap();
    assert_eq!(c.point, 150, "the last checkpoint before the stop time");
    (scenario, out)
}

fn refusal(out: &Path) -> String {
    let options = RunOptions::default();
    match resume_dir(out, &options) {
        Ok(_) => panic!("resumed from a mismatching checkpoint"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_checkpoint_of_another_scenario_or_fmu_build_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (scenario, out) = checkpointed_pair(dir.path());

    // The scenario changed (one comment line).
    let original = std::fs::read_to_string(&scenario).unwrap();
    std::fs::write(&scenario, format!("{original}# edited\n")).unwrap();
    let message = refusal(&out);
    assert!(
        message.contains("the scenario changed since the run started")
            && message.contains("pair.toml")
            && message.contains("metachron run"),
        "{message}"
    );
    std::fs::write(&scenario, &original).unwrap();

    // Another build of the damper: same model description and GUID, one byte more in the
    // binary.
    let damper = dir.path().join("Damper.fmu");
    let original_fmu = std::fs::read(&damper).unwrap();
    rebuild_binary(&damper);
    let message = refusal(&out);
    assert!(
        message.contains("instance `damper`")
            && message.contains("another build of the same model")
            && message.contains("binary SHA-256"),
        "{message}"
    );
    std::fs::write(&damper, &original_fmu).unwrap();

    // A damaged checkpoint.
    let file = out.join(checkpoint::FILE);
    let good = std::fs::read(&file).unwrap();
    let mut bad = good.clone();
    let middle = bad.len() / 2;
    bad[middle] ^= 1;
    std::fs::write(&file, &bad).unwrap();
    let message = refusal(&out);
    assert!(message.contains("the file is damaged"), "{message}");
    std::fs::write(
        &file,
        b"not a checkpoint at all, but long enough to have a digest",
    )
    .unwrap();
    let message = refusal(&out);
    assert!(message.contains("not a metachron checkpoint"), "{message}");

    std::fs::write(&file, &good).unwrap();

    // results.csv shorter than when the checkpoint was written.
    let csv = out.join("results.csv");
    let rows = std::fs::read(&csv).unwrap();
    let c = Checkpoint::read(&file).unwrap();
    std::fs::write(&csv, &rows[..c.results_bytes as usize - 1]).unwrap();
    let message = refusal(&out);
    assert!(
        message.contains("results.csv") && message.contains("fewer than the"),
        "{message}"
    );
    std::fs::write(&csv, &rows).unwrap();

    // No checkpoint at all.
    let message = refusal(dir.path());
    assert!(
        message.contains("no checkpoint") && message.contains("--checkpoint-every"),
        "{message}"
    );

    // With everything as it was, the run resumes and completes, as an uninterrupted one
    // (Aitken's strong coupling).
    std::fs::write(&file, &good).unwrap();
    let summary = resume_dir(&out, &RunOptions::default()).expect("resumes");
    assert!(summary.completed);
    assert_eq!(summary.steps, 200);
    assert_eq!(summary.rows, 201);
    let reference = dir.path().join("reference");
    run(&scenario, &reference, &[]);
    assert!(
        std::fs::read(out.join("results.csv")).unwrap()
            == std::fs::read(reference.join("results.csv")).unwrap(),
        "the resumed pair differs from the uninterrupted one"
    );
}

/// Rewrites the FMU archive at `path` with one byte appended to its Linux binary.
fn rebuild_binary(path: &Path) {
    let bytes = std::fs::read(path).unwrap();
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let mut out = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let mut changed = false;
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut data = Vec::new();
        entry.read_to_end(&mut data).unwrap();
        if name.starts_with("binaries/") && !entry.is_dir() && !data.is_empty() {
            data.push(0);
            changed = true;
        }
        if entry.is_dir() {
            out.add_directory(name, zip::write::SimpleFileOptions::default())
                .unwrap();
        } else {
            out.start_file(name, zip::write::SimpleFileOptions::default())
                .unwrap();
            out.write_all(&data).unwrap();
        }
    }
    out.finish().unwrap();
    assert!(changed, "the archive has a binary");
}
