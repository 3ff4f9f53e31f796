//! Order parameters and the metachronal wave of a phase field: the beat phases ψ_i of cilia
//! standing at their bases on the epithelium (x = 0; y along the effective stroke, z across).

use serde::Serialize;
use std::f64::consts::TAU;

/// Two bases share a row when they differ by less than this along the other axis \[m\].
const SAME_ROW: f64 = 1e-9;

/// An axis along the epithelium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// y, along the effective stroke.
    Y,
    /// z, across it.
    Z,
}

impl Axis {
    fn index(self) -> usize {
        match self {
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// A pair of neighbours: cilium `second` is the nearest one past `first` along `axis` in
/// the same row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pair {
    /// The first cilium (index into the bases).
    pub first: usize,
    /// Its neighbour.
    pub second: usize,
    /// The axis they are neighbours along.
    pub axis: Axis,
}

/// The neighbour pairs of an array of bases \[m\]: along y between cilia of equal z, along z
/// between cilia of equal y; each cilium with its nearest neighbour in the positive direction.
pub fn neighbour_pairs(bases: &[[f64; 3]]) -> Vec<Pair> {
    let mut pairs = Vec::new();
    for axis in [Axis::Y, Axis::Z] {
        let (a, other) = match axis {
            Axis::Y => (1, 2),
            Axis::Z => (2, 1),
        };
        for (i, bi) in bases.iter().enumerate() {
            let next = bases
                .iter()
                .enumerate()
                .filter(|(_, bj)| (bj[other] - bi[other]).abs() < SAME_ROW && bj[a] > bi[a])
                .min_by(|x, y| x.1[a].total_cmp(&y.1[a]));
            if let Some((j, _)) = next {
                pairs.push(Pair {
                    first: i,
                    second: j,
                    axis,
                });
            }
        }
    }
    pairs
}

/// Kuramoto's order parameter `|⟨e^{iψ}⟩|`: 1 only when every cilium beats in phase.
pub fn kuramoto(phases: &[f64]) -> f64 {
    let (c, s) = phases
        .iter()
        .fold((0.0, 0.0), |(c, s), p| (c + p.cos(), s + p.sin()));
    c.hypot(s) / phases.len() as f64
}

/// Sum of `e^{i(ψ_second − ψ_first)}` over the pairs along `axis`, and their number.
fn pair_sum(phases: &[f64], pairs: &[Pair], axis: Axis) -> ((f64, f64), usize) {
    pairs
        .iter()
        .filter(|p| p.axis == axis)
        .fold(((0.0, 0.0), 0), |((c, s), n), p| {
            let d = phases[p.second] - phases[p.first];
            ((c + d.cos(), s + d.sin()), n + 1)
        })
}

/// The phase-locking order parameter: along each axis the modulus of the mean of
/// `e^{i(ψ_j − ψ_i)}` over its neighbour pairs, averaged over the axes weighted by their
/// numbers of pairs. 1 for any steady plane wave, about `1/√(pairs)` for random phases; `None`
/// without pairs.
pub fn phase_locking(phases: &[f64], pairs: &[Pair]) -> Option<f64> {
    let mut weighted = 0.0;
    let mut total = 0;
    for axis in [Axis::Y, Axis::Z] {
        let ((c, s), n) = pair_sum(phases, pairs, axis);
        if n > 0 {
            weighted += c.hypot(s);
            total += n;
        }
    }
    (total > 0).then(|| weighted / total as f64)
}

/// How a metachronal wave travels relative to the effective stroke (+y), looking at the
/// epithelium from the liquid (from +x).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Along the effective stroke (within 45°).
    Symplectic,
    /// Against it (within 45°).
    Antiplectic,
    /// Across it, with the effective stroke to the right of the wave's direction (the wave
    /// travels towards +z: +y = ẑ × x̂).
    Dexioplectic,
    /// Across it, the effective stroke to the left (the wave travels towards −z).
    Laeoplectic,
    /// No wave: neighbours beat in phase.
    Synchronous,
}

/// The metachronal wave of a phase field.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wave {
    /// Mean phase difference between neighbours along y, `arg ⟨e^{i(ψ_j − ψ_i)}⟩`, in
    /// (−π, π] \[rad\] (`None` without pairs along y).
    pub phase_difference_y: Option<f64>,
    /// The same along z \[rad\].
    pub phase_difference_z: Option<f64>,
    /// Base spacing along y and z \[m\] (the mean distance of the pairs).
    pub spacing_y: Option<f64>,
    /// Base spacing along z \[m\].
    pub spacing_z: Option<f64>,
    /// The wave vector (κ_y, κ_z) of `ψ = ω t − κ · x` \[rad/m\]: crests travel along it.
    pub wavevector: [f64; 2],
    /// Wavelength `2π/|κ|` \[m\] (`None` for no wave).
    pub wavelength: Option<f64>,
    /// The wavelength in spacings along the axis it travels closest to.
    pub wavelength_spacings: Option<f64>,
    /// Angle of the wave's direction from the effective stroke (+y) towards +z \[deg\].
    pub angle_deg: Option<f64>,
    /// The direction's name.
    pub direction: Direction,
}

