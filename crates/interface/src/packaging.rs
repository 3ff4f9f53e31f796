//! The packaging sections of an FMU's `resources/config.toml` that every adapter reads: which
//! FMU it is, and the cilia it is sized for.
//!
//! The bases of a packaging stand on a rectangular lattice of the epithelium `x = 0`: lines
//! along z, `columns` cilia each, `column_spacing` apart; consecutive lines `spacing` apart
//! along y. Cilium m (0-based) stands at
//!
//! $$ \mathbf b_m = \big(0,\ \lfloor m / c \rfloor\, s_y,\ (m \bmod c)\, s_z\big), $$
//!
//! c = `columns`, s_y = `spacing`, s_z = `column_spacing`. Without the two optional keys
//! (`columns = 1`) every line holds one cilium: a row along y, `spacing` apart. With
//! `columns = count` the packaging is one row along z. Both sections check their keys when
//! they are read ([`Row`], [`Geometry`]), so every FMU that reads them rejects the same
//! mistakes with the same message.

use crate::Vec3;
use serde::{Deserialize, Serialize};

/// Identity of one packaging (section `[fmu]` of `config.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Identity {
    /// `modelIdentifier` (and model name), e.g. `"Filament"` or `"RftRow8"`.
    pub model_identifier: String,
}

/// The lattice keys both sections share, checked once.
struct Lattice {
    count: usize,
    spacing: f64,
    columns: usize,
    column_spacing: Option<f64>,
}

impl Lattice {
    /// The keys' errors, naming the section, the key, the value and what was expected.
    fn check(&self, section: &str) -> Result<(), String> {
        let Lattice {
            count,
            spacing,
            columns,
            column_spacing,
        } = *self;
        if count == 0 {
            return Err(format!(
                "[{section}] count = 0: expected at least one cilium"
            ));
        }
        if !(spacing.is_finite() && spacing > 0.0) {
            return Err(format!(
                "[{section}] spacing = {spacing}: expected a positive length in m (the spacing \
                 of the lines along y)"
            ));
        }
        if columns == 0 {
            return Err(format!(
                "[{section}] columns = 0: expected at least one cilium per line along z"
            ));
        }
        if count % columns != 0 {
            return Err(format!(
                "[{section}] count = {count} is not a multiple of columns = {columns}: expected \
                 whole lines of {columns} cilia along z (count = lines x columns)"
            ));
        }
        match column_spacing {
            Some(s) if !(s.is_finite() && s > 0.0) => Err(format!(
                "[{section}] column_spacing = {s}: expected a positive length in m (the spacing \
                 of the cilia of a line along z)"
            )),
            None if columns > 1 => Err(format!(
                "[{section}] columns = {columns} without column_spacing: expected the spacing \
                 in m of the cilia of a line along z"
            )),
            _ => Ok(()),
        }
    }

    /// `(y, z)` of the base of cilium `i` (0-based) \[m\].
    fn base(&self, i: usize) -> (f64, f64) {
        let line = (i / self.columns) as f64 * self.spacing;
        let along = (i % self.columns) as f64 * self.column_spacing.unwrap_or(0.0);
        (line, along)
    }
}

/// The cilia of a structural FMU (section `[row]`): bases on the lattice of the module
/// documentation, a phase lag between consecutive cilia. The keys are checked when read:
/// `count` and `columns` at least 1, `count` a multiple of `columns`, the spacings positive,
/// `column_spacing` given when `columns > 1`, `phase_lag` finite.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RowKeys")]
pub struct Row {
    /// Number of cilia (fixes the variable table).
    pub count: usize,
    /// Spacing of the lines along y \[m\]; with `columns = 1`, the base spacing: cilium m
    /// (0-based) stands at `(0, m spacing, 0)`.
    pub spacing: f64,
    /// Phase lag between consecutive cilia \[rad\]; cilium m starts with the eq. (12) phase
    /// `phi = m phase_lag`.
    pub phase_lag: f64,
    /// Cilia per line along z (optional in the file, default 1).
    pub columns: usize,
    /// Spacing of the cilia of a line along z \[m\] (optional in the file; required when
    /// `columns > 1`).
    pub column_spacing: Option<f64>,
}

