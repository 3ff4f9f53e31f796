//! The 9+2 axoneme of one cilium (Sections 2 and 3.2): geometry of Table 1, the eleven
//! microtubules as beams (eq. 1: eleven curves), the link springs, membrane and central
//! sheath, dynein forcing (eq. 12), lumped masses (eq. 17), loads on the membrane and the
//! centreline output (the paper's `F`: the average of the microtubule nodes).
//!
//! Coordinates: `x` is wall normal with the wall (basal body) at `x = 0`, the cilium beats in a
//! `z = const` plane, i.e. bends in the x-y plane. Doublet m (m = 0..8) sits at angle
//! `θ_m = 2πm/9` from the y axis on the doublet circle, the central pair on the z axis. Every
//! node at the base is clamped.
//!
//! Model layout (documented choices where the paper is silent):
//! * each doublet and each central microtubule is one beam of the annulus of Table 1, n_B
//!   elements; links attach to the beam centrelines;
//! * at every link station (every 87.5 nm) there are: nexin links between adjacent doublets
//!   (an axial spring, eq. 4, holding their distance, plus a sliding link of the same stiffness
//!   resisting longitudinal shear — the property the nexin value was measured for), a radial
//!   spoke from each doublet to the sheath, a link from each doublet to the membrane, and
//!   links from each sheath point to both central microtubules; link ends inside a beam
//!   element are interpolated linearly (C⁰) between its nodes;
//! * the doublet-membrane link ties the membrane "almost rigidly to the immediate portion" of
//!   the doublet (Section 3.1.2): an isotropic 200 pN/nm spring between the membrane point and
//!   the point the doublet's cross-section carries at the reference offset
//!   ([`crate::element::tie::Tie`]). A central spring would hold only the link's length and
//!   leave the membrane free to slide along and around the axoneme and each doublet free to
//!   spin about its axis;
//! * membrane and sheath are rings of 9 point nodes at every beam-node station. The membrane
//!   network is circumferential and axial springs giving the surface stiffness γ in both
//!   directions and no shear stiffness (a lipid bilayer is a 2D fluid; the ties hold every
//!   node). The sheath network is circumferential springs and crossed diagonals sized for γ
//!   in both directions, with a shear stiffness `γ w²/l²` (the diagonals remove the twist
//!   mechanism of a sheath that hangs on central springs); that shear stiffness depends on
//!   the element length l;
//! * external (fluid) forces given on the centreline stations are shared equally by the nine
//!   membrane nodes of the station.

use crate::config::{AxonemeConfig, DyneinForcing, StrokeForcing};
use crate::element::Anchor;
use crate::element::dynein::DyneinPair;
use crate::error::{AxonemeError, Result};
use crate::section::BeamSection;
use crate::solver::{Bdf2, NewtonParameters, SolveReport};
use crate::spline::CubicSpline;
use crate::structure::{NodalLoad, Parent, StrokeDrive, Structure};
use crate::units;
use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Load on one centreline station for the coming step, SI (see [`NodalLoad`] for the
/// implicit resistance convention).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentrelineLoad {
    /// Force on the station (N), e.g. the fluid force on the cilium length it represents.
    pub force: Vector3<f64>,
    /// Linear resistance `R` (N·s/m): the force is `force - R (v - reference_velocity)`.
    pub resistance: Matrix3<f64>,
    /// Velocity at which `force` was evaluated (m/s).
    pub reference_velocity: Vector3<f64>,
}

impl CentrelineLoad {
    /// No load.
    pub fn zero() -> Self {
        CentrelineLoad {
            force: Vector3::zeros(),
            resistance: Matrix3::zeros(),
            reference_velocity: Vector3::zeros(),
        }
    }

