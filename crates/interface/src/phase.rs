//! Phase adaptation (paper Section 5): each cilium shifts the phase φ of its active forcing
//! (eq. 12) to reduce the work its motors spend, so that cilia which feel each other's flow
//! can fall into step. Both structures (the reduced filament and the 9+2 axoneme) use the rules
//! here; `docs/phase.md` explains the choice.
//!
//! ## The work as a function of the phase
//!
//! A forcing `F(s, t) = p(s) cos(k s − ω t + φ)` working on a sliding (or bending) `δ(s, t)`
//! that the structure actually performed does the work, for a forcing phase φ,
//!
//! `W(φ) = Σ ∫ p cos(k s − ω t + φ) δ̇ dt = α cos φ − β sin φ`,
//!
//! with `α = Σ ∫ p cos(k s − ω t) δ̇ dt` and `β = Σ ∫ p sin(k s − ω t) δ̇ dt`: two numbers per
//! step ([`WorkHarmonics`]) hold W for every φ. Its minimum is `−A`, `A = √(α² + β²)`, at
//! `φ* = atan2(β, −α)`.
//!
//! ## The rules
//!
//! - [`PhaseRule::Gradient`] (the default): a gradient flow on the work of the last beat
//!   cycle, `dφ/dt = −r W'(φ) / A`, with W the step harmonics summed under an exponential
//!   window of one cycle. Its rate is bounded by `r` (`|W'| ≤ A`), it is 2π periodic, its
//!   fixed points are the stationary points of W only (none at φ = 0 unless W has one there),
//!   and it is integrated over a step exactly: with `u = φ − φ*`,
//!   `tan(u/2) = tan(u₀/2) e^{−r Δt}`, so no step overshoots the minimum.
//! - [`PhaseRule::Paper`]: the paper's update `φ ← ½ (φ W' − 2W)/(φ W' − W) φ`, with the W of
//!   the step alone. It is the minimiser of the parabola through `(0, 0)` with value W and
//!   slope W' at φ: a fixed point at φ = 0, not periodic, and unbounded in its jump.
//! - [`LoadAdaptation`] (the rule `"load"`, the Filament's): the beat phase ψ = ω t − φ
//!   advances at `ω (1 − λ (P − P₀(ψ)) / P̄₀)`, P the active power the cilium does now and
//!   `P₀(ψ)` the power of the same cilium alone in a local (resistive-force) fluid
//!   ([`PowerProfile`]): a load-dependent phase speed, the motors' force-velocity relation
//!   linearised about the isolated beat. A cilium whose neighbours' flow helps it (less power
//!   for the same phase) speeds up. It does not use W; the work rules above do not use P.

use serde::{Deserialize, Serialize};

/// The work of a forcing as a function of its phase φ, `W(φ) = α cos φ − β sin φ` \[J\].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WorkHarmonics {
    /// Work at φ = 0 \[J\].
    pub alpha: f64,
    /// Minus the slope at φ = 0, `−W'(0)` \[J/rad\].
    pub beta: f64,
}

impl WorkHarmonics {
    /// The harmonics of a W known by its value `w` and slope `dw` at the phase `phi`.
    pub fn from_value_and_slope(phi: f64, w: f64, dw: f64) -> Self {
        // W = α cos φ − β sin φ, W' = −α sin φ − β cos φ: a rotation by φ.
        let (s, c) = phi.sin_cos();
        Self {
            alpha: w * c - dw * s,
            beta: -w * s - dw * c,
        }
    }

    /// `W(φ)` \[J\].
    pub fn work(&self, phi: f64) -> f64 {
        let (s, c) = phi.sin_cos();
        self.alpha * c - self.beta * s
    }

    /// `W'(φ)` \[J/rad\].
    pub fn slope(&self, phi: f64) -> f64 {
        let (s, c) = phi.sin_cos();
        -self.alpha * s - self.beta * c
    }

    /// The amplitude A: W ranges over `[−A, A]` \[J\].
    pub fn amplitude(&self) -> f64 {
        self.alpha.hypot(self.beta)
    }

    /// The phase of the minimum of W, in (−π, π]; `None` where W is identically zero.
    pub fn minimiser(&self) -> Option<f64> {
        (self.amplitude() > 0.0).then(|| self.beta.atan2(-self.alpha))
    }

    /// The sum of two works.
    pub fn add(&self, other: &Self) -> Self {
        Self {
            alpha: self.alpha + other.alpha,
            beta: self.beta + other.beta,
        }
    }

