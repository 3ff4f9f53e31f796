//! Swapping the fluid: `RftPython.fmu`, a resistive-force fluid FMU written in Python and
//! packaged by another tool (pythonfmu, `examples/pythonfmu/rft_fluid.py`), replaces `Rft.fmu`
//! in the beat scenario `examples/scenarios/cilia-beat.toml` by changing one line (the fluid's
//! FMU path) and gives the same beat within 1e-6 relative, through the metachron master.
//!
//! Needs `target/fmu-python/RftPython.fmu`, built by the test command `tests/run.sh` with
//! `pythonfmu build -f examples/pythonfmu/rft_fluid.py fmu/rft/resources/single/config.toml
//! -d target/fmu-python`, and `METACHRON_PYTHON` (a Python 3.11 built with a shared libpython,
//! as pyenv's and Debian's are).
//!
//! **Why libpython is preloaded.** The binary that pythonfmu 0.7.0 ships
//! (`binaries/linux64/RftPython.so`, its prebuilt `libpythonfmu-export.so`) calls the Python C
//! API (`Py_Initialize`, `_Py_NoneStruct`, 45 symbols in all) but has no `NEEDED` entry for
//! libpython: it expects a host process that already exports them, which a Python host such
//! as fmpy does. In a host without Python, like the metachron master, `dlopen` fails with
//! `undefined symbol: _Py_NoneStruct` (fmi-rs reports "dlopen failed"). Loading libpython into
//! the process first is enough: this test runs itself again with `LD_PRELOAD` set to the
//! libpython of `METACHRON_PYTHON`, and `metachron run` works the same way:
//! `LD_PRELOAD=/path/to/libpython3.11.so metachron run ...`.

use std::path::{Path, PathBuf};
use std::process::Command;

use metachron::Scenario;
use metachron_cilia_tests::{fmu, max_relative_difference, python, repo_root, run};

const TEST: &str = "python_fluid_fmu_swapped_in_by_one_line_gives_the_same_beat";
/// Set in the re-run child, whose process has libpython preloaded.
const CHILD: &str = "METACHRON_CILIA_LIBPYTHON_PRELOADED";

/// The shared libpython of `python`.
fn libpython(python: &Path) -> PathBuf {
    let output = Command::new(python)
        .args([
            "-c",
            "import sysconfig as s; print(s.get_config_var('LIBDIR') + '/' + s.get_config_var('LDLIBRARY'))",
        ])
        .output()
        .expect("python runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let lib = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    assert!(
        lib.extension().is_some_and(|e| e == "so") && lib.is_file(),
        "METACHRON_PYTHON={} has no shared libpython ({}): the pythonfmu FMU needs one in the \
         host process; use a Python built with --enable-shared",
        python.display(),
        lib.display()
    );
    lib
}

#[test]
fn python_fluid_fmu_swapped_in_by_one_line_gives_the_same_beat() {
    if std::env::var_os(CHILD).is_none() {
        let lib = libpython(&python(&[]));
        let output = Command::new(std::env::current_exe().expect("test binary"))
            .args(["--exact", TEST, "--nocapture", "--test-threads", "1"])
            .env("LD_PRELOAD", &lib)
            .env(CHILD, "1")
            .output()
            .expect("the test binary runs again");
        let stdout = String::from_utf8_lossy(&output.stdout);
        println!("re-run with LD_PRELOAD={}:\n{stdout}", lib.display());
        assert!(
            output.status.success() && stdout.contains("1 passed"),
            "the re-run with LD_PRELOAD={} failed:\n{stdout}\n{}",
            lib.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        return;
    }
    let root = repo_root();
    let python_fmu = root.join("target/fmu-python/RftPython.fmu");
    assert!(
        python_fmu.is_file(),
        "{} is missing: build it with `pythonfmu build -f examples/pythonfmu/rft_fluid.py \
         fmu/rft/resources/single/config.toml -d target/fmu-python` in {} (pythonfmu is pinned \
         in tests/fmpy/requirements.txt; tests/run.sh builds it)",
        python_fmu.display(),
        root.display()
    );
    fmu("Filament");
    fmu("Rft");
    let dir = root.join("examples/scenarios");
    let file = dir.join("cilia-beat.toml");
    let text = std::fs::read_to_string(&file).expect("cilia-beat.toml");
    let ours = "path = \"../../target/fmu/Rft.fmu\"";
    let theirs = "path = \"../../target/fmu-python/RftPython.fmu\"";
    let swapped = text.replace(ours, theirs);
    let changed: Vec<(&str, &str)> = text
        .lines()
        .zip(swapped.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(changed, [(ours, theirs)], "exactly one line changes");
    let scenario = |text: &str, name: &str| {
        Scenario::from_toml(text, Path::new(name), &dir).expect("scenario")
    };
    let rust = run(scenario(&text, "cilia-beat.toml")).completed();
    let python = run(scenario(&swapped, "cilia-beat-python.toml")).completed();
    assert_eq!(rust.columns, python.columns, "the same variables");
    let beat: Vec<String> = rust
        .columns
        .iter()
        .filter(|c| c.starts_with("cilia."))
        .cloned()
        .collect();
    assert_eq!(beat.len(), 2 * 63 + 2);
    let worst_beat = max_relative_difference(&rust, &python, &beat);
    let worst_all = max_relative_difference(&rust, &python, &rust.columns);
    println!(
        "RftPython.fmu vs Rft.fmu through the master: largest relative difference {worst_beat:e} \
         in the beat (r, v, phase, power), {worst_all:e} over all {} columns",
        rust.columns.len()
    );
    assert!(worst_beat <= 1e-6, "beat differs by {worst_beat:e}");
    assert!(worst_all <= 1e-6, "outputs differ by {worst_all:e}");
}
