//! FMI 2.0 Co-Simulation export for metachron models.
//!
//! A model implements the safe [`FmuModel`] trait: a variable table, value access by value
//! reference, `do_step`, and (because the model type is `Clone + Serialize`) state
//! save/restore. One macro, [`export_fmu!`], expands it into the 34 C functions of the FMI 2.0
//! common and co-simulation API. Everything the standard asks of the C boundary lives here,
//! once:
//!
//! - the calling-sequence state machine ([`instance`]): an illegal call returns `fmi2Error`
//!   with a logged message;
//! - pointer and length checks, `catch_unwind` around every entry point ([`ffi`]);
//! - logging through the environment's callback with the categories declared in the model
//!   description ([`log`]);
//! - the model description itself, generated from the variable table ([`description`]), so
//!   that the XML, the GUID and the binary can never disagree.
//!
//! Model crates never write `unsafe`; all of it is in [`ffi`].

pub mod description;
pub mod ffi;
pub mod instance;
pub mod log;
pub mod model;
pub mod types;
pub mod units;
pub mod variable;

pub use description::{ModelDescription, model_description};
pub use log::{LogCategory, Logger};
pub use model::{FmuModel, ModelError, ModelInfo, Resources, StepResult};
pub use variable::{Causality, Initial, Start, Variability, Variable, VariableType};

/// Generates the model description of `M` for the configuration in a resources directory
/// (what the packager writes into the FMU, and what the checked-in copies must equal).
pub fn describe<M: FmuModel>(
    resources: Option<&std::path::Path>,
) -> Result<ModelDescription, String> {
    let config = M::load_config(&Resources::new(resources.map(std::path::Path::to_path_buf)))
        .map_err(|e| e.to_string())?;
    model_description::<M>(&config)
}

/// The `main` of an FMU crate's `describe` binary: prints the model description for the
/// resources directory given as the only argument (used by `cargo xtask fmu`).
pub fn describe_main<M: FmuModel>() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let resources = args.first().map(std::path::PathBuf::from);
    match describe::<M>(resources.as_deref()) {
        Ok(description) => print!("{}", description.xml),
        Err(message) => {
            eprintln!("error: {message}");
            std::process::exit(1);
        }
    }
}

/// Compares the generated model description of `M` for a resources directory with its
/// checked-in copy. With `METACHRON_BLESS=1` in the environment the copy is rewritten instead
/// (after an intended change of the variable table).
pub fn check_checked_in<M: FmuModel>(
    resources: &std::path::Path,
    checked_in: &std::path::Path,
) -> Result<(), String> {
    let generated = describe::<M>(Some(resources))?.xml;
    if std::env::var_os("METACHRON_BLESS").is_some_and(|v| v == "1") {
        return std::fs::write(checked_in, &generated)
            .map_err(|e| format!("cannot write {}: {e}", checked_in.display()));
    }
    let current = std::fs::read_to_string(checked_in)
        .map_err(|e| format!("cannot read {}: {e}", checked_in.display()))?;
    if current == generated {
        Ok(())
    } else {
        let line = current
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or(
                current.lines().count().min(generated.lines().count()),
                |i| i,
            )
            + 1;
        Err(format!(
            "{} differs from the generated model description (first difference at line {line}); \
             if the change of the variable table is intended, regenerate it with \
             METACHRON_BLESS=1 cargo test",
            checked_in.display()
        ))
    }
}
