//! Configuration of the axoneme model: every physical parameter with its unit, the paper's
//! value and where the paper defines it. Values the paper does not give are marked
//! *assumption* with the reasoning.
//!
//! There is no `Default`: [`AxonemeConfig::paper`] is the paper's parameter set, and a scenario
//! file (serde, unknown keys rejected) fills any field it omits from that set.

use crate::error::{AxonemeError, Result, non_negative, positive};
use crate::section::ShearCorrection;
use serde::{Deserialize, Serialize};

/// Cross-section geometry and length (Table 1, Section 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default = "Geometry::paper")]
pub struct Geometry {
    /// Cilium (membrane) diameter `D` (m); Table 1: 225 nm.
    pub cilium_diameter: f64,
    /// Cilium length `L` (m); Table 1: 7000 nm.
    pub length: f64,
    /// Microtubule exterior diameter `D₁` (m); Table 1: 25 nm.
    pub microtubule_outer_diameter: f64,
    /// Microtubule interior diameter `D₂` (m); Table 1: 14 nm.
    pub microtubule_inner_diameter: f64,
    /// Diameter of the circle through the nine doublet centres `D₀` (m); Table 1: 170 nm.
    pub doublet_circle_diameter: f64,
    /// Centre distance of the two central-pair microtubules (m). *Assumption*: 30 nm (not in
    /// Table 1; two 25 nm tubules side by side with a 5 nm gap). The pair lies along z, normal
    /// to the beat plane.
    pub central_pair_separation: f64,
    /// Diameter of the central sheath (m). *Assumption*: 80 nm (not in Table 1; encloses the
    /// central pair, leaving 45 nm radial spokes to the doublet circle).
    pub central_sheath_diameter: f64,
}

impl Geometry {
    /// Table 1 of the paper, plus the two assumptions documented on the fields.
    pub fn paper() -> Self {
        Geometry {
            cilium_diameter: 225e-9,
            length: 7000e-9,
            microtubule_outer_diameter: 25e-9,
            microtubule_inner_diameter: 14e-9,
            doublet_circle_diameter: 170e-9,
            central_pair_separation: 30e-9,
            central_sheath_diameter: 80e-9,
        }
    }
}

/// Microtubule material (Section 3.1.1, Section 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default = "Microtubule::paper")]
pub struct Microtubule {
    /// Flexural rigidity `EI` of one microtubule (N·m²); Section 5: 1.0e-24 (measured range
    /// 1e-24 to 1e-23, Section 3.1.1). `E` follows from `EI` and the annulus of Table 1.
    pub bending_stiffness: f64,
    /// Poisson ratio ν (-), giving `G = E/2(1+ν)`. *Assumption*: 0.3 (isotropic material,
    /// Section 3.1.1; the shear flexibility is negligible for slender microtubules).
    pub poisson_ratio: f64,
    /// Shear coefficient κ of the thin-walled tube (-). *Assumption*: 0.5 (thin circular tube).
    pub shear_coefficient: f64,
    /// Mass density for the lumped mass of eq. 17 (kg/m³). *Assumption*: 1000 (water-like;
    /// gives about 1e-19 kg per node at n_B = 20).
    pub density: f64,
}

impl Microtubule {
    /// The paper's values (Section 5) and the assumptions documented on the fields.
    pub fn paper() -> Self {
        Microtubule {
            bending_stiffness: 1.0e-24,
            poisson_ratio: 0.3,
            shear_coefficient: 0.5,
            density: 1000.0,
        }
    }
}

/// Discrete links, placed every `spacing` along the microtubules (Sections 3.1.2, 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default = "Links::paper")]
pub struct Links {
    /// Axial spacing of the links (m); Section 5: 87.5 nm.
    pub spacing: f64,
    /// Nexin link stiffness between adjacent doublets (N/m); Section 3.1.2: 2 pN/nm, measured
    /// under longitudinal shearing. Used both for the axial spring between the doublets and
    /// for the sliding link resisting their relative longitudinal shear.
    pub nexin: f64,
    /// Radial spoke stiffness, A tubule to central sheath (N/m); Section 3.1.2: 10 pN/nm.
    pub radial_spoke: f64,
    /// Doublet-membrane link stiffness (N/m); Section 3.1.2: 200 pN/nm, "almost rigidly":
    /// an isotropic tie to the point the doublet's section carries
    /// ([`crate::element::tie::Tie`]).
    pub membrane_link: f64,
    /// Central sheath to central-pair link stiffness (N/m), one link from every sheath node to
    /// each central microtubule. *Assumption*: 10 pN/nm (Section 3.1.4: the sheath proteins
    /// resemble nexin and spokes).
    pub central_pair_link: f64,
}

