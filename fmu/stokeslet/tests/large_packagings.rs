//! The large packagings (rows of 64 and 256 along z, the 16 x 16 and 8 x 8 arrays) have no checked-in
//! model description (`large` in Cargo.toml: tens of MB). Their generated descriptions are
//! compared, line by line, with the one predicted from the checked-in row of 8 (reviewed and
//! blessed) and the lattice written out here: the straight start shape of cilium m stands on
//! `(0, (m / columns) spacing, (m mod columns) column_spacing)`.
#[path = "../../filament/tests/support/predicted.rs"]
mod predicted;

use predicted::{Target, assert_same, fluid_start, predict};
use std::path::Path;

/// `(directory, model identifier, count, columns, spacing, column_spacing)` of each large
/// packaging, from its config's comments (not read from the file under test).
const LARGE: [(&str, &str, usize, usize, f64, f64); 4] = [
    ("row64", "StokesletRow64", 64, 64, 2.0e-6, 2.0e-6),
    ("row256", "StokesletRow256", 256, 256, 2.0e-6, 2.0e-6),
    (
        "array16x16",
        "StokesletArray16x16",
        256,
        16,
        10.0e-6,
        2.0e-6,
    ),
    ("array8x8", "StokesletArray8x8", 64, 8, 10.0e-6, 2.0e-6),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn row8() -> String {
    std::fs::read_to_string(root().join("../../modelDescription/StokesletRow8.xml")).unwrap()
}

fn generated(dir: &str) -> String {
    metachron_fmi::describe::<stokeslet_fmu::StokesletFmu>(Some(
        &root().join("resources").join(dir),
    ))
    .unwrap()
    .xml
}

/// The predictor reproduces the row of 8 from its first cilium (bases 2 um apart along y),
/// so a difference below is the large packaging's, not the predictor's.
#[test]
fn the_prediction_of_the_row_of_8_is_its_checked_in_description() {
    let start = |k: usize, rest: &str| fluid_start(k, rest, 1, 2.0e-6, 2.0e-6);
    let text = row8();
    let target = Target {
        count: 8,
        header: &[],
        start: &start,
    };
    assert_same("StokesletRow8", &text, &predict(&text, &target));
}

#[test]
fn large_packagings_are_the_row_of_8_extended() {
    let text = row8();
    for (dir, id, count, columns, spacing, column_spacing) in LARGE {
        let start = |k: usize, rest: &str| fluid_start(k, rest, columns, spacing, column_spacing);
        let row_of = format!("on {count} ");
        let target = Target {
            count,
            header: &[("StokesletRow8", id), ("on 8 ", &row_of)],
            start: &start,
        };
        assert_same(id, &generated(dir), &predict(&text, &target));
    }
}

/// Every packaging Cargo.toml lists as `large` is one of those compared above.
#[test]
fn every_large_packaging_is_compared() {
    let compared: Vec<&str> = LARGE.iter().map(|l| l.0).collect();
    predicted::assert_large_listed(root(), &compared);
}
