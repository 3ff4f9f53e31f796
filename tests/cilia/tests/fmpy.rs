//! The independent check: fmpy's FMU2Slave couples the same FMUs of the cilia beat
//! (`examples/scenarios/cilia-beat.toml`: `Filament` + `Rft`, 5 cycles at 200 steps per cycle)
//! by Gauss-Seidel in the same order and on the same time grid (`examples/fmpy/couple.py`),
//! and must agree with `metachron` to a relative 1e-9 on every recorded output.
//!
//! Needs `METACHRON_PYTHON`: a Python with fmpy 0.3.32 (`tests/run.sh` sets it to its venv),
//! e.g. `python3 -m venv .venv && .venv/bin/pip install -r tests/fmpy/requirements.txt`,
//! then `METACHRON_PYTHON=$PWD/.venv/bin/python cargo test -p metachron-cilia-tests`.

use metachron::Scenario;
use metachron_cilia_tests::{
    couple_with_fmpy, fmu, max_relative_difference, python, repo_root, run,
};

#[test]
fn fmpy_gauss_seidel_agrees_with_metachron_to_1e_9() {
    let python = python(&["fmpy"]);
    fmu("Filament");
    fmu("Rft");
    let root = repo_root();
    let file = root.join("examples/scenarios/cilia-beat.toml");
    let ours = run(Scenario::from_file(&file).expect("scenario")).completed();
    let theirs = couple_with_fmpy(&python, &file, &ours);
    assert_eq!(
        theirs.rows.len(),
        5 * 50 + 1,
        "rows: 50 per cycle and t = 0"
    );
    let worst = max_relative_difference(&ours, &theirs, &ours.columns);
    println!(
        "fmpy vs metachron: {} rows x {} columns, largest relative difference {worst:e}",
        ours.rows.len(),
        ours.columns.len()
    );
    assert!(worst <= 1e-9, "largest relative difference {worst:e}");
}