impl Links {
    /// The paper's values (Sections 3.1.2, 5) and the assumption documented on the fields.
    pub fn paper() -> Self {
        Links {
            spacing: 87.5e-9,
            nexin: 2e-3,
            radial_spoke: 10e-3,
            membrane_link: 200e-3,
            central_pair_link: 10e-3,
        }
    }
}

/// Elastic surfaces: the cilium membrane and the central sheath (Section 3.1.4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default = "Surfaces::paper")]
pub struct Surfaces {
    /// Membrane surface extensional stiffness γ (N/m); Section 3.1.4: 0.5 pN/nm.
    pub membrane: f64,
    /// Central sheath surface stiffness γ (N/m); Section 3.1.4: 1 pN/nm.
    pub central_sheath: f64,
    /// Areal mass density of membrane and sheath for the lumped mass (kg/m²). *Assumption*:
    /// 5e-6 (a 5 nm bilayer of density 1000 kg/m³).
    pub areal_density: f64,
}

impl Surfaces {
    /// The paper's values (Section 3.1.4) and the assumption documented on the fields.
    pub fn paper() -> Self {
        Surfaces {
            membrane: 0.5e-3,
            central_sheath: 1e-3,
            areal_density: 5e-6,
        }
    }
}

/// Complete configuration of one axoneme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default = "AxonemeConfig::paper")]
pub struct AxonemeConfig {
    /// Beam elements per microtubule n_B (-); Section 5: 20 (220 beams per cilium).
    pub elements_per_microtubule: usize,
    /// Geometry (Table 1).
    pub geometry: Geometry,
    /// Microtubule material.
    pub microtubule: Microtubule,
    /// Discrete links.
    pub links: Links,
    /// Membrane and central sheath.
    pub surfaces: Surfaces,
    /// Shear-locking treatment of the beams (Appendix A); paper: residual bending flexibility.
    pub shear_correction: ShearCorrection,
}

impl AxonemeConfig {
    /// The paper's parameter set.
    pub fn paper() -> Self {
        AxonemeConfig {
            elements_per_microtubule: 20,
            geometry: Geometry::paper(),
            microtubule: Microtubule::paper(),
            links: Links::paper(),
            surfaces: Surfaces::paper(),
            shear_correction: ShearCorrection::ResidualBendingFlexibility,
        }
    }

    /// Check every field; the error names the first offending one.
    pub fn validate(&self) -> Result<()> {
        if self.elements_per_microtubule == 0 {
            return Err(AxonemeError::InvalidParameter {
                name: "elements_per_microtubule",
                value: 0.0,
                reason: "must be >= 1",
            });
        }
        let g = &self.geometry;
        positive("length", g.length)?;
        positive("cilium_diameter", g.cilium_diameter)?;
        positive("doublet_circle_diameter", g.doublet_circle_diameter)?;
        positive("central_sheath_diameter", g.central_sheath_diameter)?;
        positive("central_pair_separation", g.central_pair_separation)?;
        positive("microtubule_outer_diameter", g.microtubule_outer_diameter)?;
        non_negative("microtubule_inner_diameter", g.microtubule_inner_diameter)?;
        if g.doublet_circle_diameter >= g.cilium_diameter {
            return Err(AxonemeError::InvalidParameter {
                name: "doublet_circle_diameter",
                value: g.doublet_circle_diameter,
                reason: "must be smaller than cilium_diameter",
            });
        }
        if g.central_sheath_diameter >= g.doublet_circle_diameter
            || g.central_pair_separation >= g.central_sheath_diameter
        {
            return Err(AxonemeError::InvalidParameter {
                name: "central_sheath_diameter",
                value: g.central_sheath_diameter,
                reason: "need central_pair_separation < central_sheath_diameter < doublet_circle_diameter",
            });
        }
        let m = &self.microtubule;
        positive("bending_stiffness", m.bending_stiffness)?;
        positive("density", m.density)?;
        let l = &self.links;
        positive("spacing", l.spacing)?;
        if l.spacing > g.length {
            return Err(AxonemeError::InvalidParameter {
                name: "spacing",
                value: l.spacing,
                reason: "must not exceed the length",
            });
        }
        positive("nexin", l.nexin)?;
        positive("radial_spoke", l.radial_spoke)?;
        positive("membrane_link", l.membrane_link)?;
        positive("central_pair_link", l.central_pair_link)?;
        let s = &self.surfaces;
        positive("membrane", s.membrane)?;
        positive("central_sheath", s.central_sheath)?;
        positive("areal_density", s.areal_density)?;
        Ok(())
    }
}

