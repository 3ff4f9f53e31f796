//! Configuration of the filament structure model (serde, `deny_unknown_fields`).
//!
//! All quantities are SI. No struct here implements `Default`: a physical parameter has no
//! neutral value. [`FilamentConfig::airway`] builds the documented airway-cilium preset whose
//! every value is cited below; scenario files state every field explicitly.

use serde::{Deserialize, Serialize};

use crate::error::FilamentError;

/// Cilium length from Table 1 of the paper (7000 nm) \[m\].
pub const PAPER_CILIUM_LENGTH: f64 = 7.0e-6;
/// Cilium radius, half the diameter D = 225 nm of Table 1 \[m\].
pub const PAPER_CILIUM_RADIUS: f64 = 112.5e-9;
/// Flexural rigidity of one microtubule used in the paper's Section 5, EI = 1.0e-24 N m².
pub const PAPER_MICROTUBULE_EI: f64 = 1.0e-24;
/// Microtubules of a 9+2 axoneme: 9 doublets (18 tubules, A and B) plus the central pair.
pub const AXONEME_MICROTUBULES: usize = 20;
/// Human tracheal/bronchial beat frequency, about 14 Hz (shared/reference/fulford-blake-beat.md,
/// "Measured scales for human airways") \[Hz\].
pub const AIRWAY_BEAT_FREQUENCY: f64 = 14.0;

/// Geometry and material of one elastic cilium (a clamped, inextensible Kirchhoff rod).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilamentParams {
    /// Cilium length L \[m\]. Airway preset: `7.0e-6` m (paper Table 1).
    pub length: f64,
    /// Cilium radius a \[m\]; sets the lumped mass (and, on the fluid side, the drag).
    /// Airway preset: `112.5e-9` m (paper Table 1, D = 225 nm).
    pub radius: f64,
    /// Effective bending rigidity EI of the whole axoneme \[N m²\].
    /// Airway preset: `2.0e-23` N m² = 20 microtubules x 1.0e-24 N m² (paper Section 5's
    /// microtubule value), i.e. the rigidities of the 9 doublets and the central pair added
    /// as if the tubules slid freely (no nexin shear stiffness). Measured axonemes are stiffer
    /// when the tubules are cross-linked; the value is a parameter for that reason.
    pub bending_rigidity: f64,
    /// Mass density of the cilium \[kg/m³\], used only for the lumped node masses that keep the
    /// step well posed when no resistance is passed. Airway preset: `1000.0` kg/m³ (water-like;
    /// an assumption, the paper gives none). Inertia is negligible at these scales (the
    /// inertial time m/zeta is about 1e-8 s).
    pub density: f64,
    /// Number of segments N_s; the centreline has N_s + 1 nodes, base (node 0) to tip.
    /// Airway preset: `20` (21 nodes, the packaging default).
    pub segments: usize,
}

/// Internal active bending moment, the analogue of the paper's dynein force law, eq. (12):
///
/// $$ M_a(s,t) = m_0(s) + m_1(s)\cos(k s - \omega t + \phi), \qquad \omega = 2\pi f, $$
///
/// where $\phi$ is the cilium's phase (a per-cilium value, see
/// [`crate::FilamentState::new`]). The sliding force density of eq. (12) produces such a moment
/// through the doublet spacing; the moment is the reduced model's natural input. The profiles
/// are sampled at equally spaced arc lengths from base to tip and interpolated linearly (the
/// paper uses a cubic spline). The static part $m_0$ makes the beat asymmetric (effective stroke
/// towards +y, recovery stroke close to the wall).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActiveMoment {
    /// Beat frequency f \[Hz\]. Airway preset: `14.0` Hz (human trachea and bronchi, shared
    /// reference file).
    pub frequency: f64,
    /// Wavenumber k of the travelling moment wave \[rad/m\]; positive travels base to tip.
    pub wavenumber: f64,
    /// Oscillating amplitude profile m_1(s) \[N m\], at least 2 samples, s = 0 .. L evenly.
    pub amplitude: Vec<f64>,
    /// Static profile m_0(s) \[N m\], at least 2 samples, s = 0 .. L evenly.
    pub mean: Vec<f64>,
}

