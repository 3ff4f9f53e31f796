//! The checked-in model description equals the generator's output.
#[test]
fn checked_in_model_description_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    metachron_fmi::check_checked_in::<asl_fmu::AslFmu>(
        &root.join("resources/single"),
        &root.join("../../modelDescription/Asl.xml"),
    )
    .unwrap();
}

/// `snapshot_every` declares its minimum 1 in the model description: the model refuses
/// smaller values, and without `min` a host could not know it (the FMI call fuzzer,
/// `tests/fmi-fuzz`, found `fmi2SetInteger(snapshot_every = -8)` refused while the
/// description allowed it).
#[test]
fn snapshot_every_declares_its_minimum() {
    use asl_fmu::AslFmu;
    use metachron_fmi::{FmuModel, Resources, VariableType};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = AslFmu::load_config(&Resources::new(Some(root.join("resources/single")))).unwrap();
    let every = AslFmu::variables(&config)
        .into_iter()
        .find(|v| v.name == "snapshot_every")
        .expect("the parameter snapshot_every");
    assert!(
        matches!(every.kind, VariableType::Integer { min: Some(1), .. }),
        "{:?}",
        every.kind
    );
}