    /// An isotropic drag `ζ` per unit length (N·s/m²) lumped on `stations` equally spaced
    /// stations of a cilium of `length` (m): resistance `ζ Δs I`, half at the tip, none at
    /// the clamped base, no force.
    pub fn isotropic_drag(zeta: f64, length: f64, stations: usize) -> Vec<CentrelineLoad> {
        let ds = length / (stations.max(2) - 1) as f64;
        (0..stations)
            .map(|i| {
                let share = match i {
                    0 => 0.0,
                    _ if i + 1 == stations => 0.5 * ds,
                    _ => ds,
                };
                CentrelineLoad {
                    resistance: Matrix3::identity() * (zeta * share),
                    ..CentrelineLoad::zero()
                }
            })
            .collect()
    }
}

/// Drag per unit length of a slender body, `ζ = 4πμ/(ln(2L/a) + 1/2)` (N·s/m²), for
/// viscosity `mu` (Pa·s), length `length` and radius `radius` (m): the isotropic
/// resistive-force drag of the examples and benchmarks (Section 3.1.5: μ = 1e-3 Pa·s).
pub fn slender_body_drag(mu: f64, length: f64, radius: f64) -> f64 {
    4.0 * PI * mu / ((2.0 * length / radius).ln() + 0.5)
}

/// The dynamic state of an [`Axoneme`] as plain arrays in the solver's internal units
/// ([`crate::units`]: µm, ms; a conversion to SI would not round-trip exactly): node
/// positions, rotations, velocities and angular velocities, and the cilium phase offset.
/// Restoring it with [`Axoneme::set_state`] reproduces every bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxonemeState {
    /// Node positions (µm).
    pub positions: Vec<[f64; 3]>,
    /// Node rotation matrices, column-major.
    pub rotations: Vec<[f64; 9]>,
    /// Node velocities (µm/ms = mm/s).
    pub velocities: Vec<[f64; 3]>,
    /// Node angular velocities (rad/ms).
    pub angular_velocities: Vec<[f64; 3]>,
    /// Cilium phase offset φ (rad), see [`Axoneme::set_phase`].
    pub phase: f64,
}

/// Number of outer doublets.
pub const DOUBLETS: usize = 9;
/// Number of microtubule beams (9 doublets + central pair).
pub const MICROTUBULES: usize = 11;

/// One axoneme: the assembled [`Structure`] and the bookkeeping to address it.
#[derive(Debug)]
pub struct Axoneme {
    config: AxonemeConfig,
    structure: Structure,
    /// `beam_nodes[b][i]`: node of microtubule b (0..9 doublets, 9..11 central pair) at station i.
    beam_nodes: Vec<Vec<usize>>,
    /// `membrane_nodes[i][m]`.
    membrane_nodes: Vec<Vec<usize>>,
    /// `sheath_nodes[i][m]`.
    sheath_nodes: Vec<Vec<usize>>,
    section: BeamSection,
    link_stations: Vec<f64>,
    /// Phases φ^(m) of the nine waves as set by [`Axoneme::set_dynein`] (rad).
    wave_phases: [f64; DOUBLETS],
    /// Cilium phase offset added to every wave (rad), adapted by Section 5's rule.
    phase_offset: f64,
}

fn ring_angle(m: usize) -> f64 {
    2.0 * PI * (m % DOUBLETS) as f64 / DOUBLETS as f64
}