/// One travelling dynein wave, eq. 12:
/// `F^(m)(s, t) = p^(m)(s) cos(k^(m) s - ω t + φ^(m))`, force per unit length between the
/// A tubule of doublet m and the B tubule of doublet m+1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DyneinWave {
    /// Spline coefficients `a^(m)`: amplitude `p^(m)` at the n_B + 1 beam nodes, base first
    /// (N/m, force per unit length; positive pushes doublet m+1 towards the tip).
    pub amplitude: Vec<f64>,
    /// Wavenumber `k^(m)` (rad/m).
    pub wavenumber: f64,
    /// Phase `φ^(m)` (rad); zero for the single-cilium analysis (Section 3.4).
    pub phase: f64,
}

/// How the stroke forcing spreads its bend force over the nine pairs ([`crate::stroke`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PairActivity {
    /// `F^(m) = w_m f`: half the motors push doublet m+1 towards the base, which dyneins do
    /// not do.
    Signed,
    /// The motors only push doublet m+1 towards the tip: the pairs on the side that `f`
    /// selects carry `2 w_m f`, the others none, and pair 4 cancels the out-of-plane moment.
    Switching,
}

/// The stroke forcing ([`crate::stroke`]): a bend force with a time mean and harmonics
/// 1 to H of the beat phase `τ = ωt - φ`,
/// `f(s, τ) = c₀(s) + Σₙ [cₙ(s) cos nτ + sₙ(s) sin nτ]`, spread over the pairs by `activity`.
/// Each profile is given at the n_B + 1 beam nodes, base first (N/m, force per unit length),
/// a natural cubic spline between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrokeForcing {
    /// How the pairs carry `f`.
    pub activity: PairActivity,
    /// The time mean `c₀(s)` (N/m).
    pub mean: Vec<f64>,
    /// `cₙ(s)` of harmonics n = 1..H (N/m).
    pub cosine: Vec<Vec<f64>>,
    /// `sₙ(s)` of harmonics n = 1..H (N/m), as many as `cosine`.
    pub sine: Vec<Vec<f64>>,
}

/// Dynein forcing of all nine doublet pairs (Section 3.4): the paper's eq. 12 (`waves`) plus,
/// where given, the stroke forcing (`stroke`, which the paper does not have). Without
/// `stroke` the forcing is eq. 12 exactly as the paper writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DyneinForcing {
    /// Beat angular frequency ω (rad/s).
    pub angular_frequency: f64,
    /// The nine waves of eq. 12, pair m = A of doublet m to B of doublet m+1 (mod 9).
    pub waves: Vec<DyneinWave>,
    /// The stroke forcing, added to eq. 12 (none: eq. 12 alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke: Option<StrokeForcing>,
}

impl DyneinForcing {
    /// No dynein force (nine zero waves on `nodes` = n_B + 1 nodes).
    pub fn off(nodes: usize) -> Self {
        DyneinForcing {
            angular_frequency: 0.0,
            waves: (0..9)
                .map(|_| DyneinWave {
                    amplitude: vec![0.0; nodes],
                    wavenumber: 0.0,
                    phase: 0.0,
                })
                .collect(),
            stroke: None,
        }
    }
}
