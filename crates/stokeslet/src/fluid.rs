//! The cilia fluid: the fluid side of the cilia interface (`docs/interface.md`) for cilia
//! whose nodes are regularized Stokeslets above the epithelium.
//!
//! **The regularization rule.** The blob size is tied to the cilium radius,
//! $\varepsilon = \sqrt{e}\,a \approx 1.6487\,a$ (`regularization_ratio`). A straight line
//! of these blobs with force density $f$ moves, away from its ends, with
//! $8\pi\mu u = [(I + \hat t\hat t^{\mathsf T})\,2\ln(\ell/\varepsilon) +
//! 2(I - \hat t\hat t^{\mathsf T})] f$ to leading order, where the line extends $\ell/2$ to
//! either side. Slender-body theory for a cylinder of radius a (Keller & Rubinow 1976, local
//! term) gives $8\pi\mu u = [(I + \hat t\hat t^{\mathsf T})\,2\ln(\ell/a) +
//! (I - 3\hat t\hat t^{\mathsf T})] f$. The two agree in both the normal and the tangential
//! direction exactly when $\ln(\varepsilon/a) = 1/2$ (`tests/rule.rs` checks the line sum
//! against both).
//!
//! **The solve.** All nodes of all cilia form one mobility problem per evaluation (the full
//! $3n\times3n$ system, [`crate::MobilitySolver`]): the forces are those that give every node
//! exactly the velocity it was given, with every cilium feeling every other. The outputs:
//!
//! - `F` (force of the liquid on the node, integrated over its share) $= -g$, with $g$ the
//!   Stokeslet strengths;
//! - `R`, a local resistance ([`ResistanceEstimate`]): by default the force on the node when
//!   its whole cilium translates, $\mathrm{sym}\sum_{k \in \text{cilium}} (M^{-1})_{jk}$, the
//!   analogue of RFT's $\zeta \ell_j$; or the exact $-\partial F_j / \partial v_j =
//!   (M^{-1})_{jj}$. Both are symmetric positive definite. With the exact slope the strong
//!   coupling iterations of the master contract slowly (43 Aitken iterations per step on the
//!   row of 8, against 10.5 with the translation resistance: `docs/stokeslet.md`);
//! - `Frest` $= F + R v$, so that $F = F^{\text{rest}} - R v$ holds at the velocities
//!   received; the part of the force that `R v` does not carry (the pull of the other nodes)
//!   sits in `Frest` and is one coupling iteration behind.
//!
//! **Nodes on the wall.** A node within [`WALL_CONTACT`] $\varepsilon$ of the wall (the
//! clamped base, which structures place at x = 0) is on the wall: a force there drives no
//! flow (the image system cancels it exactly), so it is left out of the solve and carries
//! `F = Frest = 0`, `R = 0`; the clamp reacts whatever acts there. A node below the wall
//! (x < 0) is an error ([`StokesletError::BelowWall`]), and so are nodes of two cilia closer
//! than $\varepsilon$ ([`StokesletError::TooClose`]): never a silent answer.

use serde::{Deserialize, Serialize};

use crate::error::StokesletError;
use crate::iterative::{CiliumBlocks, ConjugateGradients, Solver};
use crate::kernel::{Mat3, Vec3};
use crate::mobility::MobilitySolver;
use crate::periodic::Periodicity;

/// Viscosity of the periciliary liquid, mu = 1e-3 Pa s (paper Section 3.1.5) \[Pa s\].
pub const PAPER_PCL_VISCOSITY: f64 = 1.0e-3;
/// Cilium radius a = 112.5 nm (paper Table 1, D = 225 nm) \[m\].
pub const PAPER_CILIUM_RADIUS: f64 = 112.5e-9;
/// $\varepsilon / a = \sqrt{e}$: the regularization rule (module docs).
pub const SLENDER_BODY_RATIO: f64 = 1.648_721_270_700_128_2;
/// Nodes within this fraction of epsilon above the wall are on the wall (module docs).
pub const WALL_CONTACT: f64 = 1e-6;

/// Which local resistance the fluid reports as `R` (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ResistanceEstimate {
    /// The force on the node when its whole cilium translates:
    /// $\mathrm{sym}\sum_{k \in \text{cilium}} (M^{-1})_{jk}$, the analogue of RFT's
    /// $\zeta \ell_j$ (preset).
    CiliumTranslation,
    /// The exact slope of the node's force in its own velocity, $(M^{-1})_{jj}$.
    OwnSlope,
    /// The force on the node when its cilium translates alone above the wall, the other
    /// cilia absent: $\mathrm{sym}\sum_{k \in c}(M_{cc}^{-1})_{jk}$ from the cilium's own
    /// block. It needs no solve with the whole matrix (the one `R` of
    /// [`Solver::ConjugateGradients`]); the shielding by the neighbours is left to `Frest`.
    IsolatedCilium,
}

