//! The observed beat that the dynein forces are fitted to (Section 3.4): Sanderson & Sleigh's
//! rabbit tracheal cilium as the Fourier/polynomial fit of Fulford & Blake (1986), table in
//! `shared/reference/fulford-blake-beat.md`.
//!
//! In length-normalised coordinates, with `s ∈ [0, 1]` the curve parameter and `φ = ωt`,
//!
//! `X(s, φ) = Σ_{n=1..3} sⁿ [A_n0/2 + Σ_{m=1..3} (A_nm cos mφ + B_nm sin mφ)]`
//!
//! for `x` (along the effective stroke, parallel to the wall) and `h` (height above the
//! wall). The series does not preserve length (its arc length varies between about 0.93 and
//! 1.03 over the cycle), so [`ObservedBeat::shape`] renormalises every instantaneous curve to
//! unit length: the curve is scaled about the base by `1/ℓ(φ)`, `ℓ` its arc length, and
//! sampled at equal arc length, the parametrisation of an inextensible cilium.

/// Coefficients `[A_n0, A_n1, A_n2, A_n3, B_n1, B_n2, B_n3]` for n = 1, 2, 3 (rows), of `x`
/// (along the stroke), Fulford & Blake (1986).
const X_COEFFICIENTS: [[f64; 7]; 3] = [
    [-0.654, 0.393, -0.097, 0.079, 0.284, 0.006, -0.059],
    [0.787, -1.516, 0.032, -0.302, 1.045, 0.317, 0.226],
    [0.202, 0.716, -0.118, 0.142, -1.017, -0.276, -0.196],
];

/// Same for `h` (height above the wall).
const H_COEFFICIENTS: [[f64; 7]; 3] = [
    [1.895, -0.018, 0.158, 0.010, 0.192, -0.050, 0.012],
    [-0.552, -0.126, -0.341, 0.035, -0.499, 0.423, 0.138],
    [0.096, 0.263, 0.186, -0.067, 0.339, -0.327, -0.114],
];

/// Quadrature intervals for the arc length of one curve.
const QUADRATURE: usize = 2000;

/// The observed beat of Fulford & Blake (1986), length-normalised.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ObservedBeat;

/// The coefficient of `sⁿ` of one coordinate at phase `φ`.
fn coefficient(row: &[f64; 7], phase: f64) -> f64 {
    let mut c = 0.5 * row[0];
    for m in 1..=3 {
        let mp = m as f64 * phase;
        c += row[m] * mp.cos() + row[3 + m] * mp.sin();
    }
    c
}

impl ObservedBeat {
    /// The raw series `(x, h)` at parameter `s` and phase `φ` (rad), in units of L.
    pub fn raw(&self, s: f64, phase: f64) -> (f64, f64) {
        let (mut x, mut h) = (0.0, 0.0);
        for n in 0..3 {
            let sn = s.powi(n as i32 + 1);
            x += sn * coefficient(&X_COEFFICIENTS[n], phase);
            h += sn * coefficient(&H_COEFFICIENTS[n], phase);
        }
        (x, h)
    }

    /// `∂(x, h)/∂s` of the raw series.
    fn raw_derivative(&self, s: f64, phase: f64) -> (f64, f64) {
        let (mut x, mut h) = (0.0, 0.0);
        for n in 0..3 {
            let d = (n + 1) as f64 * s.powi(n as i32);
            x += d * coefficient(&X_COEFFICIENTS[n], phase);
            h += d * coefficient(&H_COEFFICIENTS[n], phase);
        }
        (x, h)
    }

    /// Cumulative arc length of the raw curve at the `QUADRATURE + 1` equally spaced
    /// parameters (Simpson's rule on each interval, midpoint speed included).
    fn arc_length_table(&self, phase: f64) -> Vec<f64> {
        let speed = |s: f64| {
            let (dx, dh) = self.raw_derivative(s, phase);
            dx.hypot(dh)
        };
        let ds = 1.0 / QUADRATURE as f64;
        let mut table = Vec::with_capacity(QUADRATURE + 1);
        table.push(0.0);
        let mut total = 0.0;
        for i in 0..QUADRATURE {
            let s0 = i as f64 * ds;
            total += ds / 6.0 * (speed(s0) + 4.0 * speed(s0 + 0.5 * ds) + speed(s0 + ds));
            table.push(total);
        }
        table
    }