    /// The work scaled by `factor`.
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            alpha: self.alpha * factor,
            beta: self.beta * factor,
        }
    }
}

/// `x` wrapped to (−π, π].
fn wrap(x: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let y = x - two_pi * (x / two_pi).round();
    if y <= -std::f64::consts::PI {
        y + two_pi
    } else {
        y
    }
}

/// The exact solution over `dt` \[s\] of the gradient flow `dφ/dt = −rate W'(φ)/A` from `phi`
/// \[rad\], `rate` \[rad/s\]: the new phase, continuous with `phi` (not wrapped). W identically
/// zero leaves φ unchanged.
pub fn gradient_flow(phi: f64, work: &WorkHarmonics, rate: f64, dt: f64) -> f64 {
    let Some(target) = work.minimiser() else {
        return phi;
    };
    // W = −A cos(φ − φ*), so dφ/dt = −rate sin(φ − φ*) and, with u = φ − φ*,
    // tan(u/2) = tan(u₀/2) exp(−rate t).
    let u0 = wrap(phi - target);
    let u = 2.0 * ((0.5 * u0).tan() * (-rate * dt).exp()).atan();
    phi + (u - u0)
}

/// The paper's update `φ ← ½ (φ W' − 2W)/(φ W' − W) φ` (Section 5) for `w = W(φ)`,
/// `dw = W'(φ)`. Where the update is undefined (zero denominator) φ is returned unchanged.
pub fn paper_update(phi: f64, w: f64, dw: f64) -> f64 {
    let den = phi * dw - w;
    if den == 0.0 || phi == 0.0 && dw == 0.0 {
        return phi;
    }
    0.5 * (phi * dw - 2.0 * w) / den * phi
}

/// Which update a [`PhaseAdaptation`] applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PhaseRule {
    /// Rate-limited gradient flow on the work of the last cycle ([`gradient_flow`]).
    Gradient,
    /// The paper's update on the work of the step ([`paper_update`]).
    Paper,
}

impl PhaseRule {
    /// The names as in a scenario or FMU parameter.
    pub const NAMES: [&'static str; 2] = ["gradient", "paper"];

    /// The rule named `name` (`"gradient"` or `"paper"`). [`LOAD_RULE`] is not one of these
    /// (it needs the active power and an isolated cilium's power profile): its error says so.
    pub fn from_name(name: &str) -> Result<Self, String> {
        match name {
            "gradient" => Ok(Self::Gradient),
            "paper" => Ok(Self::Paper),
            LOAD_RULE => Err(format!(
                "phase rule `{LOAD_RULE}` is offered by the Filament FMU only (it needs the \
                 power profile of the isolated cilium); expected one of {:?}",
                Self::NAMES
            )),
            other => Err(format!(
                "unknown phase rule `{other}`; expected one of {:?}",
                Self::NAMES
            )),
        }
    }

    /// The rule's name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Gradient => "gradient",
            Self::Paper => "paper",
        }
    }
}

/// The phase adaptation of one cilium: the rule, its rate bound and the work of the recent
/// past (serde, so that it travels in an FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhaseAdaptation {
    rule: PhaseRule,
    /// Bound on |dφ/dt| of the gradient rule \[rad/s\].
    rate: f64,
    /// Time constant of the exponential window over past steps \[s\].
    window: f64,
    /// The windowed work of the past steps.
    memory: WorkHarmonics,
}

impl PhaseAdaptation {
    /// A cilium with no past. `rate` \[rad/s\] bounds |dφ/dt| of [`PhaseRule::Gradient`];
    /// `window` \[s\] (one beat period, typically) is the memory of the work it descends.
    pub fn new(rule: PhaseRule, rate: f64, window: f64) -> Result<Self, String> {
        if !(rate.is_finite() && rate >= 0.0) {
            return Err(format!(
                "phase adaptation rate {rate} rad/s: expected a finite rate >= 0"
            ));
        }
        if !(window.is_finite() && window > 0.0) {
            return Err(format!(
                "phase adaptation window {window} s: expected a finite time > 0"
            ));
        }
        Ok(Self {
            rule,
            rate,
            window,
            memory: WorkHarmonics::default(),
        })
    }

    /// The rule.
    pub fn rule(&self) -> PhaseRule {
        self.rule
    }

    /// The windowed work of the past steps (the W the gradient rule descends).
    pub fn memory(&self) -> WorkHarmonics {
        self.memory
    }