impl Axoneme {
    /// Build the axoneme of `config` in its straight reference state, clamped at the base.
    pub fn new(config: &AxonemeConfig) -> Result<Self> {
        config.validate()?;
        let g = &config.geometry;
        let n = config.elements_per_microtubule;
        let le = g.length / n as f64;
        let section = BeamSection::tube(
            g.microtubule_outer_diameter,
            g.microtubule_inner_diameter,
            config.microtubule.bending_stiffness,
            config.microtubule.poisson_ratio,
            config.microtubule.shear_coefficient,
        )?;
        let r0 = 0.5 * g.doublet_circle_diameter;
        let rm = 0.5 * g.cilium_diameter;
        let rs = 0.5 * g.central_sheath_diameter;
        let cp = 0.5 * g.central_pair_separation;
        let mut s = Structure::new();
        let mut beam_nodes: Vec<Vec<usize>> = (0..MICROTUBULES)
            .map(|_| Vec::with_capacity(n + 1))
            .collect();
        let mut membrane_nodes = Vec::with_capacity(n + 1);
        let mut sheath_nodes = Vec::with_capacity(n + 1);
        let pi_tube = PI / 4.0
            * (g.microtubule_outer_diameter.powi(2) - g.microtubule_inner_diameter.powi(2));
        let i_tube = PI / 64.0
            * (g.microtubule_outer_diameter.powi(4) - g.microtubule_inner_diameter.powi(4));
        let w_mem = 2.0 * rm * (PI / DOUBLETS as f64).sin();
        let w_sh = 2.0 * rs * (PI / DOUBLETS as f64).sin();
        for i in 0..=n {
            let x = le * i as f64;
            let trib = if i == 0 || i == n { 0.5 * le } else { le };
            let rho = config.microtubule.density;
            for (b, nodes) in beam_nodes.iter_mut().enumerate() {
                let (y, z) = if b < DOUBLETS {
                    let a = ring_angle(b);
                    (r0 * a.cos(), r0 * a.sin())
                } else if b == DOUBLETS {
                    (0.0, cp)
                } else {
                    (0.0, -cp)
                };
                let node = s.add_frame_node(Vector3::new(x, y, z), Rotation3::identity())?;
                s.set_mass(node, rho * pi_tube * trib, rho * 2.0 * i_tube * trib)?;
                nodes.push(node);
            }
            let mut ring = |radius: f64, w: f64| -> Result<Vec<usize>> {
                (0..DOUBLETS)
                    .map(|m| {
                        let a = ring_angle(m);
                        let node =
                            s.add_point_node(Vector3::new(x, radius * a.cos(), radius * a.sin()))?;
                        s.set_mass(node, config.surfaces.areal_density * w * trib, 0.0)?;
                        Ok(node)
                    })
                    .collect()
            };
            membrane_nodes.push(ring(rm, w_mem)?);
            sheath_nodes.push(ring(rs, w_sh)?);
        }
        // Clamp the base.
        for b in &beam_nodes {
            s.clamp(b[0])?;
        }
        for node in membrane_nodes[0].iter().chain(&sheath_nodes[0]) {
            s.clamp(*node)?;
        }
        // Beams.
        for b in &beam_nodes {
            for i in 0..n {
                s.add_beam(b[i], b[i + 1], &section, config.shear_correction)?;
            }
        }
        // Link stations.
        let spacing = config.links.spacing;
        let count = (g.length / spacing * (1.0 + 1e-12)).floor() as usize;
        let link_stations: Vec<f64> = (1..=count).map(|j| j as f64 * spacing).collect();
        let locate = |sarc: f64| -> (usize, f64) {
            let e = ((sarc / le).floor() as usize).min(n - 1);
            (e, (sarc / le - e as f64).clamp(0.0, 1.0))
        };
        let on = |nodes: &Vec<usize>, sarc: f64| -> Anchor {
            let (e, xi) = locate(sarc);
            Anchor::between(nodes[e], nodes[e + 1], xi)
        };
        let ring_at = |rings: &Vec<Vec<usize>>, m: usize, sarc: f64| -> Anchor {
            let (e, xi) = locate(sarc);
            Anchor::between(rings[e][m], rings[e + 1][m], xi)
        };
        let links = &config.links;
        for &sj in &link_stations {
            for m in 0..DOUBLETS {
                let a = &beam_nodes[m];
                let b = &beam_nodes[(m + 1) % DOUBLETS];
                s.add_spring(on(a, sj), on(b, sj), links.nexin)?;
                s.add_sliding_link(on(a, sj), on(b, sj), links.nexin)?;
                s.add_spring(on(a, sj), ring_at(&sheath_nodes, m, sj), links.radial_spoke)?;
                s.add_tie(
                    on(a, sj),
                    ring_at(&membrane_nodes, m, sj),
                    links.membrane_link,
                )?;
                for c in [DOUBLETS, DOUBLETS + 1] {
                    s.add_spring(
                        ring_at(&sheath_nodes, m, sj),
                        on(&beam_nodes[c], sj),
                        links.central_pair_link,
                    )?;
                }
            }
        }
        // Membrane and sheath networks: circumferential springs and, along the axis, axial
        // springs (membrane: a 2D fluid in shear, every node tied to a doublet) or crossed
        // diagonals (sheath: its nodes hang on central springs, the diagonals remove the
        // twist mechanism).
        for (rings, gamma, w, diagonals) in [
            (&membrane_nodes, config.surfaces.membrane, w_mem, false),
            (&sheath_nodes, config.surfaces.central_sheath, w_sh, true),
        ] {
            for i in 1..=n {
                let trib = if i == n { 0.5 * le } else { le };
                let d2 = w * w + le * le;
                let k_circ = gamma * trib / w;
                let k_diag = gamma * d2 * w / (2.0 * le * le * le);
                let k_axial = gamma * w / le;
                for m in 0..DOUBLETS {
                    let m1 = (m + 1) % DOUBLETS;
                    s.add_spring(Anchor::at(rings[i][m]), Anchor::at(rings[i][m1]), k_circ)?;
                    if diagonals {
                        s.add_spring(
                            Anchor::at(rings[i - 1][m]),
                            Anchor::at(rings[i][m1]),
                            k_diag,
                        )?;
                        s.add_spring(
                            Anchor::at(rings[i - 1][m1]),
                            Anchor::at(rings[i][m]),
                            k_diag,
                        )?;
                    } else {
                        s.add_spring(
                            Anchor::at(rings[i - 1][m]),
                            Anchor::at(rings[i][m]),
                            k_axial,
                        )?;
                    }
                }
            }
        }
        // Dynein stations.
        for (j, &sj) in link_stations.iter().enumerate() {
            let trib = if j + 1 == link_stations.len() && (sj - g.length).abs() < 1e-6 * spacing {
                0.5 * spacing
            } else {
                spacing
            };
            for m in 0..DOUBLETS {
                s.add_dynein(DyneinPair {
                    a: on(&beam_nodes[m], sj),
                    b: on(&beam_nodes[(m + 1) % DOUBLETS], sj),
                    pair: m,
                    arc_length: sj / units::LENGTH,
                    tributary_length: trib / units::LENGTH,
                });
            }
        }
        // Newton corrections along the filaments from the base; each ring node turns with
        // the doublet it is tied to (membrane) or with the central pair (sheath)
        let mut parents = vec![None; s.node_count()];
        for i in 1..=n {
            for b in &beam_nodes {
                parents[b[i]] = Some(Parent::Chain(b[i - 1]));
            }
            for m in 0..DOUBLETS {
                parents[membrane_nodes[i][m]] = Some(Parent::Carrier(beam_nodes[m][i]));
                parents[sheath_nodes[i][m]] = Some(Parent::Carrier(beam_nodes[DOUBLETS][i]));
            }
        }
        s.set_correction_parents(parents)?;
        // nodes were added station by station: a block-tridiagonal tangent
        let per_station = MICROTUBULES + 2 * DOUBLETS;
        s.set_node_stations((0..s.node_count()).map(|k| k / per_station).collect())?;
        Ok(Axoneme {
            config: *config,
            structure: s,
            beam_nodes,
            membrane_nodes,
            sheath_nodes,
            section,
            link_stations,
            wave_phases: [0.0; DOUBLETS],
            phase_offset: 0.0,
        })
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &AxonemeConfig {
        &self.config
    }

    /// Section rigidities of one microtubule (SI).
    pub fn microtubule_section(&self) -> &BeamSection {
        &self.section
    }

    /// The assembled structure.
    pub fn structure(&self) -> &Structure {
        &self.structure
    }

    /// The assembled structure, mutable (to apply nodal loads directly or step it).
    pub fn structure_mut(&mut self) -> &mut Structure {
        &mut self.structure
    }

    /// Number of centreline stations, n_B + 1 (base first).
    pub fn station_count(&self) -> usize {
        self.config.elements_per_microtubule + 1
    }

    /// Arc lengths of the link and dynein stations (m).
    pub fn link_stations(&self) -> &[f64] {
        &self.link_stations
    }

    /// Node of microtubule `b` (0..9 doublets, 9 and 10 the central pair) at station `i`.
    pub fn beam_node(&self, b: usize, i: usize) -> Option<usize> {
        self.beam_nodes.get(b).and_then(|v| v.get(i)).copied()
    }

    /// Membrane node of doublet angle `m` at station `i`.
    pub fn membrane_node(&self, i: usize, m: usize) -> Option<usize> {
        self.membrane_nodes.get(i).and_then(|v| v.get(m)).copied()
    }

    /// Central sheath node of angle `m` at station `i`.
    pub fn sheath_node(&self, i: usize, m: usize) -> Option<usize> {
        self.sheath_nodes.get(i).and_then(|v| v.get(m)).copied()
    }

    /// Set the dynein forcing of eq. 12 (nine waves, each with n_B + 1 spline coefficients).
    pub fn set_dynein(&mut self, forcing: &DyneinForcing) -> Result<()> {
        if forcing.waves.len() != DOUBLETS {
            return Err(AxonemeError::LengthMismatch {
                name: "waves",
                expected: DOUBLETS,
                actual: forcing.waves.len(),
            });
        }
        if !forcing.angular_frequency.is_finite() {
            return Err(AxonemeError::InvalidParameter {
                name: "angular_frequency",
                value: forcing.angular_frequency,
                reason: "must be finite",
            });
        }
        let n = self.station_count();
        let le = self.config.geometry.length / (n - 1) as f64;
        let knots: Vec<f64> = (0..n).map(|i| i as f64 * le).collect();
        let mut splines = Vec::with_capacity(DOUBLETS);
        for w in &forcing.waves {
            if w.amplitude.len() != n {
                return Err(AxonemeError::LengthMismatch {
                    name: "amplitude",
                    expected: n,
                    actual: w.amplitude.len(),
                });
            }
            for v in w.amplitude.iter().chain([&w.wavenumber, &w.phase]) {
                if !v.is_finite() {
                    return Err(AxonemeError::InvalidParameter {
                        name: "dynein wave",
                        value: *v,
                        reason: "must be finite",
                    });
                }
            }
            splines.push(CubicSpline::natural(&knots, &w.amplitude).ok_or(
                AxonemeError::InvalidParameter {
                    name: "amplitude",
                    value: n as f64,
                    reason: "needs at least two spline coefficients",
                },
            )?);
        }
        let stroke = match &forcing.stroke {
            Some(st) => Some(self.stroke_drive(st, &knots)?),
            None => None,
        };
        for (p, w) in self.wave_phases.iter_mut().zip(&forcing.waves) {
            *p = w.phase;
        }
        let offset = self.phase_offset;
        self.structure.stroke = stroke;
        let s = &mut self.structure;
        s.drive_frequency = forcing.angular_frequency * units::TIME;
        let stations: Vec<(usize, f64)> = s
            .dyneins()
            .iter()
            .map(|d| (d.pair, d.arc_length * units::LENGTH))
            .collect();
        for ((pair, sarc), drive) in stations.into_iter().zip(s.drive.iter_mut()) {
            let w = &forcing.waves[pair];
            drive.amplitude = splines[pair].eval(sarc) / units::FORCE_PER_LENGTH;
            drive.wavenumber = w.wavenumber / units::WAVENUMBER;
            drive.phase = w.phase + offset;
        }
        Ok(())
    }

    /// The stroke forcing at the dynein stations: its profiles (on the beam nodes at `knots`,
    /// m) splined to every station's arc length, in internal units.
    fn stroke_drive(&self, st: &StrokeForcing, knots: &[f64]) -> Result<StrokeDrive> {
        if st.cosine.len() != st.sine.len() {
            return Err(AxonemeError::LengthMismatch {
                name: "stroke sine harmonics",
                expected: st.cosine.len(),
                actual: st.sine.len(),
            });
        }
        let n = knots.len();
        let mut profiles = vec![&st.mean];
        for (c, s) in st.cosine.iter().zip(&st.sine) {
            profiles.push(c);
            profiles.push(s);
        }
        let mut splines = Vec::with_capacity(profiles.len());
        for p in profiles {
            if p.len() != n {
                return Err(AxonemeError::LengthMismatch {
                    name: "stroke profile",
                    expected: n,
                    actual: p.len(),
                });
            }
            if let Some(v) = p.iter().find(|v| !v.is_finite()) {
                return Err(AxonemeError::InvalidParameter {
                    name: "stroke profile",
                    value: *v,
                    reason: "must be finite",
                });
            }
            splines.push(
                CubicSpline::natural(knots, p).ok_or(AxonemeError::InvalidParameter {
                    name: "stroke profile",
                    value: n as f64,
                    reason: "needs at least two values",
                })?,
            );
        }
        let width = splines.len();
        let coefficients = self
            .structure
            .dyneins()
            .iter()
            .flat_map(|d| {
                let sarc = d.arc_length * units::LENGTH;
                splines
                    .iter()
                    .map(move |sp| sp.eval(sarc) / units::FORCE_PER_LENGTH)
            })
            .collect();
        Ok(StrokeDrive {
            activity: st.activity,
            width,
            coefficients,
            phase: self.phase_offset,
            scale: 1.0,
        })
    }

    /// The cilium's phase offset φ added to all nine waves (rad).
    pub fn phase(&self) -> f64 {
        self.phase_offset
    }

    /// Set the cilium's phase offset φ (rad), added to every wave's `φ^(m)`.
    pub fn set_phase(&mut self, phase: f64) -> Result<()> {
        if !phase.is_finite() {
            return Err(AxonemeError::InvalidParameter {
                name: "phase",
                value: phase,
                reason: "must be finite",
            });
        }
        self.phase_offset = phase;
        let s = &mut self.structure;
        let pairs: Vec<usize> = s.dyneins().iter().map(|d| d.pair).collect();
        for (pair, drive) in pairs.into_iter().zip(s.drive.iter_mut()) {
            drive.phase = self.wave_phases[pair] + phase;
        }
        if let Some(st) = &mut s.stroke {
            st.phase = phase;
        }
        Ok(())
    }

    /// Sliding δ of every dynein station (m), in station order: the separation of the two
    /// attachment points along the filaments, the displacement the motor force works on
    /// ([`crate::element::dynein`]); pass the values at the start of a step to
    /// [`Axoneme::dynein_step_work`] and [`Axoneme::phase_adaptation_work`].
    pub fn dynein_slidings(&self) -> Vec<f64> {
        let s = &self.structure;
        s.dyneins()
            .iter()
            .map(|d| d.slide(&s.x, &s.r) * units::LENGTH)
            .collect()
    }

    /// `Σ_stations F̂ Δδ [∫₀¹ cos, ∫₀¹ sin](a - ωΔt ξ) w(ξ) dξ` over the step from `time` by
    /// `step` (s), with `F̂` the station's force amplitude (eq. 12: `p(s)` times the tributary
    /// length), `Δδ` its sliding over the step (from `previous` to now) and `a` its phase at
    /// `time` less the cilium's phase offset; `integrals(a, ωΔt)` gives the two weighted
    /// integrals. The work at phase offset φ is `α cos φ - β sin φ` for the returned `(α, β)`.
    fn dynein_work_terms(
        &self,
        previous: &[f64],
        time: f64,
        step: f64,
        integrals: fn(f64, f64) -> (f64, f64),
    ) -> Result<(f64, f64)> {
        let now = self.dynein_slidings();
        if previous.len() != now.len() {
            return Err(AxonemeError::LengthMismatch {
                name: "previous dynein slidings",
                expected: now.len(),
                actual: previous.len(),
            });
        }
        let s = &self.structure;
        let omega = s.drive_frequency / units::TIME;
        let (mut alpha, mut beta) = (0.0, 0.0);
        for ((d, drive), (d1, d0)) in s
            .dyneins()
            .iter()
            .zip(&s.drive)
            .zip(now.iter().zip(previous))
        {
            let p = drive.amplitude * units::FORCE_PER_LENGTH;
            let k = drive.wavenumber / units::LENGTH;
            let sarc = d.arc_length * units::LENGTH;
            let trib = d.tributary_length * units::LENGTH;
            let base = drive.phase - self.phase_offset;
            let (c, sn) = integrals(k * sarc - omega * time + base, omega * step);
            let w = p * trib * (d1 - d0);
            alpha += w * c;
            beta += w * sn;
        }
        Ok((alpha, beta))
    }

    /// Mechanical work of the dynein forces (J) over the step from `time` (s) to
    /// `time + step`, between the slidings `previous` (from [`Axoneme::dynein_slidings`] at
    /// `time`) and the current ones: `Σ_m ∫ F_m(t) δ̇_m dt` with each station's force
    /// `F_m(t)` of eq. 12 and its sliding δ_m taken linear in time over the step,
    /// `Σ_m (δ_mⁿ⁺¹ - δ_mⁿ) ∫₀¹ F_m(tⁿ + ξΔt) dξ`, the integral exact. Divided by the step it
    /// is the mean dynein power over the step. Over a periodic beat it equals the work done on
    /// the fluid, to second order in the step (`tests/energy.rs`).
    pub fn dynein_step_work(&self, previous: &[f64], time: f64, step: f64) -> Result<f64> {
        let (alpha, beta) =
            self.dynein_work_terms(previous, time, step, crate::phase::mean_cos_sin)?;
        let (sp, cp) = self.phase_offset.sin_cos();
        let (stroke, _, _) = self.stroke_work_terms(previous, time, step, self.phase_offset)?;
        Ok(alpha * cp - beta * sp + stroke)
    }

    /// The stroke forcing's share of the work over the step from `time` by `step` (s) at the
    /// cilium phase `phase`: `Σ_stations Δδ ℓ (∫₀¹ F dξ, ∫₀¹ F ξ dξ, -∫₀¹ (∂F/∂τ) ξ dξ)` (J,
    /// J, J/rad), `ℓ` the tributary length ([`crate::stroke::step_integrals`]); zeros without
    /// a stroke forcing.
    fn stroke_work_terms(
        &self,
        previous: &[f64],
        time: f64,
        step: f64,
        phase: f64,
    ) -> Result<(f64, f64, f64)> {
        let s = &self.structure;
        let Some(st) = &s.stroke else {
            return Ok((0.0, 0.0, 0.0));
        };
        let now = self.dynein_slidings();
        if previous.len() != now.len() {
            return Err(AxonemeError::LengthMismatch {
                name: "previous dynein slidings",
                expected: now.len(),
                actual: previous.len(),
            });
        }
        let omega = s.drive_frequency / units::TIME;
        let (tau0, b) = (omega * time - phase, omega * step);
        let (mut w0, mut w1, mut dw) = (0.0, 0.0, 0.0);
        for (m, (d, (d1, d0))) in s.dyneins().iter().zip(now.iter().zip(previous)).enumerate() {
            let (i0, i1, i2) =
                crate::stroke::step_integrals(st.activity, d.pair, st.station(m), tau0, b);
            let w = units::FORCE_PER_LENGTH * d.tributary_length * units::LENGTH * (d1 - d0);
            w0 += w * i0;
            w1 += w * i1;
            dw -= w * i2;
        }
        Ok((w0, w1, dw))
    }

    /// The paper's dynein work `W(φ)` (J) and `W'(φ)` (J/rad) of Section 5, with its weight ξ
    /// ([`crate::phase`]), for the step from `time` (s) to `time + step`, between the slidings
    /// `previous` (from [`Axoneme::dynein_slidings`] at `time`) and the current ones, for the
    /// cilium phase offset `phase` (rad): the measure the phase update minimises. It is not
    /// the motors' work (about half of it for small steps): that is
    /// [`Axoneme::dynein_step_work`].
    pub fn phase_adaptation_work(
        &self,
        previous: &[f64],
        time: f64,
        step: f64,
        phase: f64,
    ) -> Result<(f64, f64)> {
        let (alpha, beta) =
            self.dynein_work_terms(previous, time, step, crate::phase::weighted_cos_sin)?;
        let (sp, cp) = phase.sin_cos();
        let (_, w, dw) = self.stroke_work_terms(previous, time, step, phase)?;
        Ok((alpha * cp - beta * sp + w, -alpha * sp - beta * cp + dw))
    }

    /// Apply Section 5's update to the cilium phase after a step from `time` by `step` whose
    /// starting slidings were `previous`; returns `(new phase, W at the old phase)` with the
    /// W of [`Axoneme::phase_adaptation_work`].
    pub fn adapt_phase(&mut self, previous: &[f64], time: f64, step: f64) -> Result<(f64, f64)> {
        let phi = self.phase_offset;
        let (w, dw) = self.phase_adaptation_work(previous, time, step, phi)?;
        let next = crate::phase::paper_phase_update(phi, w, dw)?;
        self.set_phase(next)?;
        Ok((next, w))
    }

    /// Set the loads on the n_B + 1 centreline stations (base first; the base entry acts on
    /// clamped nodes and is ignored). Each station's load is shared by its 9 membrane nodes.
    pub fn set_centreline_loads(&mut self, loads: &[CentrelineLoad]) -> Result<()> {
        let n = self.station_count();
        if loads.len() != n {
            return Err(AxonemeError::LengthMismatch {
                name: "centreline loads",
                expected: n,
                actual: loads.len(),
            });
        }
        let share = 1.0 / DOUBLETS as f64;
        for (i, l) in loads.iter().enumerate() {
            for m in 0..DOUBLETS {
                let node = self.membrane_nodes[i][m];
                self.structure.set_load(
                    node,
                    NodalLoad {
                        force: l.force * share,
                        moment: Vector3::zeros(),
                        resistance: l.resistance * share,
                        reference_velocity: l.reference_velocity,
                    },
                )?;
            }
        }
        Ok(())
    }

    /// Centreline positions (m), n_B + 1 stations from the base: the average of the eleven
    /// microtubule nodes of each station (the paper's `F`, Section 3.4).
    pub fn centreline(&self) -> Vec<Vector3<f64>> {
        (0..self.station_count())
            .map(|i| {
                self.beam_nodes
                    .iter()
                    .map(|b| self.structure.position(b[i]))
                    .sum::<Vector3<f64>>()
                    / MICROTUBULES as f64
            })
            .collect()
    }

    /// Centreline velocities (m/s), same stations and averaging as [`Axoneme::centreline`].
    pub fn centreline_velocity(&self) -> Vec<Vector3<f64>> {
        (0..self.station_count())
            .map(|i| {
                self.beam_nodes
                    .iter()
                    .map(|b| self.structure.velocity(b[i]))
                    .sum::<Vector3<f64>>()
                    / MICROTUBULES as f64
            })
            .collect()
    }

    /// The dynamic state (bit-exact snapshot).
    pub fn state(&self) -> AxonemeState {
        let (x, r, v, w) = self.structure.raw_state();
        AxonemeState {
            positions: x,
            rotations: r,
            velocities: v,
            angular_velocities: w,
            phase: self.phase_offset,
        }
    }

    /// Restore a state taken with [`Axoneme::state`] from an axoneme of the same
    /// configuration.
    pub fn set_state(&mut self, state: &AxonemeState) -> Result<()> {
        self.structure.set_raw_state(
            &state.positions,
            &state.rotations,
            &state.velocities,
            &state.angular_velocities,
        )?;
        self.set_phase(state.phase)
    }

    /// Static equilibrium under the current loads with the dynein forces frozen at `time` (s).
    pub fn solve_static(
        &mut self,
        time: f64,
        load_steps: usize,
        newton: &NewtonParameters,
    ) -> Result<SolveReport> {
        self.structure.solve_static(time, load_steps, newton)
    }

    /// One implicit step from `time` by `step` (s) with `integrator`.
    pub fn step(&mut self, integrator: &mut Bdf2, time: f64, step: f64) -> Result<SolveReport> {
        integrator.step(&mut self.structure, time, step)
    }
}