/// Tunables of the implicit integrator (one struct, rapier's `IntegrationParameters` style).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegrationParameters {
    /// Newton stops when the max-norm of the angle increment is below this \[rad\]. Preset `1e-11`.
    pub newton_tolerance: f64,
    /// Newton iteration limit per step. Preset `30`.
    pub max_newton_iterations: usize,
    /// A node speed above this is reported as blow-up \[m/s\]. Preset `1.0` m/s, about 1000 times
    /// the tip speed of the airway beat (2 pi f L = 6e-4 m/s).
    pub max_node_speed: f64,
    /// Rotate each node's resistance tensor R, inside the implicit solve, from the orientation
    /// it was evaluated at to the node's tangent at the end of the step, R(theta) = Q R Q^T.
    /// The orientation is R's own principal axis nearest the node tangent at the start of the
    /// step, so an R from the start of the step (one Gauss-Seidel pass) is rotated by the
    /// tangent's rotation over the step and an R already evaluated at the end of the step
    /// (strong coupling iterating with rollback) is not rotated again. For resistive-force
    /// drag (a tensor of the form zeta_t t t^T + zeta_n (I - t t^T) on a fixed node share)
    /// this makes the lagged R exact and the implicit-resistance coupling as accurate as a
    /// monolithic solve (second order); for other fluids it is the frame-indifferent
    /// extrapolation of their estimate. Preset `true`.
    pub corotate_resistance: bool,
}

/// Everything a filament structure model (or its FMU resource file) needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilamentConfig {
    /// Geometry and material.
    pub filament: FilamentParams,
    /// Active forcing.
    pub active: ActiveMoment,
    /// Integrator tunables.
    pub integration: IntegrationParameters,
}

impl FilamentParams {
    /// The airway cilium of the paper (Table 1, Section 5), as documented on each field.
    pub fn airway() -> Self {
        Self {
            length: PAPER_CILIUM_LENGTH,
            radius: PAPER_CILIUM_RADIUS,
            bending_rigidity: AXONEME_MICROTUBULES as f64 * PAPER_MICROTUBULE_EI,
            density: 1000.0,
            segments: 20,
        }
    }
}

impl IntegrationParameters {
    /// The preset values documented on each field.
    pub fn preset() -> Self {
        Self {
            newton_tolerance: 1e-11,
            max_newton_iterations: 30,
            max_node_speed: 1.0,
            corotate_resistance: true,
        }
    }
}

impl ActiveMoment {
    /// The airway preset beat at 14 Hz: a moment wave of wavelength 4L/3 (k = 1.5 pi / L)
    /// travelling base to tip, amplitude falling linearly from 6 EI/L at the base to 1 EI/L at
    /// the tip, plus a static moment 2 EI/L at the base falling to 0 at the tip, which biases
    /// the beat towards +y. The numbers were chosen, not fitted: with [`RftConfig::airway`]
    /// drag the periodic beat (reached after two cycles) has the tip between 0.25 L and 0.98 L
    /// above the wall, sweeping 0.8 L in y, with the effective stroke (tip moving +y) taking
    /// 39% of the cycle and a positive mean flux along +y; the Fulford-Blake shape in
    /// shared/reference sweeps 1.2 L. The paper's least-squares fit to an observed shape
    /// (Section 3.4) is future work.
    ///
    /// [`RftConfig::airway`]: crate::rft::RftConfig::airway
    pub fn airway(params: &FilamentParams) -> Self {
        let scale = params.bending_rigidity / params.length;
        Self {
            frequency: AIRWAY_BEAT_FREQUENCY,
            wavenumber: 1.5 * std::f64::consts::PI / params.length,
            amplitude: vec![6.0 * scale, 1.0 * scale],
            mean: vec![2.0 * scale, 0.0],
        }
    }

