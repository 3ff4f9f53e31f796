//! The checked-in `modelDescription/Counter.xml` equals the generator's output.
#[test]
fn checked_in_model_description_is_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    metachron_fmi::check_checked_in::<counter_fmu::Counter>(
        &root.join("resources"),
        &root.join("../../../modelDescription/Counter.xml"),
    )
    .unwrap();
}
