//! The stroke forcing: a bend force with a time mean and higher temporal harmonics, and the
//! pairs that carry it, beside the paper's eq. 12 ([`crate::config::StrokeForcing`]).
//!
//! Eq. 12 gives every pair `p(s) cos(k s - ωt + φ)`: zero mean and one harmonic, so
//! `F(t + T/2) = -F(t)` and, in the sliding-filament regime where the tangent angle follows
//! the local motor force (`θ ≈ M/K`, `docs/axoneme.md`), a beat that is its own mirror image
//! half a cycle later. The observed beat is not: its mean shape leans towards the recovery
//! side, and harmonics 2 and 3 make the effective stroke fast and extended and the recovery
//! slow and low. The stroke forcing therefore prescribes the in-plane bend force as a
//! truncated Fourier series in the beat phase `τ = ωt - φ`,
//!
//! `f(s, τ) = c₀(s) + Σ_{n=1..H} [cₙ(s) cos nτ + sₙ(s) sin nτ]`,
//!
//! with the profiles at the beam nodes (natural cubic spline between, like eq. 12's
//! `a^(m)`), and spreads it over the pairs in one of two ways ([`PairActivity`]):
//!
//! - `signed`: `F^(m) = w_m f`, `w_m = sin(2π(m + ½)/9)` the in-plane sliding of pair m per
//!   unit bend. Like eq. 12, half the motors push where the other half pull: a dynein that
//!   pushes doublet m+1 towards the base is not a dynein (they walk one way, towards the
//!   minus ends at the base, so they only push the neighbouring doublet towards the tip);
//! - `switching`: the motors only push. Where `f > 0` the pairs with `w_m > 0` (0 to 3) carry
//!   `2 w_m f` and the others none, where `f < 0` the pairs 5 to 8 carry `2 |w_m f|`: the
//!   activity switches between the two sides of the axoneme, as in the sliding-control and
//!   geometric-clutch pictures of the beat (Lindemann 1994; Brokaw 2009). The in-plane moment
//!   `Σ F^(m) Δy_m` is that of `signed` for every `f` (the weights on one side carry
//!   `Σ_{w_m > 0} w_m² = ½ Σ w_m²`). One side alone has an out-of-plane moment,
//!   `Σ F^(m) Δz_m ∝ 2 |f| Σ_{m=0..3} w_m cos(2π(m + ½)/9)` of the same sign on both sides, which
//!   pair 4 (between doublets 4 and 5, `w_4 = 0`, pure out-of-plane sliding) cancels with
//!   `F^(4) = c₄ |f| ≥ 0` ([`pair_force`]). Every motor force is then `≥ 0`.
//!
//! The motors' work over a step ([`step_integrals`]) integrates the force in time exactly:
//! in closed form for `signed`, and piecewise (split where `f` changes sign, Gauss-Legendre
//! on each smooth piece) for `switching`.

use crate::config::PairActivity;
use std::f64::consts::PI;

/// Doublet pairs.
const PAIRS: usize = 9;

/// In-plane sliding weight `w_m = sin(2π(m + ½)/9)` of pair m (the same as
/// [`crate::fit::pair_weight`]).
pub fn in_plane_weight(m: usize) -> f64 {
    (2.0 * PI * (m as f64 + 0.5) / PAIRS as f64).sin()
}

/// Out-of-plane sliding weight `cos(2π(m + ½)/9)` of pair m: the sliding between doublets m
/// and m+1 per unit bend out of the beat plane.
pub fn out_of_plane_weight(m: usize) -> f64 {
    (2.0 * PI * (m as f64 + 0.5) / PAIRS as f64).cos()
}

/// Pair 4's coefficient `c₄` of the switching activity: `F^(4) = c₄ |f|` cancels the
/// out-of-plane moment of the active side, `c₄ = 2 Σ_{m=0..3} w_m cos_m / (-cos_4)`.
pub fn switching_balance() -> f64 {
    let side: f64 = (0..4)
        .map(|m| 2.0 * in_plane_weight(m) * out_of_plane_weight(m))
        .sum();
    -side / out_of_plane_weight(4)
}