    /// The new phase after a step of `dt` \[s\] that did the work `step` (as a function of the
    /// phase), from the phase `phi` \[rad\] the step ran with. The window first forgets
    /// `e^{−dt/window}` of its past, then takes the step in.
    pub fn update(&mut self, phi: f64, step: &WorkHarmonics, dt: f64) -> f64 {
        self.memory = self.memory.scaled((-dt / self.window).exp()).add(step);
        match self.rule {
            PhaseRule::Gradient => gradient_flow(phi, &self.memory, self.rate, dt),
            PhaseRule::Paper => paper_update(phi, step.work(phi), step.slope(phi)),
        }
    }
}

/// The name of the load-dependent rule ([`LoadAdaptation`]) in a scenario or FMU parameter.
pub const LOAD_RULE: &str = "load";

/// Harmonics kept by a [`PowerProfile`] at most.
pub const PROFILE_HARMONICS: usize = 32;

/// A power profile `P₀(ψ) = a₀ + Σ_{k=1}^{K} (a_k cos kψ + b_k sin kψ)` \[W\] over the beat
/// phase ψ \[rad\]: the trigonometric interpolant of samples taken uniformly over one cycle,
/// truncated to [`PROFILE_HARMONICS`]. 2π periodic by construction (serde).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PowerProfile {
    /// `a₀, a₁, b₁, a₂, b₂, …` \[W\].
    coefficients: Vec<f64>,
}

impl PowerProfile {
    /// The profile through `samples[j] = P₀(2π j / n)` \[W\], `n = samples.len() ≥ 3`: its
    /// discrete Fourier coefficients up to `min(PROFILE_HARMONICS, (n − 1) / 2)`. The mean
    /// must be positive (the motors do work over a beat).
    pub fn from_samples(samples: &[f64]) -> Result<Self, String> {
        let n = samples.len();
        if n < 3 {
            return Err(format!(
                "power profile from {n} samples: expected at least 3 over a cycle"
            ));
        }
        if let Some(bad) = samples.iter().find(|p| !p.is_finite()) {
            return Err(format!(
                "power profile sample {bad} W: expected finite powers"
            ));
        }
        let harmonics = PROFILE_HARMONICS.min((n - 1) / 2);
        let mut coefficients = Vec::with_capacity(2 * harmonics + 1);
        coefficients.push(samples.iter().sum::<f64>() / n as f64);
        for k in 1..=harmonics {
            let (mut a, mut b) = (0.0, 0.0);
            for (j, p) in samples.iter().enumerate() {
                // the angle reduced to one turn before the product, so that it stays exact
                let x = std::f64::consts::TAU * ((j * k) % n) as f64 / n as f64;
                let (s, c) = x.sin_cos();
                a += p * c;
                b += p * s;
            }
            coefficients.push(2.0 * a / n as f64);
            coefficients.push(2.0 * b / n as f64);
        }
        if coefficients[0].partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(format!(
                "power profile of mean {} W: expected a positive mean power",
                coefficients[0]
            ));
        }
        Ok(Self { coefficients })
    }

    /// The mean power over a cycle, `P̄₀ = a₀` \[W\].
    pub fn mean(&self) -> f64 {
        self.coefficients[0]
    }

    /// The number of harmonics K.
    pub fn harmonics(&self) -> usize {
        (self.coefficients.len() - 1) / 2
    }

    /// `P₀(ψ)` \[W\].
    pub fn power(&self, psi: f64) -> f64 {
        // cos kψ, sin kψ by the rotation recurrence from the one-turn-reduced angle
        let (s1, c1) = psi.rem_euclid(std::f64::consts::TAU).sin_cos();
        let (mut s, mut c) = (0.0, 1.0);
        let mut p = self.coefficients[0];
        for ab in self.coefficients[1..].chunks_exact(2) {
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
            p += ab[0] * c + ab[1] * s;
        }
        p
    }
}

/// The load-dependent phase rule `"load"` of one cilium (serde, so that it travels in an FMU
/// state): the beat phase ψ = ω t − φ advances at `ω (1 − λ (P − P₀(ψ)) / P̄₀)`, so the phase
/// offset φ of the forcing moves at
///
/// `dφ/dt = rate · clamp((P − P₀(ψ)) / P̄₀, −1, 1)`, `rate = λ ω` \[rad/s\],
///
/// with P the active power the cilium does now and [`PowerProfile`] P₀ the power of the
/// isolated cilium at the same beat phase. Where the cilium beats as it would alone
/// (`P = P₀(ψ)`) the phase speed is ω, at any φ: no phase is preferred, φ = 0 included. The
/// clamp bounds |dφ/dt| by `rate` (it acts only on start transients). The rule waits
/// `settle` \[s\] after the start (the transient from rest is not the load of a neighbour).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadAdaptation {
    /// `λ ω` \[rad/s\].
    rate: f64,
    /// The isolated cilium's power over the beat phase.
    reference: PowerProfile,
    /// The time from which the rule acts \[s\].
    from: f64,
}

