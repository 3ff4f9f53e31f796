//! The large packagings (rows of 64 and 256 along z, the 16 x 16 and 8 x 8 arrays) have no checked-in
//! model description (`large` in Cargo.toml: 7 to 27 MB). Their generated descriptions are
//! compared, line by line, with the one predicted from the checked-in row of 8 (reviewed and
//! blessed) and the lattice of their `[row]` keys written out here: the bases
//! `(0, (m / columns) spacing, (m mod columns) column_spacing)`.
#[path = "support/predicted.rs"]
mod predicted;

use predicted::{Target, assert_same, predict};
use std::path::Path;

const PHASE_LAG_ROW8: f64 = std::f64::consts::FRAC_PI_4;

/// `(count, columns, spacing, column_spacing)` of each large packaging, from its config's
/// comments (not read from the file under test).
const LARGE: [(&str, &str, usize, usize, f64, f64); 4] = [
    ("row64", "FilamentRow64", 64, 64, 2.0e-6, 2.0e-6),
    ("row256", "FilamentRow256", 256, 256, 2.0e-6, 2.0e-6),
    ("array16x16", "FilamentArray16x16", 256, 16, 10.0e-6, 2.0e-6),
    ("array8x8", "FilamentArray8x8", 64, 8, 10.0e-6, 2.0e-6),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn row8() -> String {
    std::fs::read_to_string(root().join("../../modelDescription/FilamentRow8.xml")).unwrap()
}

fn generated(dir: &str) -> String {
    metachron_fmi::describe::<filament_fmu::FilamentFmu>(Some(&root().join("resources").join(dir)))
        .unwrap()
        .xml
}

/// The predictor reproduces the row of 8 from its first cilium (bases 2 um apart along y,
/// phases pi/4 apart), so a difference below is the large packaging's, not the predictor's.
#[test]
fn the_prediction_of_the_row_of_8_is_its_checked_in_description() {
    let start = |k: usize, rest: &str| match rest {
        "base[2]" => Some(k as f64 * 2.0e-6),
        "phi" => Some(k as f64 * PHASE_LAG_ROW8),
        _ => None,
    };
    let text = row8();
    let target = Target {
        count: 8,
        header: &[],
        start: &start,
    };
    assert_same("FilamentRow8", &text, &predict(&text, &target));
}

#[test]
fn large_packagings_are_the_row_of_8_extended() {
    let text = row8();
    for (dir, id, count, columns, spacing, column_spacing) in LARGE {
        let start = |k: usize, rest: &str| match rest {
            "base[2]" => Some((k / columns) as f64 * spacing),
            "base[3]" => Some((k % columns) as f64 * column_spacing),
            "phi" => Some(0.0),
            _ => None,
        };
        let row_of = format!("Row of {count} ");
        let target = Target {
            count,
            header: &[("FilamentRow8", id), ("Row of 8 ", &row_of)],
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