/// The force per length of pair `pair` for the bend force `f` (any unit).
pub fn pair_force(activity: PairActivity, pair: usize, f: f64) -> f64 {
    match activity {
        PairActivity::Signed => in_plane_weight(pair) * f,
        PairActivity::Switching => {
            if pair == 4 {
                switching_balance() * f.abs()
            } else {
                (2.0 * in_plane_weight(pair) * f).max(0.0)
            }
        }
    }
}

/// `f(τ)` of the coefficients `[c₀, c₁, s₁, c₂, s₂, ...]`.
pub fn bend(coefficients: &[f64], tau: f64) -> f64 {
    let mut f = coefficients[0];
    for (n, cs) in coefficients[1..].chunks_exact(2).enumerate() {
        let (s, c) = ((n + 1) as f64 * tau).sin_cos();
        f += cs[0] * c + cs[1] * s;
    }
    f
}

/// `∂f/∂τ` of the coefficients `[c₀, c₁, s₁, ...]`.
fn bend_rate(coefficients: &[f64], tau: f64) -> f64 {
    let mut f = 0.0;
    for (n, cs) in coefficients[1..].chunks_exact(2).enumerate() {
        let k = (n + 1) as f64;
        let (s, c) = (k * tau).sin_cos();
        f += k * (-cs[0] * s + cs[1] * c);
    }
    f
}

