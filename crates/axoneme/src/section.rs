//! Beam section rigidities in SI and the residual bending flexibility correction (Appendix A).

use crate::element::planar_beam::BeamRigidities;
use crate::error::{Result, non_negative, positive};
use crate::units;
use serde::{Deserialize, Serialize};

/// How the shear rigidity of the two-node, one-point-integrated Timoshenko element is set to
/// remove shear locking (Section 3.2.3, Appendix A, MacNeal's residual bending flexibility).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShearCorrection {
    /// Appendix A as printed: `GA₀ <- 12 EI₀/L₀²` (the element then bends exactly like an
    /// Euler-Bernoulli beam under linear moment; the physical shear flexibility is dropped).
    PaperSubstitution,
    /// Residual bending flexibility in series with the physical shear flexibility:
    /// `1/GA_eff = 1/(κGA) + L₀²/(12 EI)`. Reduces to the paper's substitution for slender
    /// beams (κGA ≫ 12EI/L₀², the case of microtubules) and makes the element exact for a
    /// cantilever tip load, `δ = PL³/3EI + PL/κGA`.
    ResidualBendingFlexibility,
    /// No correction, `GA_eff = κGA` (locks in bending; kept to show why the correction exists).
    None,
}

/// Rigidities of a beam cross-section, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamSection {
    /// Axial rigidity `EA` (N).
    pub axial_rigidity: f64,
    /// Shear rigidity `κGA` including the shear coefficient κ (N).
    pub shear_rigidity: f64,
    /// Torsional rigidity `GJ` (N·m²).
    pub torsional_rigidity: f64,
    /// Bending rigidity `EI`, equal about both transverse axes (N·m²).
    pub bending_rigidity: f64,
}

impl BeamSection {
    /// Section of a circular tube (annulus of outer/inner diameters `d_out`, `d_in`, m) of
    /// bending rigidity `ei` (N·m²), Poisson ratio `nu` and shear coefficient `kappa`:
    /// `E = EI/I`, `G = E/2(1+ν)`, `J = 2I`.
    pub fn tube(d_out: f64, d_in: f64, ei: f64, nu: f64, kappa: f64) -> Result<Self> {
        positive("microtubule_outer_diameter", d_out)?;
        non_negative("microtubule_inner_diameter", d_in)?;
        if d_in >= d_out {
            return Err(crate::AxonemeError::InvalidParameter {
                name: "microtubule_inner_diameter",
                value: d_in,
                reason: "must be smaller than the outer diameter",
            });
        }
        positive("bending_stiffness", ei)?;
        positive("shear_coefficient", kappa)?;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(crate::AxonemeError::InvalidParameter {
                name: "poisson_ratio",
                value: nu,
                reason: "must lie in (-1, 0.5)",
            });
        }
        let pi = std::f64::consts::PI;
        let area = pi / 4.0 * (d_out.powi(2) - d_in.powi(2));
        let inertia = pi / 64.0 * (d_out.powi(4) - d_in.powi(4));
        let e = ei / inertia;
        let g = e / (2.0 * (1.0 + nu));
        Ok(BeamSection {
            axial_rigidity: e * area,
            shear_rigidity: kappa * g * area,
            torsional_rigidity: g * 2.0 * inertia,
            bending_rigidity: ei,
        })
    }

    /// Validate all rigidities.
    pub fn validate(&self) -> Result<()> {
        positive("axial_rigidity", self.axial_rigidity)?;
        positive("shear_rigidity", self.shear_rigidity)?;
        positive("torsional_rigidity", self.torsional_rigidity)?;
        positive("bending_rigidity", self.bending_rigidity)?;
        Ok(())
    }

    /// Element rigidities (internal units) for an element of reference length `length` (m).
    pub(crate) fn rigidities(&self, length: f64, correction: ShearCorrection) -> BeamRigidities {
        let ei = self.bending_rigidity;
        let ga = match correction {
            ShearCorrection::PaperSubstitution => 12.0 * ei / (length * length),
            ShearCorrection::ResidualBendingFlexibility => {
                1.0 / (1.0 / self.shear_rigidity + length * length / (12.0 * ei))
            }
            ShearCorrection::None => self.shear_rigidity,
        };
        BeamRigidities {
            ea: self.axial_rigidity / units::FORCE,
            ga: ga / units::FORCE,
            gj: self.torsional_rigidity / units::FLEXURAL,
            ei: ei / units::FLEXURAL,
        }
    }
}
