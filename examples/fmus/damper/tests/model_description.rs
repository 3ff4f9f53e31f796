//! The checked-in `modelDescription/Damper.xml` equals the generator's output.
#[test]
fn checked_in_model_description_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    metachron_fmi::check_checked_in::<damper_fmu::Damper>(
        &root.join("resources"),
        &root.join("../../../modelDescription/Damper.xml"),
    )
    .unwrap();
}
