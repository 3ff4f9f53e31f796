//! Prints the axoneme FMU's model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<axoneme_fmu::AxonemeFmu>();
}