/// `[row]` as written in the file, before [`Row`] checks it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RowKeys {
    count: usize,
    spacing: f64,
    phase_lag: f64,
    #[serde(default = "one_column")]
    columns: usize,
    #[serde(default)]
    column_spacing: Option<f64>,
}

fn one_column() -> usize {
    1
}

impl TryFrom<RowKeys> for Row {
    type Error = String;

    fn try_from(k: RowKeys) -> Result<Self, String> {
        let row = Row {
            count: k.count,
            spacing: k.spacing,
            phase_lag: k.phase_lag,
            columns: k.columns,
            column_spacing: k.column_spacing,
        };
        row.lattice().check("row")?;
        if !row.phase_lag.is_finite() {
            return Err(format!(
                "[row] phase_lag = {}: expected a finite angle in rad",
                row.phase_lag
            ));
        }
        Ok(row)
    }
}

impl Row {
    /// A row of `count` cilia along y, `spacing` \[m\] apart, phases `phase_lag` \[rad\] apart
    /// (one cilium per line).
    pub fn along_y(count: usize, spacing: f64, phase_lag: f64) -> Self {
        Row {
            count,
            spacing,
            phase_lag,
            columns: 1,
            column_spacing: None,
        }
    }

    fn lattice(&self) -> Lattice {
        Lattice {
            count: self.count,
            spacing: self.spacing,
            columns: self.columns,
            column_spacing: self.column_spacing,
        }
    }

    /// Start value of the base of cilium `i` (0-based) \[m\]:
    /// `(0, (i / columns) spacing, (i mod columns) column_spacing)`.
    pub fn base(&self, i: usize) -> Vec3 {
        let (y, z) = self.lattice().base(i);
        [0.0, y, z]
    }

    /// Start value of the phase `phi` of cilium `i` (0-based) \[rad\].
    pub fn phi(&self, i: usize) -> f64 {
        i as f64 * self.phase_lag
    }
}

/// The cilia of a fluid FMU (section `[geometry]`); fixes the variable table and the start
/// values of the position inputs (straight cilia standing on their bases, on the lattice of
/// the module documentation, as the structural FMU's [`Row`] of the same keys places them).
/// The keys are checked when read: as [`Row`]'s, and `length` positive, `segments` at least 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GeometryKeys")]
pub struct Geometry {
    /// Number of cilia.
    pub count: usize,
    /// Spacing of the lines along y \[m\] (start values only); with `columns = 1`, the base
    /// spacing along y.
    pub spacing: f64,
    /// Cilium length \[m\] (start values only).
    pub length: f64,
    /// Segments per cilium N_s (N_s + 1 nodes).
    pub segments: usize,
    /// Cilia per line along z (optional in the file, default 1; start values only).
    pub columns: usize,
    /// Spacing of the cilia of a line along z \[m\] (optional in the file; required when
    /// `columns > 1`; start values only).
    pub column_spacing: Option<f64>,
}

/// `[geometry]` as written in the file, before [`Geometry`] checks it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GeometryKeys {
    count: usize,
    spacing: f64,
    length: f64,
    segments: usize,
    #[serde(default = "one_column")]
    columns: usize,
    #[serde(default)]
    column_spacing: Option<f64>,
}

impl TryFrom<GeometryKeys> for Geometry {
    type Error = String;

    fn try_from(k: GeometryKeys) -> Result<Self, String> {
        let geometry = Geometry {
            count: k.count,
            spacing: k.spacing,
            length: k.length,
            segments: k.segments,
            columns: k.columns,
            column_spacing: k.column_spacing,
        };
        geometry.lattice().check("geometry")?;
        if !(geometry.length.is_finite() && geometry.length > 0.0) {
            return Err(format!(
                "[geometry] length = {}: expected a positive cilium length in m",
                geometry.length
            ));
        }
        if geometry.segments == 0 {
            return Err(
                "[geometry] segments = 0: expected at least one segment per cilium".to_owned(),
            );
        }
        Ok(geometry)
    }
}