/// A neighbour phase difference below this counts as beating in phase: a wavelength of
/// more than 1000 spacings \[rad\].
pub const IN_PHASE: f64 = TAU / 1000.0;

/// The wave of `phases` on `bases` from the neighbour pairs. A phase difference below
/// [`IN_PHASE`] counts as none.
pub fn wave(phases: &[f64], bases: &[[f64; 3]], pairs: &[Pair]) -> Wave {
    wave_from_sums(
        |axis| pair_sum(phases, pairs, axis),
        |axis| mean_spacing(bases, pairs, axis),
    )
}

/// The wave of a time average: `sums(axis)` the summed `e^{iΔψ}` and the count of terms.
pub(crate) fn wave_from_sums(
    sums: impl Fn(Axis) -> ((f64, f64), usize),
    spacing: impl Fn(Axis) -> Option<f64>,
) -> Wave {
    let diff = |axis| {
        let ((c, s), n) = sums(axis);
        (n > 0).then(|| s.atan2(c))
    };
    let (dy, dz) = (diff(Axis::Y), diff(Axis::Z));
    let (sy, sz) = (spacing(Axis::Y), spacing(Axis::Z));
    let k = |d: Option<f64>, s: Option<f64>| match (d, s) {
        (Some(d), Some(s)) if d.abs() >= IN_PHASE => -d / s,
        _ => 0.0,
    };
    let kappa = [k(dy, sy), k(dz, sz)];
    let norm = kappa[0].hypot(kappa[1]);
    let (wavelength, spacings, angle, direction) = if norm == 0.0 {
        (None, None, None, Direction::Synchronous)
    } else {
        let angle = kappa[1].atan2(kappa[0]).to_degrees();
        let direction = if angle.abs() <= 45.0 {
            Direction::Symplectic
        } else if angle.abs() >= 135.0 {
            Direction::Antiplectic
        } else if angle > 0.0 {
            Direction::Dexioplectic
        } else {
            Direction::Laeoplectic
        };
        let along = if kappa[0].abs() >= kappa[1].abs() {
            sy
        } else {
            sz
        };
        let lambda = TAU / norm;
        (
            Some(lambda),
            along.map(|s| lambda / s),
            Some(angle),
            direction,
        )
    };
    Wave {
        phase_difference_y: dy,
        phase_difference_z: dz,
        spacing_y: sy,
        spacing_z: sz,
        wavevector: kappa,
        wavelength,
        wavelength_spacings: spacings,
        angle_deg: angle,
        direction,
    }
}

/// Mean distance of the pairs along `axis` \[m\].
pub(crate) fn mean_spacing(bases: &[[f64; 3]], pairs: &[Pair], axis: Axis) -> Option<f64> {
    let a = axis.index();
    let (sum, n) = pairs
        .iter()
        .filter(|p| p.axis == axis)
        .fold((0.0, 0), |(s, n), p| {
            (s + bases[p.second][a] - bases[p.first][a], n + 1)
        });
    (n > 0).then(|| sum / n as f64)
}

/// Sum over the pairs along `axis` of `e^{i(ψ_j − ψ_i)}` (for time averages), and the count.
pub(crate) fn pair_sums(phases: &[f64], pairs: &[Pair], axis: Axis) -> ((f64, f64), usize) {
    pair_sum(phases, pairs, axis)
}
