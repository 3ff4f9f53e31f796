//! Phase adaptation of Section 5: the cilium's dynein phase is shifted each step to reduce the
//! work the motors spend against the fluid.
//!
//! Between states `Xⁿ`, `Xⁿ⁺¹` a step `Δt` apart, the paper's dynein work for a phase `φ` is
//!
//! `W(φ) = ∫₀¹ ∫₀ᴸ p(s) cos(k s - ω(tⁿ + ξΔt) + φ_m + φ) [dⁿ⁺¹(s) - dⁿ(s)] ξ ds dξ`,
//!
//! summed over the nine doublet pairs m. The paper's bracket `|x₂ - x₁|` between the pair's
//! attachment points is read as their separation along the filaments, the sliding δ the
//! motor force works on ([`crate::element::dynein`]); the straight-line distance changes only
//! at second order under sliding. `t^n + ξ t^{n+1}` in the printed formula is read as
//! `tⁿ + ξΔt`. The arc-length integral is the sum over the link stations with their tributary
//! lengths; the `ξ` integral is evaluated exactly (W is `α cos φ - β sin φ`). The paper's update
//! `φⁿ⁺¹ = ½ (φ W' - 2W)/(φ W' - W) φ` minimises a W assumed quadratic in φ and leaves φ
//! unchanged where `W' = 0`.
//!
//! The weight `ξ` makes W the paper's measure for the phase update, not the motors' work. With
//! the sliding linear over the step the motors do `(δⁿ⁺¹ - δⁿ) ∫₀¹ F(tⁿ + ξΔt) dξ`, without the
//! weight; W is `(½ F(tⁿ) + Δt F'(tⁿ)/3) (δⁿ⁺¹ - δⁿ)` to second order, so over a beat it tends
//! to half the motors' work, and only at first order in Δt, through the reversible part of the
//! motor power (`tests/energy.rs` measures both). The motors' work and power are
//! [`crate::Axoneme::dynein_step_work`]; W is [`crate::Axoneme::phase_adaptation_work`].
//!
//! W as a function of φ is `α cos φ - β sin φ`; [`crate::Axoneme::phase_work_harmonics`] gives
//! `(α, β)` of a step, which is all a phase rule needs. The rules themselves (the default
//! rate-limited gradient flow on the work of the last cycle, and the paper's update) live in
//! `metachron_interface::phase`, shared with the reduced filament; the FMU applies them
//! (`fmu/axoneme`, parameters `phase_adaptation`, `phase_rule`, `phase_rate`).
//! [`paper_phase_update`] is the paper's update as [`crate::Axoneme::adapt_phase`] applies it.

use crate::axoneme::Axoneme;
use crate::error::{AxonemeError, Result};

impl Axoneme {
    /// `(α, β)` of the paper's W over the step from `time` (s) by `step`, between the
    /// slidings `previous` and the current ones: `W(φ) = α cos φ - β sin φ` (J) for every
    /// cilium phase φ ([`Axoneme::phase_adaptation_work`] at φ = 0 gives `α = W(0)`,
    /// `β = -W'(0)`).
    pub fn phase_work_harmonics(
        &self,
        previous: &[f64],
        time: f64,
        step: f64,
    ) -> Result<(f64, f64)> {
        let (w0, dw0) = self.phase_adaptation_work(previous, time, step, 0.0)?;
        Ok((w0, -dw0))
    }
}

/// `∫₀¹ ξ cos(a - bξ) dξ` and `∫₀¹ ξ sin(a - bξ) dξ`.
pub(crate) fn weighted_cos_sin(a: f64, b: f64) -> (f64, f64) {
    // ∫₀¹ ξ e^{i(a - bξ)} dξ = e^{ia} I(b), I(b) = ∫₀¹ ξ e^{-ibξ} dξ.
    let (ir, ii) = if b.abs() < 1e-3 {
        // series: I = 1/2 - i b/3 - b²/8 + i b³/30
        (0.5 - b * b / 8.0, -b / 3.0 + b * b * b / 30.0)
    } else {
        // I = [e^{-ib}(1 + ib) - 1]/b²
        let (s, c) = b.sin_cos();
        let re = c + b * s - 1.0;
        let im = -s + b * c;
        (re / (b * b), im / (b * b))
    };
    let (sa, ca) = a.sin_cos();
    // e^{ia} I = (ca + i sa)(ir + i ii)
    (ca * ir - sa * ii, sa * ir + ca * ii)
}