impl Geometry {
    /// `count` cilia along y, `spacing` \[m\] apart, `length` \[m\] long, of `segments`
    /// segments (one cilium per line).
    pub fn along_y(count: usize, spacing: f64, length: f64, segments: usize) -> Self {
        Geometry {
            count,
            spacing,
            length,
            segments,
            columns: 1,
            column_spacing: None,
        }
    }

    fn lattice(&self) -> Lattice {
        Lattice {
            count: self.count,
            spacing: self.spacing,
            columns: self.columns,
            column_spacing: self.column_spacing,
        }
    }

    /// Nodes per cilium, N_s + 1.
    pub fn nodes(&self) -> usize {
        self.segments + 1
    }

    /// Start value of node `node` of cilium `i` (both 0-based) \[m\]: straight along the wall
    /// normal, evenly spaced, on the base `(0, (i / columns) spacing, (i mod columns)
    /// column_spacing)`.
    pub fn straight(&self, i: usize, node: usize) -> Vec3 {
        let (y, z) = self.lattice().base(i);
        [node as f64 * self.length / self.segments as f64, y, z]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `[row]` read from TOML text.
    fn row(keys: &str) -> Result<Row, String> {
        #[derive(Deserialize)]
        struct File {
            row: Row,
        }
        toml::from_str::<File>(&format!("[row]\n{keys}"))
            .map(|f| f.row)
            .map_err(|e| e.to_string())
    }

    /// `[geometry]` read from TOML text.
    fn geometry(keys: &str) -> Result<Geometry, String> {
        #[derive(Deserialize)]
        struct File {
            geometry: Geometry,
        }
        toml::from_str::<File>(&format!("[geometry]\n{keys}"))
            .map(|f| f.geometry)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn a_file_without_the_lattice_keys_is_a_row_along_y() {
        // the keys of the packagings before the lattice: bases (0, m spacing, 0)
        let r = row("count = 8\nspacing = 2.0e-6\nphase_lag = 0.5").unwrap();
        assert_eq!(r, Row::along_y(8, 2.0e-6, 0.5));
        for m in 0..8 {
            assert_eq!(r.base(m), [0.0, m as f64 * 2.0e-6, 0.0]);
            assert_eq!(r.phi(m), m as f64 * 0.5);
        }
        let g = geometry("count = 8\nspacing = 2.0e-6\nlength = 7.0e-6\nsegments = 20").unwrap();
        assert_eq!(g, Geometry::along_y(8, 2.0e-6, 7.0e-6, 20));
        let tip = g.straight(3, 20);
        assert!(
            (tip[0] - 7.0e-6).abs() < 1e-18 && tip[1..] == [6.0e-6, 0.0],
            "{tip:?}"
        );
    }

    #[test]
    fn bases_on_the_lattice_in_closed_form() {
        // 3 lines along y, 10 um apart, of 4 cilia along z, 2 um apart: cilium m on line
        // m / 4 at position m % 4 (written out, not computed by the formula under test)
        let keys = "count = 12\nspacing = 10.0e-6\ncolumns = 4\ncolumn_spacing = 2.0e-6";
        let r = row(&format!("{keys}\nphase_lag = 0.25")).unwrap();
        let g = geometry(&format!("{keys}\nlength = 7.0e-6\nsegments = 7")).unwrap();
        let expected: [(f64, f64); 12] = [
            (0.0, 0.0),
            (0.0, 2.0),
            (0.0, 4.0),
            (0.0, 6.0),
            (10.0, 0.0),
            (10.0, 2.0),
            (10.0, 4.0),
            (10.0, 6.0),
            (20.0, 0.0),
            (20.0, 2.0),
            (20.0, 4.0),
            (20.0, 6.0),
        ];
        for (m, (y, z)) in expected.into_iter().enumerate() {
            let b = [0.0, y * 1e-6, z * 1e-6];
            let base = r.base(m);
            assert!(
                base.iter().zip(b).all(|(x, e)| (x - e).abs() < 1e-18),
                "cilium {m}: {base:?}"
            );
            // the fluid's straight start shape stands on the same base, node j at x = j L / N_s
            for j in 0..=7 {
                let p = g.straight(m, j);
                assert!((p[0] - j as f64 * 1e-6).abs() < 1e-18);
                assert_eq!((p[1], p[2]), (r.base(m)[1], r.base(m)[2]));
            }
            assert_eq!(r.phi(m), m as f64 * 0.25);
        }
    }

    #[test]
    fn a_row_along_z_is_one_line_of_count_columns() {
        let r = row(
            "count = 64\nspacing = 2.0e-6\ncolumns = 64\ncolumn_spacing = 2.0e-6\nphase_lag = 0.0",
        )
        .unwrap();
        for m in 0..64 {
            assert_eq!(r.base(m), [0.0, 0.0, m as f64 * 2.0e-6]);
        }
    }

    #[test]
    fn mistakes_are_errors_naming_key_value_and_expectation() {
        let base = "count = 12\nspacing = 2.0e-6\nphase_lag = 0.0";
        let cases = [
            (
                "count = 0\nspacing = 2.0e-6\nphase_lag = 0.0".to_owned(),
                "[row] count = 0: expected at least one cilium",
            ),
            (
                format!("{base}\ncolumns = 0"),
                "[row] columns = 0: expected at least one cilium per line along z",
            ),
            (
                format!("{base}\ncolumns = 5\ncolumn_spacing = 2.0e-6"),
                "[row] count = 12 is not a multiple of columns = 5",
            ),
            (
                format!("{base}\ncolumns = 4"),
                "[row] columns = 4 without column_spacing",
            ),
            (
                format!("{base}\ncolumns = 4\ncolumn_spacing = 0.0"),
                "[row] column_spacing = 0: expected a positive length in m",
            ),
            (
                format!("{base}\ncolumns = 4\ncolumn_spacing = -2.0e-6"),
                "[row] column_spacing = -0.000002: expected a positive length",
            ),
            (
                "count = 2\nspacing = -1.0\nphase_lag = 0.0".to_owned(),
                "[row] spacing = -1: expected a positive length in m",
            ),
            (
                "count = 2\nspacing = nan\nphase_lag = 0.0".to_owned(),
                "[row] spacing = NaN: expected a positive length",
            ),
            (
                "count = 2\nspacing = 1.0\nphase_lag = inf".to_owned(),
                "[row] phase_lag = inf: expected a finite angle in rad",
            ),
        ];
        for (keys, message) in cases {
            let e = row(&keys).unwrap_err();
            assert!(e.contains(message), "{keys}:\n{e}");
        }
        // a misspelt key is still an error
        let e = row(&format!("{base}\ncolumn = 4")).unwrap_err();
        assert!(e.contains("unknown field `column`"), "{e}");

        let fluid = "count = 2\nspacing = 2.0e-6";
        let cases = [
            (
                format!("{fluid}\nlength = 0.0\nsegments = 20"),
                "[geometry] length = 0: expected a positive cilium length in m",
            ),
            (
                format!("{fluid}\nlength = 7.0e-6\nsegments = 0"),
                "[geometry] segments = 0: expected at least one segment",
            ),
            (
                format!(
                    "{fluid}\nlength = 7.0e-6\nsegments = 20\ncolumns = 3\ncolumn_spacing = 1.0"
                ),
                "[geometry] count = 2 is not a multiple of columns = 3",
            ),
        ];
        for (keys, message) in cases {
            let e = geometry(&keys).unwrap_err();
            assert!(e.contains(message), "{keys}:\n{e}");
        }
    }

    #[test]
    fn round_trips_through_toml() {
        let r = row(
            "count = 6\nspacing = 1.0e-5\ncolumns = 3\ncolumn_spacing = 2.0e-6\nphase_lag = 0.1",
        )
        .unwrap();
        let text = toml::to_string(&r).unwrap();
        assert_eq!(row(&text).unwrap(), r);
        let y = Row::along_y(3, 2.0e-6, 0.0);
        assert_eq!(row(&toml::to_string(&y).unwrap()).unwrap(), y);
    }
}
