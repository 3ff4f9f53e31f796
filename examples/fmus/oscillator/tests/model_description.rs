//! The checked-in `modelDescription/Oscillator.xml` equals the generator's output.
#[test]
fn checked_in_model_description_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    metachron_fmi::check_checked_in::<oscillator_fmu::Oscillator>(
        &root.join("resources"),
        &root.join("../../../modelDescription/Oscillator.xml"),
    )
    .unwrap();
}