/// Configuration of the Stokeslet fluid (serde, `deny_unknown_fields`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StokesletConfig {
    /// Dynamic viscosity mu \[Pa s\]. Airway preset: `1e-3` Pa s (paper Section 3.1.5, PCL).
    pub viscosity: f64,
    /// Cilium radius a \[m\]. Airway preset: `112.5e-9` m (paper Table 1).
    pub radius: f64,
    /// Regularization length over radius, epsilon / a \[-\]. Preset: `sqrt(e) = 1.6487...`,
    /// the slender-body rule (module docs).
    pub regularization_ratio: f64,
    /// The local resistance reported as `R`. Preset: `"cilium-translation"` (module docs).
    pub resistance: ResistanceEstimate,
    /// Periodicity along the wall; absent: a single array on an unbounded wall (preset).
    pub periodic: Option<Periodicity>,
    /// How the mobility problem is solved. Preset: `Cholesky` (`solver = "cholesky"`).
    pub solver: Solver,
}

impl StokesletConfig {
    /// The airway preset documented on each field.
    pub fn airway() -> Self {
        Self {
            viscosity: PAPER_PCL_VISCOSITY,
            radius: PAPER_CILIUM_RADIUS,
            regularization_ratio: SLENDER_BODY_RATIO,
            resistance: ResistanceEstimate::CiliumTranslation,
            periodic: None,
            solver: Solver::Cholesky,
        }
    }
}

/// Per-node fluid output for one cilium, all SI, node 0 = base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CiliumLoads {
    /// Force of the liquid on each node at the velocities received \[N\] (interface `F`).
    pub force: Vec<Vec3>,
    /// $F + R v$ \[N\] (interface `Frest`).
    pub force_at_rest: Vec<Vec3>,
    /// $R = -\partial F_j/\partial v_j$ \[N s/m\] (interface `R`).
    pub resistance: Vec<Mat3>,
}

impl CiliumLoads {
    /// Zero loads for `nodes` nodes.
    pub fn zeros(nodes: usize) -> Self {
        Self {
            force: vec![[0.0; 3]; nodes],
            force_at_rest: vec![[0.0; 3]; nodes],
            resistance: vec![[[0.0; 3]; 3]; nodes],
        }
    }
}

/// The Stokeslet fluid of an array of cilia, with its solver buffers.
#[derive(Debug, Clone)]
pub struct StokesletFluid {
    config: StokesletConfig,
    solver: MobilitySolver,
    /// (cilium, node) of each point in the solve.
    owner: Vec<(usize, usize)>,
    /// The cilium of each point in the solve.
    groups: Vec<usize>,
    points: Vec<Vec3>,
    velocities: Vec<Vec3>,
    strengths: Vec<Vec3>,
    blocks: Vec<Mat3>,
    /// The cilia's own blocks (the preconditioner and the isolated-cilium `R`).
    cilium_blocks: CiliumBlocks,
    /// The iterative solver, with [`Solver::ConjugateGradients`].
    iterative: Option<ConjugateGradients>,
    /// $8\pi\mu v$, flat (iterative solve).
    rhs: Vec<f64>,
}