impl LoadAdaptation {
    /// The rule with `rate = λ ω` \[rad/s\] and the isolated power profile `reference`,
    /// acting from the time `from` \[s\] on.
    pub fn new(rate: f64, reference: PowerProfile, from: f64) -> Result<Self, String> {
        if !(rate.is_finite() && rate >= 0.0) {
            return Err(format!(
                "phase adaptation rate {rate} rad/s: expected a finite rate >= 0"
            ));
        }
        if !from.is_finite() {
            return Err(format!("load rule start {from} s: expected a finite time"));
        }
        Ok(Self {
            rate,
            reference,
            from,
        })
    }

    /// The isolated cilium's power profile.
    pub fn reference(&self) -> &PowerProfile {
        &self.reference
    }

    /// `dφ/dt` \[rad/s\] at the beat phase `psi` \[rad\] and active power `power` \[W\].
    pub fn rate_of_change(&self, psi: f64, power: f64) -> f64 {
        let excess = (power - self.reference.power(psi)) / self.reference.mean();
        self.rate * excess.clamp(-1.0, 1.0)
    }

    /// The new phase offset after a step of `dt` \[s\] that ended at `time` \[s\] with the
    /// beat phase `psi` \[rad\] and the active power `power` \[W\], from the offset `phi`
    /// \[rad\] the step ran with (explicit in the step, continuous, not wrapped).
    pub fn update(&self, phi: f64, psi: f64, power: f64, time: f64, dt: f64) -> f64 {
        if time <= self.from || !power.is_finite() {
            return phi;
        }
        phi + dt * self.rate_of_change(psi, power)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    fn cases() -> Vec<WorkHarmonics> {
        [
            (1.0, 0.0),
            (-2.0, 0.5),
            (0.3, -1.7),
            (-0.4, -0.9),
            (0.0, 2.0),
        ]
        .into_iter()
        .map(|(alpha, beta)| WorkHarmonics { alpha, beta })
        .collect()
    }

    #[test]
    fn minimiser_is_the_minimum_of_w() {
        for w in cases() {
            let m = w.minimiser().unwrap();
            // the closed form: W(φ*) = −A, W'(φ*) = 0
            assert!((w.work(m) + w.amplitude()).abs() < 1e-15 * w.amplitude().max(1.0));
            assert!(w.slope(m).abs() < 1e-15 * w.amplitude().max(1.0));
            // and a brute-force scan finds nothing lower
            let scan = (0..100_000)
                .map(|k| w.work(k as f64 * TAU / 100_000.0))
                .fold(f64::INFINITY, f64::min);
            assert!(w.work(m) <= scan);
            assert!(scan - w.work(m) < 1e-8 * w.amplitude());
        }
        assert_eq!(WorkHarmonics::default().minimiser(), None);
    }

    #[test]
    fn harmonics_from_value_and_slope_round_trip() {
        for w in cases() {
            for phi in [0.0, 0.7, -2.5, 11.0] {
                let back = WorkHarmonics::from_value_and_slope(phi, w.work(phi), w.slope(phi));
                assert!((back.alpha - w.alpha).abs() < 1e-14);
                assert!((back.beta - w.beta).abs() < 1e-14);
            }
        }
        // the slope is the derivative
        let (w, phi, h) = (cases()[2], 0.4, 1e-6);
        let fd = (w.work(phi + h) - w.work(phi - h)) / (2.0 * h);
        assert!((fd - w.slope(phi)).abs() < 1e-9);
    }

    #[test]
    fn gradient_flow_is_the_exact_solution_and_reaches_the_minimum() {
        let (rate, dt) = (3.0, 0.01);
        for w in cases() {
            let target = w.minimiser().unwrap();
            for phi0 in [0.0, 1.0, -2.0, 5.0] {
                // one step of dt against many small RK4 steps of the ODE
                let f = |p: f64| -rate * w.slope(p) / w.amplitude();
                let mut p = phi0;
                let n = 1000;
                let h = dt / n as f64;
                for _ in 0..n {
                    let k1 = f(p);
                    let k2 = f(p + 0.5 * h * k1);
                    let k3 = f(p + 0.5 * h * k2);
                    let k4 = f(p + h * k3);
                    p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                }
                let exact = gradient_flow(phi0, &w, rate, dt);
                assert!((exact - p).abs() < 1e-13, "{exact} vs RK4 {p}");
                // the rate limit: |Δφ| ≤ rate dt
                assert!((exact - phi0).abs() <= rate * dt * (1.0 + 1e-12));
                // long times: the minimum, to the closed-form decay tan(u/2) ∝ e^{−rt}
                let late = gradient_flow(phi0, &w, rate, 10.0);
                let u0 = wrap(phi0 - target);
                let expected = 2.0 * ((0.5 * u0).tan() * (-30.0_f64).exp()).atan();
                assert!((wrap(late - target) - expected).abs() < 1e-15);
                // (the maximum, u₀ = π, is the flow's other, unstable, fixed point)
                if u0.abs() < PI - 1e-3 {
                    assert!(wrap(late - target).abs() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn gradient_flow_is_periodic_and_has_no_fixed_point_at_zero() {
        let w = WorkHarmonics {
            alpha: 0.8,
            beta: 0.3,
        };
        for phi in [0.0, 0.5, -3.0] {
            for k in [-2.0, 1.0, 5.0] {
                let shifted = gradient_flow(phi + k * TAU, &w, 2.0, 0.1) - k * TAU;
                assert!((shifted - gradient_flow(phi, &w, 2.0, 0.1)).abs() < 1e-12);
            }
        }
        // φ = 0 moves unless W' (0) = 0 ...
        assert!(gradient_flow(0.0, &w, 2.0, 0.1) != 0.0);
        // ... and the only fixed points are the stationary points of W
        let target = w.minimiser().unwrap();
        assert!((gradient_flow(target, &w, 2.0, 0.1) - target).abs() < 1e-15);
        // the paper's rule keeps φ = 0 whatever W is
        assert_eq!(paper_update(0.0, w.work(0.0), w.slope(0.0)), 0.0);
        // and is not periodic
        let (p1, p2) = (0.5, 0.5 + TAU);
        assert!(
            (paper_update(p1, w.work(p1), w.slope(p1)) + TAU
                - paper_update(p2, w.work(p2), w.slope(p2)))
            .abs()
                > 0.1
        );
    }

    #[test]
    fn paper_update_minimises_the_parabola_through_the_origin() {
        // W = c φ² + b φ: the update is the minimiser −b/(2c) from any φ
        let (c, b) = (3.0, -1.2);
        for phi in [0.4, -1.0, 2.0] {
            let next = paper_update(phi, c * phi * phi + b * phi, 2.0 * c * phi + b);
            assert!((next + b / (2.0 * c)).abs() < 1e-14);
        }
        assert_eq!(paper_update(0.7, 2.0, 0.0), 0.7);
    }

    #[test]
    fn adaptation_windows_the_work_and_bounds_the_rate() {
        let mut a = PhaseAdaptation::new(PhaseRule::Gradient, 2.0, 0.5).unwrap();
        let step = WorkHarmonics {
            alpha: 1.0,
            beta: 0.0,
        };
        // minimum of α cos φ at π; from φ = 0.1 the phase rises towards it at most 2 rad/s
        let mut phi = 0.1;
        let mut memory = WorkHarmonics::default();
        for _ in 0..100 {
            let next = a.update(phi, &step, 0.01);
            memory = memory.scaled((-0.02_f64).exp()).add(&step);
            assert!(next > phi && next - phi <= 0.02 * (1.0 + 1e-12));
            phi = next;
        }
        assert!((a.memory().alpha - memory.alpha).abs() < 1e-12);
        // the window keeps W's direction, so the closed form of the flow holds: from the
        // neighbourhood of the maximum the phase leaves slowly, tan(u/2) = tan(u₀/2) e^{−rt}
        let expected = PI + 2.0 * ((0.5 * (0.1 - PI)).tan() * (-2.0_f64).exp()).atan();
        assert!((phi - expected).abs() < 1e-12, "{phi} vs {expected}");
        let mut p = PhaseAdaptation::new(PhaseRule::Paper, 2.0, 0.5).unwrap();
        let w = WorkHarmonics {
            alpha: 0.2,
            beta: 1.0,
        };
        assert_eq!(
            p.update(0.3, &w, 0.01),
            paper_update(0.3, w.work(0.3), w.slope(0.3))
        );
        assert!(PhaseAdaptation::new(PhaseRule::Gradient, -1.0, 0.5).is_err());
        assert!(PhaseAdaptation::new(PhaseRule::Gradient, 1.0, 0.0).is_err());
        assert_eq!(PhaseRule::from_name("paper"), Ok(PhaseRule::Paper));
        assert!(
            PhaseRule::from_name("papr")
                .unwrap_err()
                .contains("\"gradient\"")
        );
    }

    /// A trigonometric polynomial of 3 harmonics, positive mean.
    fn poly(psi: f64) -> f64 {
        2.0 + 0.8 * psi.cos() - 0.3 * psi.sin() + 0.5 * (2.0 * psi).cos() + 0.1 * (3.0 * psi).sin()
    }

    #[test]
    fn power_profile_interpolates_a_trigonometric_polynomial_exactly() {
        for n in [7, 64, 200, 401] {
            let samples: Vec<f64> = (0..n).map(|j| poly(TAU * j as f64 / n as f64)).collect();
            let p = PowerProfile::from_samples(&samples).unwrap();
            assert_eq!(p.harmonics(), PROFILE_HARMONICS.min((n - 1) / 2));
            assert!((p.mean() - 2.0).abs() < 1e-14);
            for psi in [0.0, 0.3, -2.0, 7.5, 1e3] {
                assert!((p.power(psi) - poly(psi)).abs() < 1e-13, "n {n}, psi {psi}");
                // 2π periodic
                assert!((p.power(psi + 3.0 * TAU) - p.power(psi)).abs() < 1e-12);
            }
        }
        assert!(PowerProfile::from_samples(&[1.0, 2.0]).is_err());
        assert!(
            PowerProfile::from_samples(&[1.0, f64::NAN, 2.0])
                .unwrap_err()
                .contains("NaN")
        );
        assert!(
            PowerProfile::from_samples(&[-1.0, 0.5, 0.2])
                .unwrap_err()
                .contains("positive mean")
        );
    }

    #[test]
    fn load_rule_is_periodic_prefers_no_phase_and_is_rate_limited() {
        let n = 200;
        let samples: Vec<f64> = (0..n).map(|j| poly(TAU * j as f64 / n as f64)).collect();
        let reference = PowerProfile::from_samples(&samples).unwrap();
        let rate = 4.0;
        let rule = LoadAdaptation::new(rate, reference, 0.5).unwrap();
        let dt = 1e-3;
        // the isolated beat (P = P₀(ψ)) keeps every phase, φ = 0 and any other
        for phi in [0.0, 0.4, -2.0, 10.0] {
            for psi in [0.0, 1.0, -3.0, 20.0] {
                let next = rule.update(phi, psi, poly(psi), 1.0, dt);
                assert!((next - phi).abs() < 1e-15 * rate, "phi {phi}, psi {psi}");
            }
        }
        // more power than alone slows the beat (φ grows), less speeds it up, linearly in λ
        let (psi, extra) = (0.7, 0.1);
        let up = rule.update(0.0, psi, poly(psi) + extra, 1.0, dt);
        let down = rule.update(0.0, psi, poly(psi) - extra, 1.0, dt);
        assert!((up - rate * dt * extra / 2.0).abs() < 1e-15);
        assert!((down + rate * dt * extra / 2.0).abs() < 1e-15);
        // the same at φ = 0 as anywhere: no fixed point at 0, the rule does not see φ
        assert!((rule.update(3.0, psi, poly(psi) + extra, 1.0, dt) - 3.0 - up).abs() < 1e-15);
        // 2π periodic in ψ
        let shifted = rule.update(0.0, psi + 4.0 * TAU, poly(psi) + extra, 1.0, dt);
        assert!((shifted - up).abs() < 1e-15);
        // |Δφ| ≤ rate dt whatever the power
        for power in [-1e3, 0.0, 1e3] {
            assert!(rule.update(0.0, psi, power, 1.0, dt).abs() <= rate * dt);
        }
        // nothing before the start, nor from a non-finite power
        assert_eq!(rule.update(0.2, psi, 50.0, 0.5, dt), 0.2);
        assert_eq!(rule.update(0.2, psi, f64::NAN, 1.0, dt), 0.2);
        let reference = rule.reference().clone();
        assert!(LoadAdaptation::new(-1.0, reference.clone(), 0.0).is_err());
        assert!(LoadAdaptation::new(1.0, reference, f64::NAN).is_err());
        assert!(
            PhaseRule::from_name(LOAD_RULE)
                .unwrap_err()
                .contains("Filament FMU only")
        );
    }
}
