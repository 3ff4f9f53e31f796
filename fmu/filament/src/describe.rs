//! Prints the filament FMU's model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<filament_fmu::FilamentFmu>();
}