impl StokesletFluid {
    /// Validates the configuration.
    pub fn new(config: StokesletConfig) -> Result<Self, StokesletError> {
        for (name, value) in [
            ("viscosity", config.viscosity),
            ("radius", config.radius),
            ("regularization_ratio", config.regularization_ratio),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(StokesletError::InvalidParameter {
                    name,
                    value,
                    reason: "must be positive and finite",
                });
            }
        }
        let iterative = match config.solver {
            Solver::Cholesky => None,
            Solver::ConjugateGradients {
                tolerance,
                max_iterations,
                far_field,
            } => {
                if let Some(f) = far_field {
                    if !(f.distance.is_finite() && f.distance >= 0.0) {
                        return Err(StokesletError::InvalidParameter {
                            name: "solver.far_field.distance",
                            value: f.distance,
                            reason: "must be finite and not negative",
                        });
                    }
                    if f.group == 0 {
                        return Err(StokesletError::InvalidParameter {
                            name: "solver.far_field.group",
                            value: 0.0,
                            reason: "must be at least 1 node",
                        });
                    }
                }
                if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
                    return Err(StokesletError::InvalidParameter {
                        name: "solver.tolerance",
                        value: tolerance,
                        reason: "must lie in (0, 1)",
                    });
                }
                if max_iterations == 0 {
                    return Err(StokesletError::InvalidParameter {
                        name: "solver.max_iterations",
                        value: 0.0,
                        reason: "must be at least 1",
                    });
                }
                if config.resistance != ResistanceEstimate::IsolatedCilium {
                    return Err(StokesletError::InvalidParameter {
                        name: "resistance",
                        value: f64::NAN,
                        reason: "the conjugate-gradients solver needs resistance = \
                                 \"isolated-cilium\" (the other estimates need the whole \
                                 inverse of the mobility matrix)",
                    });
                }
                Some(ConjugateGradients::new(
                    tolerance,
                    max_iterations,
                    far_field,
                ))
            }
        };
        let solver = MobilitySolver::new(
            config.viscosity,
            config.regularization_ratio * config.radius,
            config.periodic.as_ref(),
        )?;
        Ok(Self {
            cilium_blocks: CiliumBlocks::new(config.viscosity),
            config,
            solver,
            owner: Vec::new(),
            groups: Vec::new(),
            points: Vec::new(),
            velocities: Vec::new(),
            strengths: Vec::new(),
            blocks: Vec::new(),
            iterative,
            rhs: Vec::new(),
        })
    }

    /// Iterations of the last iterative solve (0 with [`Solver::Cholesky`]).
    pub fn iterations(&self) -> usize {
        self.iterative.as_ref().map_or(0, |cg| cg.iterations())
    }

    /// The configuration.
    pub fn config(&self) -> &StokesletConfig {
        &self.config
    }

    /// The regularization length epsilon \[m\].
    pub fn regularization(&self) -> f64 {
        self.solver.regularization()
    }

    /// The solver (its matrix, mobility and flow field).
    pub fn solver(&self) -> &MobilitySolver {
        &self.solver
    }

    /// Checks the inputs: lengths, finite values, no node below the wall, no two cilia closer
    /// than epsilon (periodic images included).
    fn check(
        &self,
        positions: &[Vec<Vec3>],
        velocities: &[Vec<Vec3>],
        out: &[CiliumLoads],
    ) -> Result<(), StokesletError> {
        let cilia = positions.len();
        for (quantity, len) in [("velocities", velocities.len()), ("loads", out.len())] {
            if len != cilia {
                return Err(StokesletError::WrongLength {
                    quantity,
                    expected: cilia,
                    got: len,
                });
            }
        }
        for (c, ((p, v), o)) in positions.iter().zip(velocities).zip(out).enumerate() {
            let n = p.len();
            for (quantity, len) in [
                ("velocities of a cilium", v.len()),
                ("forces of a cilium", o.force.len()),
                ("forces at rest of a cilium", o.force_at_rest.len()),
                ("resistances of a cilium", o.resistance.len()),
            ] {
                if len != n {
                    return Err(StokesletError::WrongLength {
                        quantity,
                        expected: n,
                        got: len,
                    });
                }
            }
            for (j, (x, u)) in p.iter().zip(v).enumerate() {
                for (quantity, value) in [("position", x), ("velocity", u)] {
                    if value.iter().any(|a| !a.is_finite()) {
                        return Err(StokesletError::NonFinite {
                            quantity,
                            cilium: c,
                            node: j,
                            value: *value,
                        });
                    }
                }
                if x[0] < 0.0 {
                    return Err(StokesletError::BelowWall {
                        cilium: c,
                        node: j,
                        position: *x,
                    });
                }
            }
        }
        let eps = self.regularization();
        let lattice = self.solver.lattice();
        // Two cilia whose bounding spheres are more than eps apart (nearest images) cannot
        // have nodes closer than eps: only the other pairs are searched node by node.
        let spheres: Vec<(Vec3, f64)> = positions.iter().map(|p| bounding_sphere(p)).collect();
        let self_images = lattice.shortest_period().is_finite();
        for (a, pa) in positions.iter().enumerate() {
            for (b, pb) in positions.iter().enumerate().skip(a) {
                if a == b && !self_images {
                    continue;
                }
                if a != b {
                    let ((ca, ra), (cb, rb)) = (spheres[a], spheres[b]);
                    let (image, _) = lattice.nearest_image(ca, cb);
                    if distance(ca, image) - ra - rb > eps {
                        continue;
                    }
                }
                for (ja, &xa) in pa.iter().enumerate() {
                    for (jb, &xb) in pb.iter().enumerate() {
                        if a == b && jb <= ja {
                            continue;
                        }
                        let (image, shifted) = lattice.nearest_image(xa, xb);
                        if a == b && !shifted {
                            continue;
                        }
                        let d = distance(xa, image);
                        if d < eps {
                            return Err(StokesletError::TooClose {
                                cilium_a: a,
                                node_a: ja,
                                position_a: xa,
                                cilium_b: b,
                                node_b: jb,
                                position_b: image,
                                distance: d,
                                periodic_image: shifted,
                                regularization: eps,
                            });
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Forces, forces at rest and resistances of every node of every cilium from the node
    /// positions \[m\] and velocities \[m/s\] (`positions[i][j]`: cilium i, node j) into `out`.
    /// On error `out` is unchanged.
    pub fn evaluate(
        &mut self,
        positions: &[Vec<Vec3>],
        velocities: &[Vec<Vec3>],
        out: &mut [CiliumLoads],
    ) -> Result<(), StokesletError> {
        self.check(positions, velocities, out)?;
        let contact = WALL_CONTACT * self.regularization();
        self.owner.clear();
        self.points.clear();
        self.velocities.clear();
        for (c, (p, v)) in positions.iter().zip(velocities).enumerate() {
            for (j, (x, u)) in p.iter().zip(v).enumerate() {
                if x[0] > contact {
                    self.owner.push((c, j));
                    self.points.push(*x);
                    self.velocities.push(*u);
                }
            }
        }
        let n = self.points.len();
        self.strengths.resize(n, [0.0; 3]);
        self.blocks.resize(n, [[0.0; 3]; 3]);
        if n > 0 {
            self.groups.clear();
            self.groups.extend(self.owner.iter().map(|&(c, _)| c));
            let owner = &self.owner;
            let not_pd = |e: crate::NotPositiveDefinite| {
                let (cilium, node) = owner[e.point];
                StokesletError::NotPositiveDefinite { cilium, node }
            };
            let eps = self.solver.regularization();
            let needs_blocks = self.iterative.is_some()
                || self.config.resistance == ResistanceEstimate::IsolatedCilium;
            if needs_blocks {
                self.cilium_blocks
                    .factor(self.solver.lattice(), eps, &self.points, &self.groups)
                    .map_err(not_pd)?;
            }
            if let Some(cg) = self.iterative.as_mut() {
                let scale = 8.0 * std::f64::consts::PI * self.config.viscosity;
                self.rhs.clear();
                self.rhs
                    .extend(self.velocities.as_flattened().iter().map(|v| v * scale));
                cg.assemble(self.solver.lattice(), eps, &self.points, &self.groups);
                cg.solve(
                    &self.cilium_blocks,
                    &self.rhs,
                    self.strengths.as_flattened_mut(),
                )?;
            } else {
                self.solver.factor(&self.points).map_err(not_pd)?;
                self.solver.solve(&self.velocities, &mut self.strengths);
            }
            match self.config.resistance {
                ResistanceEstimate::CiliumTranslation => {
                    self.solver
                        .translation_resistance(&self.groups, &mut self.blocks);
                }
                ResistanceEstimate::OwnSlope => self.solver.resistance_blocks(&mut self.blocks),
                ResistanceEstimate::IsolatedCilium => {
                    self.cilium_blocks
                        .isolated_translation_resistance(&mut self.blocks);
                }
            }
        }
        for o in out.iter_mut() {
            o.force.fill([0.0; 3]);
            o.force_at_rest.fill([0.0; 3]);
            o.resistance.fill([[0.0; 3]; 3]);
        }
        for (k, &(c, j)) in self.owner.iter().enumerate() {
            let (g, r, v) = (self.strengths[k], self.blocks[k], self.velocities[k]);
            let o = &mut out[c];
            for a in 0..3 {
                let rv = r[a][0] * v[0] + r[a][1] * v[1] + r[a][2] * v[2];
                o.force[j][a] = -g[a];
                o.force_at_rest[j][a] = -g[a] + rv;
            }
            o.resistance[j] = r;
        }
        Ok(())
    }

    /// Volume flux along +y \[m³/s\] that the node forces drive through any plane y = const
    /// above the unbounded no-slip wall: a Stokeslet $g$ at height h drives
    /// $Q = h g_y / (\pi\mu)$ (Blake's image system; Liron 1978), and the cilium pushes the
    /// liquid with $g = -F$. With periodicity it is the flux of one cell's cilia (their
    /// periodic copies add their own); with a z period $L_z$, `flux_y / L_z` is the mean flux
    /// per unit width.
    pub fn flux_y(&self, positions: &[Vec<Vec3>], out: &[CiliumLoads]) -> f64 {
        positions
            .iter()
            .zip(out)
            .flat_map(|(p, o)| p.iter().zip(&o.force))
            .map(|(x, f)| -x[0] * f[1])
            .sum::<f64>()
            / (std::f64::consts::PI * self.config.viscosity)
    }
}

/// The mean of `points` and the largest distance from it.
pub(crate) fn bounding_sphere(points: &[Vec3]) -> (Vec3, f64) {
    let n = points.len().max(1) as f64;
    let mut c = [0.0; 3];
    for x in points {
        for (ca, xa) in c.iter_mut().zip(x) {
            *ca += xa / n;
        }
    }
    let r = points.iter().map(|x| distance(*x, c)).fold(0.0, f64::max);
    (c, r)
}

pub(crate) fn distance(a: Vec3, b: Vec3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
