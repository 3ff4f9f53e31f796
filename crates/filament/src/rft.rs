//! Resistive-force theory (RFT): local slender-body drag on each node of a cilium.
//!
//! The force the fluid exerts on node $i$ of a cilium, integrated over the node's share
//! $\ell_i$ of the centreline (half the adjacent segment lengths), is
//!
//! $$ F_i = -R_i\,\big(v_i - u(r_i)\big), \qquad
//!    R_i = \ell_i\big[\zeta_t\,\hat t_i\hat t_i^{\mathsf T}
//!          + \zeta_n (I - \hat t_i\hat t_i^{\mathsf T})\big], $$
//!
//! with the unit tangent $\hat t_i$ (central difference inside, one-sided at the ends) and the
//! optional background shear $u = (0, \dot\gamma x, 0)$. The model is exactly affine in the
//! node velocities, $F = F^{\text{rest}} - R v$ with $F^{\text{rest}} = R u$, which is what the
//! implicit interface passes to the structure (`docs/interface.md`). No cilium-cilium or
//! cilium-wall interaction: the drag coefficients are those of an isolated slender body.

use serde::{Deserialize, Serialize};

use crate::config::{finite, positive};
use crate::error::FilamentError;
use crate::filament::{Mat3, Vec3, norm, sub};

/// Viscosity of the periciliary liquid, mu = 1e-3 Pa s (paper Section 3.1.5) \[Pa s\].
pub const PAPER_PCL_VISCOSITY: f64 = 1.0e-3;

/// Drag coefficients per unit length, tangential $\zeta_t$ and normal $\zeta_n$ \[Pa s = N s/m²\].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, tag = "model", rename_all = "kebab-case")]
pub enum DragCoefficients {
    /// Gray & Hancock (1955, J. Exp. Biol. 32, 802):
    /// $\zeta_n = 4\pi\mu/(\ln(2\lambda/a) + 1/2)$, $\zeta_t = 2\pi\mu/(\ln(2\lambda/a) - 1/2)$.
    GrayHancock {
        /// Length scale lambda \[m\] (Gray & Hancock: the wavelength; for a cilium often L).
        wavelength: f64,
    },
    /// Lighthill (1976, SIAM Rev. 18, 161), with $q = 0.09\lambda$:
    /// $\zeta_n = 4\pi\mu/(\ln(2q/a) + 1/2)$, $\zeta_t = 2\pi\mu/\ln(2q/a)$.
    Lighthill {
        /// Wavelength lambda of the bending wave \[m\].
        wavelength: f64,
    },
    /// Coefficients given directly.
    Given {
        /// Tangential drag per unit length zeta_t \[N s/m²\].
        tangential: f64,
        /// Normal drag per unit length zeta_n \[N s/m²\].
        normal: f64,
    },
}

/// Configuration of the RFT fluid model (serde, `deny_unknown_fields`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RftConfig {
    /// Dynamic viscosity mu \[Pa s\]. Airway preset: `1e-3` Pa s (paper Section 3.1.5, PCL).
    pub viscosity: f64,
    /// Cilium radius a \[m\]. Airway preset: `112.5e-9` m (paper Table 1).
    pub radius: f64,
    /// Which drag law. Airway preset: Lighthill with wavelength L = 7e-6 m.
    pub coefficients: DragCoefficients,
    /// Background shear rate gamma-dot of u_y = gamma-dot * x \[1/s\]. Airway preset `0.0`.
    pub shear_rate: f64,
}

impl RftConfig {
    /// The airway preset documented on each field.
    pub fn airway() -> Self {
        Self {
            viscosity: PAPER_PCL_VISCOSITY,
            radius: crate::config::PAPER_CILIUM_RADIUS,
            coefficients: DragCoefficients::Lighthill {
                wavelength: crate::config::PAPER_CILIUM_LENGTH,
            },
            shear_rate: 0.0,
        }
    }
}

/// Per-node fluid output for one cilium, all SI, node 0 = base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FluidLoads {
    /// Hydrodynamic force on each node at the velocities it was evaluated with \[N\]
    /// (interface variable `F`).
    pub force: Vec<Vec3>,
    /// Force the node would feel at rest at its current position, $F + R v$ \[N\]
    /// (interface variable `Frest`).
    pub force_at_rest: Vec<Vec3>,
    /// Resistance tensor $R = -\partial F/\partial v$ \[N s/m\] (interface variable `R`).
    pub resistance: Vec<Mat3>,
}

impl FluidLoads {
    /// Zero loads for `nodes` nodes.
    pub fn zeros(nodes: usize) -> Self {
        Self {
            force: vec![[0.0; 3]; nodes],
            force_at_rest: vec![[0.0; 3]; nodes],
            resistance: vec![[[0.0; 3]; 3]; nodes],
        }
    }
}

/// The resistive-force fluid model, coefficients evaluated once.
#[derive(Debug, Clone, PartialEq)]
pub struct ResistiveForceTheory {
    config: RftConfig,
    zeta_t: f64,
    zeta_n: f64,
}