/// `∫₀¹ cos(a - bξ) dξ` and `∫₀¹ sin(a - bξ) dξ`: the mean over a step of a motor force whose
/// phase `a` falls by `b = ωΔt` across it.
pub(crate) fn mean_cos_sin(a: f64, b: f64) -> (f64, f64) {
    // ∫₀¹ e^{i(a - bξ)} dξ = e^{ia} J(b), J(b) = (1 - e^{-ib})/(ib) = (sin b - 2i sin²(b/2))/b
    // (the half-angle form has no cancellation at small b)
    let (jr, ji) = if b == 0.0 {
        (1.0, 0.0)
    } else {
        let h = (0.5 * b).sin();
        (b.sin() / b, -2.0 * h * h / b)
    };
    let (sa, ca) = a.sin_cos();
    (ca * jr - sa * ji, sa * jr + ca * ji)
}

/// The paper's phase update `φⁿ⁺¹ = ½ (φ W' - 2W)/(φ W' - W) φ` (Section 5), with `w = W(φ)`,
/// `dw = W'(φ)`. Returns `phi` unchanged where the update is undefined (zero denominator).
pub fn paper_phase_update(phi: f64, w: f64, dw: f64) -> Result<f64> {
    if !(phi.is_finite() && w.is_finite() && dw.is_finite()) {
        return Err(AxonemeError::InvalidParameter {
            name: "phase update input",
            value: f64::NAN,
            reason: "must be finite",
        });
    }
    let den = phi * dw - w;
    if den == 0.0 || phi == 0.0 && dw == 0.0 {
        return Ok(phi);
    }
    Ok(0.5 * (phi * dw - 2.0 * w) / den * phi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xi_integrals_match_quadrature() {
        for (a, b) in [(0.3, 0.0), (1.2, 1e-4), (-2.0, 0.7), (0.5, 5.0)] {
            let n = 20000;
            let (mut c, mut s) = (0.0, 0.0);
            for k in 0..n {
                let x = (k as f64 + 0.5) / n as f64;
                c += x * (a - b * x).cos() / n as f64;
                s += x * (a - b * x).sin() / n as f64;
            }
            let (ce, se) = weighted_cos_sin(a, b);
            assert!((c - ce).abs() < 1e-8 && (s - se).abs() < 1e-8, "{a} {b}");
        }
    }

    #[test]
    fn mean_integrals_match_quadrature() {
        for (a, b) in [
            (0.3, 0.0),
            (1.2, 1e-7),
            (1.2, 1e-4),
            (-2.0, 0.7),
            (0.5, 5.0),
        ] {
            let n = 20000;
            let (mut c, mut s) = (0.0, 0.0);
            for k in 0..n {
                let x = (k as f64 + 0.5) / n as f64;
                c += (a - b * x).cos() / n as f64;
                s += (a - b * x).sin() / n as f64;
            }
            let (ce, se) = mean_cos_sin(a, b);
            assert!((c - ce).abs() < 1e-8 && (s - se).abs() < 1e-8, "{a} {b}");
        }
        // at small b: the value at the step's midpoint, with no cancellation error
        let (a, b) = (0.9, 1e-8);
        let (c, s) = mean_cos_sin(a, b);
        assert!((c - (a - 0.5 * b).cos()).abs() < 1e-15);
        assert!((s - (a - 0.5 * b).sin()).abs() < 1e-15);
    }

    #[test]
    fn update_is_stationary_where_work_is_stationary() {
        assert_eq!(paper_phase_update(0.7, 2.0, 0.0).unwrap(), 0.7);
        // W = c φ²: the update jumps to the minimiser φ = 0
        let (c, phi) = (3.0, 0.4);
        assert!(
            paper_phase_update(phi, c * phi * phi, 2.0 * c * phi)
                .unwrap()
                .abs()
                < 1e-15
        );
        assert!(paper_phase_update(f64::NAN, 1.0, 1.0).is_err());
    }
}
