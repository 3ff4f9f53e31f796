//! Prints the Oscillator model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<oscillator_fmu::Oscillator>();
}
