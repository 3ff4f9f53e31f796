//! Prints the ASL fluid FMU's model description for a resources directory (`cargo xtask fmu`).
fn main() {
    metachron_fmi::describe_main::<asl_fmu::AslFmu>();
}