/// Time integrals over one step of the force of one pair whose bend coefficients are
/// `coefficients`, with the phase `τ = τ₀ + bξ` running over `ξ ∈ [0, 1]` (`b = ωΔt`):
/// `(∫₀¹ F dξ, ∫₀¹ F ξ dξ, ∫₀¹ (∂F/∂τ) ξ dξ)`, the last for the derivative of the paper's
/// weighted work with respect to the cilium's phase (`∂τ/∂φ = -1`).
pub fn step_integrals(
    activity: PairActivity,
    pair: usize,
    coefficients: &[f64],
    tau0: f64,
    b: f64,
) -> (f64, f64, f64) {
    match activity {
        PairActivity::Signed => {
            let w = in_plane_weight(pair);
            let (mut m0, mut m1, mut d1) = (coefficients[0], 0.5 * coefficients[0], 0.0);
            for (n, cs) in coefficients[1..].chunks_exact(2).enumerate() {
                let k = (n + 1) as f64;
                // cₙ cos + sₙ sin = Re[(cₙ - i sₙ) e^{ikτ}]
                let (j0r, j0i) = exp_mean(k * tau0, k * b, false);
                let (j1r, j1i) = exp_mean(k * tau0, k * b, true);
                let (c, s) = (cs[0], cs[1]);
                m0 += c * j0r + s * j0i;
                m1 += c * j1r + s * j1i;
                // ∂/∂τ: k(-c sin + s cos) = Re[k(s + i c)... ] written out
                d1 += k * (-c * j1i + s * j1r);
            }
            (w * m0, w * m1, w * d1)
        }
        PairActivity::Switching => {
            // split [0, 1] where f changes sign (scan, then bisection), Gauss-Legendre on each
            // piece, on which F is smooth
            const SCAN: usize = 32;
            let f = |xi: f64| bend(coefficients, tau0 + b * xi);
            let mut cuts = vec![0.0];
            let mut prev = f(0.0);
            for i in 1..=SCAN {
                let x1 = i as f64 / SCAN as f64;
                let v = f(x1);
                if prev * v < 0.0 {
                    let (mut lo, mut hi) = ((i - 1) as f64 / SCAN as f64, x1);
                    for _ in 0..60 {
                        let mid = 0.5 * (lo + hi);
                        if (f(mid) < 0.0) == (prev < 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    cuts.push(0.5 * (lo + hi));
                }
                prev = v;
            }
            cuts.push(1.0);
            let (mut m0, mut m1, mut d1) = (0.0, 0.0, 0.0);
            for piece in cuts.windows(2) {
                let (a, h) = (piece[0], piece[1] - piece[0]);
                let mid = f(a + 0.5 * h);
                for (x, wq) in GAUSS8 {
                    let xi = a + 0.5 * h * (1.0 + x);
                    let tau = tau0 + b * xi;
                    let fv = bend(coefficients, tau);
                    // the branch of the piece (its sign is that of the midpoint)
                    let (force, rate) =
                        switching_branch(pair, mid, fv, bend_rate(coefficients, tau));
                    let wq = 0.5 * h * wq;
                    m0 += wq * force;
                    m1 += wq * force * xi;
                    d1 += wq * rate * xi;
                }
            }
            (m0, m1, d1)
        }
    }
}

/// The switching force of `pair` and its τ-derivative on the branch where `f` has the sign
/// of `sign`.
fn switching_branch(pair: usize, sign: f64, f: f64, rate: f64) -> (f64, f64) {
    if pair == 4 {
        let c = switching_balance() * sign.signum();
        (c * f, c * rate)
    } else {
        let w = 2.0 * in_plane_weight(pair);
        if w * sign > 0.0 {
            (w * f, w * rate)
        } else {
            (0.0, 0.0)
        }
    }
}

/// `∫₀¹ e^{i(a + bξ)} dξ` (`weighted = false`) or `∫₀¹ ξ e^{i(a + bξ)} dξ` (`true`), as
/// (real, imaginary).
fn exp_mean(a: f64, b: f64, weighted: bool) -> (f64, f64) {
    let (jr, ji) = if weighted {
        // ∫₀¹ ξ e^{ibξ} dξ = [e^{ib}(1 - ib) - 1]/(-b²) ... series for small b
        if b.abs() < 1e-3 {
            (0.5 - b * b / 8.0, b / 3.0 - b * b * b / 30.0)
        } else {
            let (s, c) = b.sin_cos();
            // e^{ib}(1 - i b) = (c + b s) + i(s - b c); minus 1; divided by -b²... written
            // out: ∫ ξ e^{ibξ} = e^{ib}/(ib) + (e^{ib} - 1)/b²
            let re = s / b + (c - 1.0) / (b * b);
            let im = -c / b + s / (b * b);
            (re, im)
        }
    } else if b == 0.0 {
        (1.0, 0.0)
    } else {
        // (e^{ib} - 1)/(ib) = (sin b + 2i sin²(b/2))/b
        let h = (0.5 * b).sin();
        (b.sin() / b, 2.0 * h * h / b)
    };
    let (sa, ca) = a.sin_cos();
    (ca * jr - sa * ji, sa * jr + ca * ji)
}

/// Nodes and weights of 8-point Gauss-Legendre on [-1, 1].
const GAUSS8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_48),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_48),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite midpoint rule with `n` panels (second order, also across a kink).
    fn midpoint(g: impl Fn(f64) -> f64, n: usize) -> f64 {
        (0..n).map(|i| g((i as f64 + 0.5) / n as f64)).sum::<f64>() / n as f64
    }

    const COEFFS: [f64; 7] = [0.3, 0.8, -0.4, 0.25, 0.35, -0.1, 0.15];

    /// Both activities move the beat plane's moment `Σ F^(m) w_m` by the same amount for every
    /// `f`, the switching one leaves no out-of-plane moment and never pulls.
    #[test]
    fn switching_has_the_signed_in_plane_moment_and_no_other() {
        for f in [-1.3, -0.2, 0.0, 0.7, 2.1] {
            let moment = |a: PairActivity, weight: fn(usize) -> f64| -> f64 {
                (0..9).map(|m| pair_force(a, m, f) * weight(m)).sum()
            };
            let signed = moment(PairActivity::Signed, in_plane_weight);
            let switching = moment(PairActivity::Switching, in_plane_weight);
            assert!(
                (signed - switching).abs() < 1e-14,
                "{signed} vs {switching}"
            );
            assert!((signed - 4.5 * f).abs() < 1e-14, "Σ w_m² = 9/2: {signed}");
            assert!(moment(PairActivity::Signed, out_of_plane_weight).abs() < 1e-14);
            assert!(moment(PairActivity::Switching, out_of_plane_weight).abs() < 1e-14);
            for m in 0..9 {
                assert!(pair_force(PairActivity::Switching, m, f) >= 0.0);
            }
        }
        // c₄ = Σ_{m=0..3} sin(4π(m + ½)/9) = sin 40° + sin 120° + sin 200° + sin 280°
        let c4 = [40.0f64, 120.0, 200.0, 280.0]
            .iter()
            .map(|d| d.to_radians().sin())
            .sum::<f64>();
        assert!((switching_balance() - c4).abs() < 1e-14);
        assert!((c4 - 0.182_0).abs() < 1e-4);
    }

    #[test]
    fn bend_is_the_fourier_series() {
        let tau = 0.9;
        let expected = 0.3 + 0.8 * 0.9f64.cos() - 0.4 * 0.9f64.sin()
            + 0.25 * 1.8f64.cos()
            + 0.35 * 1.8f64.sin()
            - 0.1 * 2.7f64.cos()
            + 0.15 * 2.7f64.sin();
        assert!((bend(&COEFFS, tau) - expected).abs() < 1e-15);
        let h = 1e-6;
        let fd = (bend(&COEFFS, tau + h) - bend(&COEFFS, tau - h)) / (2.0 * h);
        assert!((bend_rate(&COEFFS, tau) - fd).abs() < 1e-8);
    }

    /// The step integrals against their closed forms (signed: the antiderivative of each
    /// harmonic) and against a fine quadrature across the switches (switching), for steps
    /// from 2e-3 rad of phase to a third of the beat.
    #[test]
    fn step_integrals_match_closed_forms_and_quadrature() {
        for (tau0, b) in [(0.4, 2e-3), (1.1, 0.08), (2.9, 0.5), (5.0, 2.1)] {
            // signed, closed forms: ∫₀¹ cos(n(τ₀ + bξ)) dξ = [sin(nτ₁) - sin(nτ₀)]/(nb), and
            // ∫₀¹ ξ cos(n(τ₀+bξ)) dξ by parts
            let w = in_plane_weight(2);
            let t1 = tau0 + b;
            let mut m0 = COEFFS[0];
            let mut m1 = 0.5 * COEFFS[0];
            let mut d1 = 0.0;
            for n in 1..=3 {
                let (c, s) = (COEFFS[2 * n - 1], COEFFS[2 * n]);
                let k = n as f64 * b;
                let (a0, a1) = (n as f64 * tau0, n as f64 * t1);
                // ∫ cos = (sin a1 - sin a0)/k, ∫ sin = (cos a0 - cos a1)/k
                let ic = (a1.sin() - a0.sin()) / k;
                let is = (a0.cos() - a1.cos()) / k;
                // ∫ ξ cos = sin a1 / k + (cos a1 - cos a0)/k², ∫ ξ sin = -cos a1/k + (sin a1 - sin a0)/k²
                let ixc = a1.sin() / k + (a1.cos() - a0.cos()) / (k * k);
                let ixs = -a1.cos() / k + (a1.sin() - a0.sin()) / (k * k);
                m0 += c * ic + s * is;
                m1 += c * ixc + s * ixs;
                d1 += n as f64 * (-c * ixs + s * ixc);
            }
            let (g0, g1, g2) = step_integrals(PairActivity::Signed, 2, &COEFFS, tau0, b);
            // the closed forms above lose eps/(nb)² to cancellation
            let tol = 1e-9;
            for (got, want) in [(g0, w * m0), (g1, w * m1), (g2, w * d1)] {
                assert!((got - want).abs() < tol, "b {b}: {got} vs {want}");
            }
            // switching, every pair, against Richardson-extrapolated midpoint sums
            for pair in 0..9 {
                let force = |xi: f64| {
                    pair_force(PairActivity::Switching, pair, bend(&COEFFS, tau0 + b * xi))
                };
                let rate = |xi: f64| {
                    let h = 1e-7;
                    (force(xi + h / b) - force(xi - h / b)) / (2.0 * h)
                };
                let q0 = midpoint(force, 200_000);
                let q1 = midpoint(|x| force(x) * x, 200_000);
                let (s0, s1, s2) = step_integrals(PairActivity::Switching, pair, &COEFFS, tau0, b);
                assert!((s0 - q0).abs() < 1e-9, "pair {pair} b {b}: {s0} vs {q0}");
                assert!((s1 - q1).abs() < 1e-9, "pair {pair} b {b}: {s1} vs {q1}");
                if b > 1e-3 {
                    let q2 = midpoint(|x| rate(x) * x, 20_000);
                    assert!((s2 - q2).abs() < 1e-4, "pair {pair} b {b}: {s2} vs {q2}");
                }
            }
        }
    }
}
