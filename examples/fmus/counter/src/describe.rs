//! Prints the Counter model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<counter_fmu::Counter>();
}
