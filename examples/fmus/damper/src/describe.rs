//! Prints the Damper model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<damper_fmu::Damper>();
}
