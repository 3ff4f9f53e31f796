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
