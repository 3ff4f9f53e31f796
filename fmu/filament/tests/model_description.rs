//! The checked-in model descriptions equal the generator's output for every packaging.
#[test]
fn checked_in_model_descriptions_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (dir, id) in [
        ("single", "Filament"),
        ("row8", "FilamentRow8"),
        ("passive", "FilamentPassive"),
    ] {
        metachron_fmi::check_checked_in::<filament_fmu::FilamentFmu>(
            &root.join("resources").join(dir),
            &root.join(format!("../../modelDescription/{id}.xml")),
        )
        .unwrap();
    }
}