impl ResistiveForceTheory {
    /// Validates the configuration and evaluates the drag coefficients.
    pub fn new(config: RftConfig) -> Result<Self, FilamentError> {
        positive("fluid.viscosity", config.viscosity)?;
        positive("fluid.radius", config.radius)?;
        finite("fluid.shear_rate", config.shear_rate)?;
        let mu = config.viscosity;
        let a = config.radius;
        let pi = std::f64::consts::PI;
        let (zeta_t, zeta_n) = match config.coefficients {
            DragCoefficients::GrayHancock { wavelength } => {
                positive("fluid.coefficients.wavelength", wavelength)?;
                let l = (2.0 * wavelength / a).ln();
                if l <= 0.5 {
                    return Err(FilamentError::InvalidParameter {
                        name: "fluid.coefficients.wavelength",
                        value: wavelength,
                        reason: "Gray-Hancock needs ln(2 lambda / a) > 1/2 (slender body)",
                    });
                }
                (2.0 * pi * mu / (l - 0.5), 4.0 * pi * mu / (l + 0.5))
            }
            DragCoefficients::Lighthill { wavelength } => {
                positive("fluid.coefficients.wavelength", wavelength)?;
                let l = (2.0 * 0.09 * wavelength / a).ln();
                if l <= 0.0 {
                    return Err(FilamentError::InvalidParameter {
                        name: "fluid.coefficients.wavelength",
                        value: wavelength,
                        reason: "Lighthill needs 2 q / a > 1 with q = 0.09 lambda",
                    });
                }
                (2.0 * pi * mu / l, 4.0 * pi * mu / (l + 0.5))
            }
            DragCoefficients::Given { tangential, normal } => {
                positive("fluid.coefficients.tangential", tangential)?;
                positive("fluid.coefficients.normal", normal)?;
                (tangential, normal)
            }
        };
        Ok(Self {
            config,
            zeta_t,
            zeta_n,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &RftConfig {
        &self.config
    }
    /// Tangential drag coefficient zeta_t \[N s/m²\].
    pub fn zeta_tangential(&self) -> f64 {
        self.zeta_t
    }
    /// Normal drag coefficient zeta_n \[N s/m²\].
    pub fn zeta_normal(&self) -> f64 {
        self.zeta_n
    }

    /// Background velocity at position `r` \[m/s\].
    pub fn background_velocity(&self, r: Vec3) -> Vec3 {
        [0.0, self.config.shear_rate * r[0], 0.0]
    }

    /// Evaluates force, force at rest and resistance of every node of one cilium from its
    /// node positions \[m\] and velocities \[m/s\] into `out` (sized for the same node count).
    #[allow(clippy::needless_range_loop)] // tensor components read best as indices
    pub fn evaluate(
        &self,
        time: f64,
        positions: &[Vec3],
        velocities: &[Vec3],
        out: &mut FluidLoads,
    ) -> Result<(), FilamentError> {
        let nodes = positions.len();
        if nodes < 2 {
            return Err(FilamentError::WrongLength {
                quantity: "positions",
                expected: 2,
                got: nodes,
            });
        }
        for (quantity, len) in [
            ("velocities", velocities.len()),
            ("force", out.force.len()),
            ("force_at_rest", out.force_at_rest.len()),
            ("resistance", out.resistance.len()),
        ] {
            if len != nodes {
                return Err(FilamentError::WrongLength {
                    quantity,
                    expected: nodes,
                    got: len,
                });
            }
        }
        for node in 0..nodes {
            if positions[node].iter().any(|x| !x.is_finite()) {
                return Err(FilamentError::NonFiniteInput {
                    time,
                    node,
                    quantity: "positions",
                });
            }
            if velocities[node].iter().any(|x| !x.is_finite()) {
                return Err(FilamentError::NonFiniteInput {
                    time,
                    node,
                    quantity: "velocities",
                });
            }
        }
        for i in 0..nodes {
            let lo = if i == 0 { 0 } else { i - 1 };
            let hi = if i + 1 == nodes { i } else { i + 1 };
            let chord = sub(positions[hi], positions[lo]);
            let c = norm(chord);
            if c.is_nan() || c <= 0.0 {
                return Err(FilamentError::BlowUp {
                    time,
                    node: i,
                    quantity: "tangent chord length",
                    value: c,
                    bound: 0.0,
                });
            }
            let t = [chord[0] / c, chord[1] / c, chord[2] / c];
            let share = 0.5
                * (if i > 0 {
                    norm(sub(positions[i], positions[i - 1]))
                } else {
                    0.0
                } + if i + 1 < nodes {
                    norm(sub(positions[i + 1], positions[i]))
                } else {
                    0.0
                });
            let mut r = [[0.0; 3]; 3];
            for a in 0..3 {
                for b in 0..3 {
                    let id = if a == b { 1.0 } else { 0.0 };
                    r[a][b] =
                        share * (self.zeta_t * t[a] * t[b] + self.zeta_n * (id - t[a] * t[b]));
                }
            }
            let u = self.background_velocity(positions[i]);
            let v = velocities[i];
            for a in 0..3 {
                let ru: f64 = (0..3).map(|b| r[a][b] * u[b]).sum();
                let rv: f64 = (0..3).map(|b| r[a][b] * v[b]).sum();
                out.force_at_rest[i][a] = ru;
                out.force[i][a] = ru - rv;
            }
            out.resistance[i] = r;
        }
        Ok(())
    }

    /// Volume flux along +y \[m³/s\] that node forces `force` (exerted by the fluid on the
    /// cilium, so the cilium pushes the fluid with $-F$) at heights $x$ produce above a no-slip
    /// wall: the flux of a Stokeslet parallel to a plane wall, $Q = h F_y / (\pi\mu)$
    /// (Blake's image system, 1971; as used for cilia by Vilfan & Jülicher, PRL 96, 058102,
    /// 2006). RFT itself ignores the wall; this is a diagnostic.
    pub fn flux_y(&self, positions: &[Vec3], force: &[Vec3]) -> f64 {
        positions
            .iter()
            .zip(force)
            .map(|(r, f)| -r[0] * f[1])
            .sum::<f64>()
            / (std::f64::consts::PI * self.config.viscosity)
    }
}