    /// Angular frequency omega = 2 pi f \[rad/s\].
    pub fn angular_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency
    }

    /// The active moment M_a(s, t) \[N m\] at arc length `s` \[m\] for a cilium of length `length`
    /// and phase `phase` \[rad\].
    pub fn moment(&self, s: f64, t: f64, length: f64, phase: f64) -> f64 {
        let arg = self.wavenumber * s - self.angular_frequency() * t + phase;
        sample_linear(&self.mean, s / length)
            + sample_linear(&self.amplitude, s / length) * arg.cos()
    }

    /// The oscillating amplitude m_1(s) \[N m\] at arc length `s` \[m\] of a cilium of length
    /// `length`.
    pub fn amplitude_at(&self, s: f64, length: f64) -> f64 {
        sample_linear(&self.amplitude, s / length)
    }
}

impl FilamentConfig {
    /// The airway preset: [`FilamentParams::airway`], [`ActiveMoment::airway`],
    /// [`IntegrationParameters::preset`].
    pub fn airway() -> Self {
        let filament = FilamentParams::airway();
        let active = ActiveMoment::airway(&filament);
        Self {
            filament,
            active,
            integration: IntegrationParameters::preset(),
        }
    }

    /// Checks every field's range; the error names the field.
    pub fn validate(&self) -> Result<(), FilamentError> {
        let f = &self.filament;
        positive("filament.length", f.length)?;
        positive("filament.radius", f.radius)?;
        positive("filament.bending_rigidity", f.bending_rigidity)?;
        positive("filament.density", f.density)?;
        if f.segments < 2 {
            return Err(FilamentError::InvalidParameter {
                name: "filament.segments",
                value: f.segments as f64,
                reason: "need at least 2 segments",
            });
        }
        if 2.0 * f.radius >= f.length {
            return Err(FilamentError::InvalidParameter {
                name: "filament.radius",
                value: f.radius,
                reason: "a slender filament needs 2 * radius < length",
            });
        }
        let a = &self.active;
        finite_nonneg("active.frequency", a.frequency)?;
        finite("active.wavenumber", a.wavenumber)?;
        for (name, profile) in [("active.amplitude", &a.amplitude), ("active.mean", &a.mean)] {
            if profile.len() < 2 {
                return Err(FilamentError::InvalidParameter {
                    name,
                    value: profile.len() as f64,
                    reason: "a profile needs at least 2 samples (base and tip)",
                });
            }
            for &v in profile {
                finite(name, v)?;
            }
        }
        let i = &self.integration;
        positive("integration.newton_tolerance", i.newton_tolerance)?;
        positive("integration.max_node_speed", i.max_node_speed)?;
        if i.max_newton_iterations == 0 {
            return Err(FilamentError::InvalidParameter {
                name: "integration.max_newton_iterations",
                value: 0.0,
                reason: "need at least one iteration",
            });
        }
        Ok(())
    }
}

/// Linear interpolation of `samples`, evenly spaced on \[0, 1\], at `u` (clamped to \[0, 1\]).
fn sample_linear(samples: &[f64], u: f64) -> f64 {
    let n = samples.len() - 1;
    let x = u.clamp(0.0, 1.0) * n as f64;
    let i = (x.floor() as usize).min(n - 1);
    let w = x - i as f64;
    samples[i] * (1.0 - w) + samples[i + 1] * w
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), FilamentError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(FilamentError::InvalidParameter {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<(), FilamentError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(FilamentError::InvalidParameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}

pub(crate) fn finite_nonneg(name: &'static str, value: f64) -> Result<(), FilamentError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(FilamentError::InvalidParameter {
            name,
            value,
            reason: "must be finite and >= 0",
        })
    }
}