    /// Arc length of the raw curve at phase `φ`, in units of L.
    pub fn raw_length(&self, phase: f64) -> f64 {
        *self
            .arc_length_table(phase)
            .last()
            .expect("non-empty table")
    }

    /// The renormalised shape at phase `φ` (rad): `points` + 1 positions `(x, h)` (units of
    /// L) at equal arc-length fractions `σ_j = j/points`, base first, on a curve of unit
    /// length.
    pub fn shape(&self, phase: f64, points: usize) -> Vec<(f64, f64)> {
        let table = self.arc_length_table(phase);
        let length = table[QUADRATURE];
        let ds = 1.0 / QUADRATURE as f64;
        let mut out = Vec::with_capacity(points + 1);
        let mut i = 0;
        for j in 0..=points {
            let target = length * j as f64 / points.max(1) as f64;
            while i + 1 < QUADRATURE && table[i + 1] < target {
                i += 1;
            }
            // invert the arc length on interval i by linear interpolation, then one Newton
            // correction with the exact speed
            let (a, b) = (table[i], table[i + 1]);
            let mut s = (i as f64 + ((target - a) / (b - a)).clamp(0.0, 1.0)) * ds;
            let s0 = i as f64 * ds;
            let partial = |s: f64| {
                let speed = |u: f64| {
                    let (dx, dh) = self.raw_derivative(u, phase);
                    dx.hypot(dh)
                };
                (s - s0) / 6.0 * (speed(s0) + 4.0 * speed(0.5 * (s0 + s)) + speed(s))
            };
            let (dx, dh) = self.raw_derivative(s, phase);
            s -= (a + partial(s) - target) / dx.hypot(dh);
            let (x, h) = self.raw(s.clamp(0.0, 1.0), phase);
            out.push((x / length, h / length));
        }
        out
    }
}

impl ObservedBeat {
    /// RMS distance (units of L) over `samples` equally spaced phases and the stations
    /// `1..=stations` between the observed beat and the straight cilium (`x = 0`, `h = σ`).
    pub fn straight_distance(&self, samples: usize, stations: usize) -> f64 {
        self.distance_beyond(samples, stations, false)
    }

    /// The least RMS distance (units of L, same sampling) that a centreline moving as the
    /// straight cilium plus a first harmonic in the phase can reach: the time mean of the
    /// observed deviation from straight plus its harmonics 2 and higher. Eq. 12 has no time
    /// mean and one harmonic, so a response linear in the dynein forces is bounded by this;
    /// only the large-deflection nonlinearity can go below it.
    pub fn linear_response_bound(&self, samples: usize, stations: usize) -> f64 {
        self.distance_beyond(samples, stations, true)
    }

    #[allow(clippy::needless_range_loop)] // station j indexes every sampled shape
    fn distance_beyond(&self, samples: usize, stations: usize, remove_first: bool) -> f64 {
        let phases: Vec<f64> = (0..samples)
            .map(|l| 2.0 * std::f64::consts::PI * l as f64 / samples as f64)
            .collect();
        let shapes: Vec<Vec<(f64, f64)>> =
            phases.iter().map(|p| self.shape(*p, stations)).collect();
        let mut sum = 0.0;
        for j in 1..=stations {
            let sigma = j as f64 / stations as f64;
            for c in 0..2 {
                let value = |l: usize| {
                    let (x, h) = shapes[l][j];
                    if c == 0 { x } else { h - sigma }
                };
                let (mut a, mut b) = (0.0, 0.0);
                if remove_first {
                    for (l, p) in phases.iter().enumerate() {
                        a += 2.0 / samples as f64 * value(l) * p.cos();
                        b += 2.0 / samples as f64 * value(l) * p.sin();
                    }
                }
                for (l, p) in phases.iter().enumerate() {
                    let r = value(l) - a * p.cos() - b * p.sin();
                    sum += r * r;
                }
            }
        }
        (sum / (samples * stations) as f64).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The properties stated with the table: arc length mean about 0.975, range about 0.93
    /// to 1.03; the tip above the wall, h between about 0.6 and 0.92, sweeping about 1.2 L
    /// in x; the effective stroke (tip moving to +x) under a third of the cycle.
    #[test]
    fn raw_series_has_the_documented_properties() {
        let beat = ObservedBeat;
        let n = 720;
        let lengths: Vec<f64> = (0..n)
            .map(|k| beat.raw_length(2.0 * PI * k as f64 / n as f64))
            .collect();
        let mean = lengths.iter().sum::<f64>() / n as f64;
        let (lo, hi) = lengths
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        assert!((mean - 0.975).abs() < 0.01, "mean length {mean}");
        assert!(
            (lo - 0.93).abs() < 0.02 && (hi - 1.03).abs() < 0.02,
            "{lo} {hi}"
        );
        let tips: Vec<(f64, f64)> = (0..n)
            .map(|k| beat.raw(1.0, 2.0 * PI * k as f64 / n as f64))
            .collect();
        let hmin = tips.iter().map(|t| t.1).fold(f64::MAX, f64::min);
        let hmax = tips.iter().map(|t| t.1).fold(f64::MIN, f64::max);
        let xmin = tips.iter().map(|t| t.0).fold(f64::MAX, f64::min);
        let xmax = tips.iter().map(|t| t.0).fold(f64::MIN, f64::max);
        assert!(
            (hmin - 0.6).abs() < 0.05 && (hmax - 0.92).abs() < 0.05,
            "{hmin} {hmax}"
        );
        assert!((xmax - xmin - 1.2).abs() < 0.1, "sweep {}", xmax - xmin);
        let forward = (0..n).filter(|&k| tips[(k + 1) % n].0 > tips[k].0).count();
        assert!(forward * 3 < n, "effective stroke {forward} of {n}");
    }

    /// The distances the fit is judged against (20 phases, 20 stations; the same numbers from
    /// an independent NumPy evaluation of the table: 0.29838 and 0.17106).
    #[test]
    fn straight_distance_and_linear_response_bound() {
        let beat = ObservedBeat;
        let straight = beat.straight_distance(20, 20);
        let bound = beat.linear_response_bound(20, 20);
        assert!((straight - 0.29838).abs() < 2e-4, "{straight}");
        assert!((bound - 0.17106).abs() < 2e-4, "{bound}");
    }

    /// The renormalised shapes have unit length, equal spacing, start at the base and agree
    /// with the raw series scaled by its length.
    #[test]
    fn renormalised_shape_is_unit_length_and_equally_spaced() {
        let beat = ObservedBeat;
        for k in 0..12 {
            let phase = 2.0 * PI * k as f64 / 12.0;
            let points = 40;
            let shape = beat.shape(phase, points);
            assert_eq!(shape.len(), points + 1);
            assert_eq!(shape[0], (0.0, 0.0));
            let chords: Vec<f64> = shape
                .windows(2)
                .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
                .collect();
            let total: f64 = chords.iter().sum();
            // chords of a smooth curve: total slightly below 1, each close to 1/points
            assert!(total < 1.0 && total > 0.995, "phase {phase}: {total}");
            for c in &chords {
                assert!((c * points as f64 - 1.0).abs() < 0.01, "chord {c}");
            }
            let length = beat.raw_length(phase);
            let (x, h) = beat.raw(1.0, phase);
            let tip = shape[points];
            assert!((tip.0 - x / length).abs() < 1e-9 && (tip.1 - h / length).abs() < 1e-9);
        }
    }
}
