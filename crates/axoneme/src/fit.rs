//! Least-squares fit of the dynein forces of eq. 12 to the observed beat (Section 3.4).
//!
//! The paper determines the spline coefficients `a^(m)` and wavenumbers `k^(m)` of all pairs
//! from `∂S/∂a = 0, ∂S/∂k = 0` with `S = Σ_l |F(X(tˡ)) - x(tˡ)|²`, `F` the centreline of the
//! microtubule nodes and `x` the observed shape. Each evaluation of `S` is a simulation of the
//! axoneme over a beat cycle in a fluid, so the fit uses a reduced, documented
//! parameterisation of eq. 12 ([`BeatParameters`]):
//!
//! - `p^(m)(s) = w_m P(s)`, with `w_m = sin(2π(m + ½)/9)` the sliding of pair m (A of doublet
//!   m to B of doublet m+1) per unit bend in the beat plane (the doublets sit at angles
//!   `2πm/9` from the beat direction), and `P(s)` a natural cubic spline through `K` equally
//!   spaced knots, evaluated at the beam nodes to give the `a^(m)`;
//! - one wavenumber `k` for all pairs;
//! - the phase origin of the observation, `φ_obs = ωt + ψ` (the paper's φ = 0 for the single
//!   cilium fixes the forcing's origin; the observed beat's origin is arbitrary).
//!
//! The per-pair refinement ([`BeatParameters::per_pair`]) frees what the paper fits pair by
//! pair: `a^(m)(s) = (w_m + b_m) P(s)` with an amplitude correction `b_m` of every pair (pair
//! 4, whose `w_4 = 0` does no in-plane sliding, can then act), and a wavenumber `k^(m)` of
//! every pair; the spline shape `P` stays shared.
//!
//! The minimisation is Levenberg-Marquardt on the residual vector (centreline minus observed
//! shape at every sample time and station, in units of L) with forward-difference Jacobians,
//! whose columns are simulated in parallel. A simulation that fails (Newton diverges: the
//! structure buckles) rejects the trial step like a cost increase; a Jacobian column whose
//! forward and backward perturbations both fail holds its unknown for that iteration.

use crate::axoneme::{Axoneme, CentrelineLoad};
use crate::config::{AxonemeConfig, DyneinForcing, DyneinWave, PairActivity, StrokeForcing};
use crate::error::{AxonemeError, Result};
use crate::observed::ObservedBeat;
use crate::solver::{Bdf2, NewtonParameters};
use crate::spline::CubicSpline;
use nalgebra::{DMatrix, DVector, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Number of doublet pairs.
const PAIRS: usize = 9;

/// Scale of the knot amplitudes in the fit's unknowns (N/m).
const FORCE_SCALE: f64 = 1e-4;

/// Bound `K_MAX` of the per-pair `|k^(m)| L`: two wavelengths per length (10 elements per
/// wavelength at the default n_B = 20).
const PAIR_WAVENUMBER_BOUND: f64 = 4.0 * PI;

/// Weight `w_m = sin(2π(m + ½)/9)` of pair m for bending in the beat plane: proportional to
/// the sliding between doublets m and m+1 when the axoneme bends towards +y.
pub fn pair_weight(m: usize) -> f64 {
    (2.0 * PI * (m as f64 + 0.5) / PAIRS as f64).sin()
}

/// Eq. 12 bending in the beat plane: every pair m with the amplitude `w_m profile` at the
/// beam nodes (N/m, see [`pair_weight`]), one wavenumber (rad/m), phase 0, at angular
/// frequency `omega` (rad/s).
pub fn in_plane_wave(profile: &[f64], wavenumber: f64, omega: f64) -> DyneinForcing {
    DyneinForcing {
        angular_frequency: omega,
        waves: (0..PAIRS)
            .map(|m| DyneinWave {
                amplitude: profile.iter().map(|p| p * pair_weight(m)).collect(),
                wavenumber,
                phase: 0.0,
            })
            .collect(),
        stroke: None,
    }
}

/// The fluid that loads the centreline: given the time (s), centreline positions (m) and
/// velocities (m/s), fill one [`CentrelineLoad`] per station. An `Err` stops the simulation.
pub trait CentrelineFluid: Sync {
    /// Loads for the coming step.
    fn loads(
        &self,
        time: f64,
        positions: &[Vector3<f64>],
        velocities: &[Vector3<f64>],
        out: &mut [CentrelineLoad],
    ) -> std::result::Result<(), String>;
}

/// A beat to fit: the centreline shape at a phase, length-normalised.
pub trait BeatTarget: Sync {
    /// `stations + 1` points `(x, h)` in units of L at equal arc-length fractions, base
    /// first, at phase `φ` (rad): `x` along the effective stroke, `h` height above the wall.
    fn shape(&self, phase: f64, stations: usize) -> Vec<(f64, f64)>;
}

impl BeatTarget for ObservedBeat {
    fn shape(&self, phase: f64, stations: usize) -> Vec<(f64, f64)> {
        ObservedBeat::shape(self, phase, stations)
    }
}

/// A fluid whose loads do not depend on the motion: the same [`CentrelineLoad`] per station
/// every step (e.g. [`CentrelineLoad::isotropic_drag`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantLoads(pub Vec<CentrelineLoad>);

impl CentrelineFluid for ConstantLoads {
    fn loads(
        &self,
        _time: f64,
        positions: &[Vector3<f64>],
        _velocities: &[Vector3<f64>],
        out: &mut [CentrelineLoad],
    ) -> std::result::Result<(), String> {
        if self.0.len() != positions.len() || out.len() != positions.len() {
            return Err(format!(
                "{} constant loads for {} stations",
                self.0.len(),
                positions.len()
            ));
        }
        out.copy_from_slice(&self.0);
        Ok(())
    }
}

/// How a beat cycle is simulated and sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleSetup {
    /// The structure.
    pub config: AxonemeConfig,
    /// Beat angular frequency ω (rad/s).
    pub angular_frequency: f64,
    /// BDF2 steps per beat period.
    pub steps_per_beat: usize,
    /// Whole beats simulated before the sampled one (the start transient decays).
    pub transient_beats: usize,
    /// Sample times per beat (must divide `steps_per_beat`).
    pub samples: usize,
    /// Newton parameters of the static start and the steps.
    pub newton: NewtonParameters,
}

impl CycleSetup {
    /// Check the counts.
    pub fn validate(&self) -> Result<()> {
        self.config.validate()?;
        if !(self.angular_frequency.is_finite() && self.angular_frequency > 0.0) {
            return Err(AxonemeError::InvalidParameter {
                name: "angular_frequency",
                value: self.angular_frequency,
                reason: "must be finite and > 0",
            });
        }
        if self.samples == 0
            || self.steps_per_beat == 0
            || !self.steps_per_beat.is_multiple_of(self.samples)
        {
            return Err(AxonemeError::InvalidParameter {
                name: "samples",
                value: self.samples as f64,
                reason: "must be >= 1 and divide steps_per_beat",
            });
        }
        self.newton.validate()
    }

    /// Beat period (s).
    pub fn period(&self) -> f64 {
        2.0 * PI / self.angular_frequency
    }
}

/// The reduced parameterisation of eq. 12 (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct BeatParameters {
    /// `P(s)` at `K` equally spaced knots from the base (s = 0) to the tip (s = L) (N/m).
    pub knots: Vec<f64>,
    /// Wavenumber `k` of all pairs (rad/m).
    pub wavenumber: f64,
    /// Phase origin of the observation `ψ`, `φ_obs = ωt + ψ` (rad).
    pub phase_shift: f64,
    /// Per-pair refinement (module docs): empty, or the amplitude corrections `b_m` of the 9
    /// pairs, `a^(m) = (w_m + b_m) P(s)`.
    pub pair_amplitudes: Vec<f64>,
    /// Empty, or the wavenumbers `k^(m)` of the 9 pairs (rad/m), which then replace
    /// `wavenumber`. Set together with `pair_amplitudes`.
    pub pair_wavenumbers: Vec<f64>,
}

impl BeatParameters {
    /// The reduced parameters (no per-pair refinement).
    pub fn reduced(knots: Vec<f64>, wavenumber: f64, phase_shift: f64) -> Self {
        BeatParameters {
            knots,
            wavenumber,
            phase_shift,
            pair_amplitudes: Vec::new(),
            pair_wavenumbers: Vec::new(),
        }
    }

    /// These parameters with the per-pair refinement started at the same forcing
    /// (`b_m = 0`, `k^(m) = k`), for a fit of the paper's `a^(m)`, `k^(m)`.
    pub fn per_pair(&self) -> Self {
        BeatParameters {
            pair_amplitudes: vec![0.0; PAIRS],
            pair_wavenumbers: vec![self.wavenumber; PAIRS],
            ..self.clone()
        }
    }

    /// Whether the per-pair refinement is on.
    pub fn is_per_pair(&self) -> bool {
        !self.pair_amplitudes.is_empty()
    }

    /// The dynein forcing of eq. 12 on the `nodes` = n_B + 1 beam nodes of a cilium of
    /// `length` (m), at angular frequency `omega` (rad/s); every φ^(m) = 0.
    pub fn forcing(&self, nodes: usize, length: f64, omega: f64) -> Result<DyneinForcing> {
        let refined = self.is_per_pair();
        if refined && (self.pair_amplitudes.len() != PAIRS || self.pair_wavenumbers.len() != PAIRS)
        {
            return Err(AxonemeError::LengthMismatch {
                name: "per-pair amplitudes and wavenumbers",
                expected: PAIRS,
                actual: self.pair_amplitudes.len().min(self.pair_wavenumbers.len()),
            });
        }
        let k = self.knots.len();
        let knots: Vec<f64> = (0..k)
            .map(|i| length * i as f64 / (k.max(2) - 1) as f64)
            .collect();
        let spline =
            CubicSpline::natural(&knots, &self.knots).ok_or(AxonemeError::InvalidParameter {
                name: "knots",
                value: k as f64,
                reason: "need at least two finite knot values",
            })?;
        let profile: Vec<f64> = (0..nodes)
            .map(|i| spline.eval(length * i as f64 / (nodes - 1) as f64))
            .collect();
        let mut forcing = in_plane_wave(&profile, self.wavenumber, omega);
        if refined {
            for (m, wave) in forcing.waves.iter_mut().enumerate() {
                let weight = pair_weight(m) + self.pair_amplitudes[m];
                wave.amplitude = profile.iter().map(|p| p * weight).collect();
                wave.wavenumber = self.pair_wavenumbers[m];
            }
        }
        Ok(forcing)
    }

    /// Scaled unknowns of the fit: knots / 1e-4 N/m, then k L (reduced) or the b_m and
    /// `atanh(k^(m) L / K_MAX)` (per pair: the wavenumbers stay within ±2 wavelengths per
    /// length, resolved by the mesh; a pair with almost no force, such as pair 4 at the start,
    /// otherwise gets a step as large as its damping allows), then ψ.
    fn to_unknowns(&self, length: f64) -> Vec<f64> {
        let mut u: Vec<f64> = self.knots.iter().map(|v| v / FORCE_SCALE).collect();
        if self.is_per_pair() {
            u.extend(&self.pair_amplitudes);
            u.extend(self.pair_wavenumbers.iter().map(|k| {
                (k * length / PAIR_WAVENUMBER_BOUND)
                    .clamp(-0.999, 0.999)
                    .atanh()
            }));
        } else {
            u.push(self.wavenumber * length);
        }
        u.push(self.phase_shift);
        u
    }

    /// The parameters of unknowns `u` laid out like those of `self`.
    fn with_unknowns(&self, u: &[f64], length: f64) -> Self {
        let extra = if self.is_per_pair() { 2 * PAIRS } else { 1 };
        let k = u.len() - extra - 1;
        let knots = u[..k].iter().map(|v| v * FORCE_SCALE).collect();
        let phase_shift = u[u.len() - 1].rem_euclid(2.0 * PI);
        if self.is_per_pair() {
            let pair_wavenumbers: Vec<f64> = u[k + PAIRS..k + 2 * PAIRS]
                .iter()
                .map(|v| PAIR_WAVENUMBER_BOUND * v.tanh() / length)
                .collect();
            BeatParameters {
                knots,
                // the mean, for reports; the forcing uses the k^(m)
                wavenumber: pair_wavenumbers.iter().sum::<f64>() / PAIRS as f64,
                phase_shift,
                pair_amplitudes: u[k..k + PAIRS].to_vec(),
                pair_wavenumbers,
            }
        } else {
            BeatParameters::reduced(knots, u[k] / length, phase_shift)
        }
    }
}

/// A parameterisation of the dynein forcing that [`fit`] can fit.
pub trait FitParameters: Clone + Send + Sync {
    /// The forcing on the `nodes` = n_B + 1 beam nodes of a cilium of `length` (m), at
    /// angular frequency `omega` (rad/s).
    fn forcing(&self, nodes: usize, length: f64, omega: f64) -> Result<DyneinForcing>;
    /// The phase origin ψ of the observation, `φ_obs = ωt + ψ` (rad).
    fn phase_shift(&self) -> f64;
    /// Whether ψ is fitted: then it is the last of the unknowns.
    fn fits_phase_shift(&self) -> bool;
    /// The scaled unknowns of the fit.
    fn to_unknowns(&self, length: f64) -> Vec<f64>;
    /// The parameters of unknowns `u` laid out like those of `self`.
    fn with_unknowns(&self, u: &[f64], length: f64) -> Self;
}

impl FitParameters for BeatParameters {
    fn forcing(&self, nodes: usize, length: f64, omega: f64) -> Result<DyneinForcing> {
        BeatParameters::forcing(self, nodes, length, omega)
    }
    fn phase_shift(&self) -> f64 {
        self.phase_shift
    }
    fn fits_phase_shift(&self) -> bool {
        true
    }
    fn to_unknowns(&self, length: f64) -> Vec<f64> {
        BeatParameters::to_unknowns(self, length)
    }
    fn with_unknowns(&self, u: &[f64], length: f64) -> Self {
        BeatParameters::with_unknowns(self, u, length)
    }
}

/// The stroke forcing's parameters ([`crate::stroke`], eq. 12 off): the time mean and
/// harmonics 1..H of the bend force `f(s, τ)`, each profile a natural cubic spline through
/// `K` equally spaced knots from the base to the tip. The observation's phase origin ψ is
/// held: with every harmonic free, a shift of the forcing's time origin is a change of the
/// harmonics' coefficients, so ψ is not identifiable beside them.
#[derive(Debug, Clone, PartialEq)]
pub struct StrokeParameters {
    /// How the pairs carry the bend force.
    pub activity: PairActivity,
    /// Harmonics H.
    pub harmonics: usize,
    /// Knot values (N/m), profile by profile in the order `c₀, c₁, s₁, c₂, s₂, ...`, `K`
    /// knots each, base first.
    pub values: Vec<f64>,
    /// Phase origin of the observation ψ (rad), held.
    pub phase_shift: f64,
}

impl StrokeParameters {
    /// Knots per profile K.
    pub fn knots(&self) -> usize {
        self.values.len() / (1 + 2 * self.harmonics)
    }

    /// Profile `i` (`0`: mean, `2n - 1`: cₙ, `2n`: sₙ) at the knots.
    pub fn profile(&self, i: usize) -> &[f64] {
        let k = self.knots();
        &self.values[i * k..(i + 1) * k]
    }

    /// The largest bend force `|f|` over the knots and `samples` phases of a beat (N/m).
    pub fn peak_bend(&self, samples: usize) -> f64 {
        let k = self.knots();
        let mut peak: f64 = 0.0;
        for l in 0..samples {
            let tau = 2.0 * PI * l as f64 / samples as f64;
            for j in 0..k {
                let c: Vec<f64> = (0..1 + 2 * self.harmonics)
                    .map(|i| self.profile(i)[j])
                    .collect();
                peak = peak.max(crate::stroke::bend(&c, tau).abs());
            }
        }
        peak
    }
}

impl FitParameters for StrokeParameters {
    fn forcing(&self, nodes: usize, length: f64, omega: f64) -> Result<DyneinForcing> {
        let k = self.knots();
        if k < 2 || self.values.len() != k * (1 + 2 * self.harmonics) {
            return Err(AxonemeError::InvalidParameter {
                name: "stroke knot values",
                value: self.values.len() as f64,
                reason: "need (1 + 2 harmonics) profiles of at least 2 knots each",
            });
        }
        let knots: Vec<f64> = (0..k).map(|i| length * i as f64 / (k - 1) as f64).collect();
        let at_nodes = |i: usize| -> Result<Vec<f64>> {
            let sp = CubicSpline::natural(&knots, self.profile(i)).ok_or(
                AxonemeError::InvalidParameter {
                    name: "stroke knot values",
                    value: k as f64,
                    reason: "need finite knot values",
                },
            )?;
            Ok((0..nodes)
                .map(|j| sp.eval(length * j as f64 / (nodes - 1) as f64))
                .collect())
        };
        let mut forcing = DyneinForcing::off(nodes);
        forcing.angular_frequency = omega;
        forcing.stroke = Some(StrokeForcing {
            activity: self.activity,
            mean: at_nodes(0)?,
            cosine: (1..=self.harmonics)
                .map(|n| at_nodes(2 * n - 1))
                .collect::<Result<_>>()?,
            sine: (1..=self.harmonics)
                .map(|n| at_nodes(2 * n))
                .collect::<Result<_>>()?,
        });
        Ok(forcing)
    }
    fn phase_shift(&self) -> f64 {
        self.phase_shift
    }
    fn fits_phase_shift(&self) -> bool {
        false
    }
    fn to_unknowns(&self, _length: f64) -> Vec<f64> {
        self.values.iter().map(|v| v / FORCE_SCALE).collect()
    }
    fn with_unknowns(&self, u: &[f64], _length: f64) -> Self {
        StrokeParameters {
            values: u.iter().map(|v| v * FORCE_SCALE).collect(),
            ..self.clone()
        }
    }
}

/// Tangent angle per bend force (rad per N/m) of the sliding-filament regime, `θ ≈ M/K`
/// (docs/axoneme.md): measured on the static equilibrium of `setup`'s structure under a
/// uniform signed bend force `f` (N/m), as the mean tangent angle of the centreline segments
/// between a quarter and three quarters of the length, divided by `f`.
pub fn bend_gain(setup: &CycleSetup, f: f64) -> Result<f64> {
    setup.validate()?;
    let nodes = setup.config.elements_per_microtubule + 1;
    let mut forcing = DyneinForcing::off(nodes);
    forcing.angular_frequency = setup.angular_frequency;
    forcing.stroke = Some(StrokeForcing {
        activity: PairActivity::Signed,
        mean: vec![f; nodes],
        cosine: Vec::new(),
        sine: Vec::new(),
    });
    let mut ax = Axoneme::new(&setup.config)?;
    ax.set_dynein(&forcing)?;
    ax.solve_static(0.0, 4, &setup.newton)?;
    let c = ax.centreline();
    let n = c.len() - 1;
    let (lo, hi) = (n / 4, 3 * n / 4);
    let mean = (lo..hi)
        .map(|j| {
            let d = c[j + 1] - c[j];
            d.y.atan2(d.x)
        })
        .sum::<f64>()
        / (hi - lo) as f64;
    Ok(mean / f)
}

/// The quasi-static start of the stroke fit: the bend force whose local tangent angle
/// `gain · f` (rad, [`bend_gain`]) is the target's at every segment midpoint and at
/// `samples` phases `ωt = 2πl/samples` (observed phase `ωt + ψ`), projected on `K` knots
/// (least squares in s) and harmonics 0..H (the discrete Fourier coefficients, exact for
/// H < samples/2). The drag's lag behind the force and the base layer are left out.
#[allow(clippy::too_many_arguments)]
pub fn quasi_static_stroke(
    target: &dyn BeatTarget,
    stations: usize,
    samples: usize,
    knots: usize,
    harmonics: usize,
    activity: PairActivity,
    phase_shift: f64,
    gain: f64,
) -> Result<StrokeParameters> {
    if knots < 2 || stations < 2 || 2 * harmonics >= samples {
        return Err(AxonemeError::InvalidParameter {
            name: "knots",
            value: knots as f64,
            reason: "need >= 2 knots, >= 2 stations and harmonics < samples / 2",
        });
    }
    // angles θ[l][j] at the segment midpoints
    let angles: Vec<Vec<f64>> = (0..samples)
        .map(|l| {
            let phase = 2.0 * PI * l as f64 / samples as f64 + phase_shift;
            let shape = target.shape(phase, stations);
            shape
                .windows(2)
                .map(|w| (w[1].0 - w[0].0).atan2(w[1].1 - w[0].1))
                .collect()
        })
        .collect();
    // the cardinal splines through the knots, at the midpoints
    let knot_s: Vec<f64> = (0..knots).map(|i| i as f64 / (knots - 1) as f64).collect();
    let mids: Vec<f64> = (0..stations)
        .map(|j| (j as f64 + 0.5) / stations as f64)
        .collect();
    let mut basis = DMatrix::<f64>::zeros(stations, knots);
    for i in 0..knots {
        let mut e = vec![0.0; knots];
        e[i] = 1.0;
        let sp = CubicSpline::natural(&knot_s, &e).ok_or(AxonemeError::InvalidParameter {
            name: "knots",
            value: knots as f64,
            reason: "no spline through the knots",
        })?;
        for (j, s) in mids.iter().enumerate() {
            basis[(j, i)] = sp.eval(*s);
        }
    }
    let normal = (basis.transpose() * &basis)
        .cholesky()
        .ok_or(AxonemeError::InvalidParameter {
            name: "knots",
            value: knots as f64,
            reason: "more knots than the stations resolve",
        })?;
    let mut values = Vec::with_capacity(knots * (1 + 2 * harmonics));
    for i in 0..1 + 2 * harmonics {
        let n = i.div_ceil(2) as f64;
        let profile = DVector::from_iterator(
            stations,
            (0..stations).map(|j| {
                let mut v = 0.0;
                for (l, a) in angles.iter().enumerate() {
                    let tau = 2.0 * PI * l as f64 / samples as f64;
                    let w = match i {
                        0 => 1.0,
                        _ if i % 2 == 1 => 2.0 * (n * tau).cos(),
                        _ => 2.0 * (n * tau).sin(),
                    };
                    v += w * a[j];
                }
                v / samples as f64 / gain
            }),
        );
        let fit = normal.solve(&(basis.transpose() * profile));
        values.extend(fit.iter());
    }
    Ok(StrokeParameters {
        activity,
        harmonics,
        values,
        phase_shift,
    })
}

/// Centreline shapes over the sampled beat.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulatedCycle {
    /// Sample times (s), `samples` of them over one period.
    pub times: Vec<f64>,
    /// Centreline positions (m) at each sample time, base first.
    pub shapes: Vec<Vec<Vector3<f64>>>,
    /// Newton iterations over the whole simulation.
    pub newton_iterations: usize,
}

/// Simulate `setup.transient_beats + 1` beats of the axoneme under `forcing` in `fluid`,
/// starting from the static equilibrium of the forces at t = 0, and sample the last one.
pub fn simulate_cycle(
    setup: &CycleSetup,
    forcing: &DyneinForcing,
    fluid: &dyn CentrelineFluid,
) -> Result<SimulatedCycle> {
    setup.validate()?;
    let mut ax = Axoneme::new(&setup.config)?;
    ax.set_dynein(forcing)?;
    let n = ax.station_count();
    let mut loads = vec![CentrelineLoad::zero(); n];
    let apply = |ax: &mut Axoneme, loads: &mut [CentrelineLoad], t: f64| -> Result<()> {
        fluid
            .loads(t, &ax.centreline(), &ax.centreline_velocity(), loads)
            .map_err(|message| AxonemeError::Fluid { time: t, message })?;
        ax.set_centreline_loads(loads)
    };
    apply(&mut ax, &mut loads, 0.0)?;
    let mut iterations = ax.solve_static(0.0, 4, &setup.newton)?.iterations;
    let mut bdf = Bdf2::new(setup.newton)?;
    let dt = setup.period() / setup.steps_per_beat as f64;
    let start = setup.transient_beats * setup.steps_per_beat;
    let every = setup.steps_per_beat / setup.samples;
    let mut cycle = SimulatedCycle {
        times: Vec::with_capacity(setup.samples),
        shapes: Vec::with_capacity(setup.samples),
        newton_iterations: 0,
    };
    for k in 0..start + setup.steps_per_beat {
        if k >= start && (k - start).is_multiple_of(every) {
            cycle.times.push(k as f64 * dt);
            cycle.shapes.push(ax.centreline());
        }
        let t = k as f64 * dt;
        apply(&mut ax, &mut loads, t)?;
        iterations += ax.step(&mut bdf, t, dt)?.iterations;
    }
    cycle.newton_iterations = iterations;
    Ok(cycle)
}

/// Residuals of `cycle` against `target` with phase origin `phase_shift`: for every
/// sample l and station j ≥ 1, the three components of `(F_j(tˡ) - x_j(ωtˡ + ψ))/L`, the
/// target shape placed with its height along the cilium axis x and its stroke along y.
pub fn residuals(
    cycle: &SimulatedCycle,
    target: &dyn BeatTarget,
    length: f64,
    omega: f64,
    phase_shift: f64,
) -> Vec<f64> {
    let mut r = Vec::with_capacity(cycle.shapes.len() * 3 * cycle.shapes[0].len());
    for (t, shape) in cycle.times.iter().zip(&cycle.shapes) {
        let stations = shape.len() - 1;
        let observed = target.shape(omega * t + phase_shift, stations);
        for (p, &(x, h)) in shape.iter().zip(&observed).skip(1) {
            r.push(p.x / length - h);
            r.push(p.y / length - x);
            r.push(p.z / length);
        }
    }
    r
}

/// RMS centreline distance (units of L) of a residual vector from [`residuals`].
pub fn rms_distance(residuals: &[f64]) -> f64 {
    let points = residuals.len() / 3;
    (residuals.iter().map(|v| v * v).sum::<f64>() / points as f64).sqrt()
}

/// The phase origin ψ that minimises the RMS distance of `cycle` to `target`, by a scan of
/// `scan` equal steps refined by golden-section search; returns `(ψ, rms)`.
pub fn best_phase_shift(
    cycle: &SimulatedCycle,
    target: &dyn BeatTarget,
    length: f64,
    omega: f64,
    scan: usize,
) -> (f64, f64) {
    let cost = |psi: f64| rms_distance(&residuals(cycle, target, length, omega, psi));
    let h = 2.0 * PI / scan as f64;
    let (mut best, mut best_cost) = (0.0, f64::INFINITY);
    for i in 0..scan {
        let psi = i as f64 * h;
        let c = cost(psi);
        if c < best_cost {
            (best, best_cost) = (psi, c);
        }
    }
    let (mut a, mut b) = (best - h, best + h);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..40 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if cost(c) < cost(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let psi = (0.5 * (a + b)).rem_euclid(2.0 * PI);
    (psi, cost(psi))
}

/// The asymmetry of a beat from its tip path, sampled at equal times over one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrokeMetrics {
    /// Signed area enclosed by the tip path in the (x, h) plane (units of L²), positive
    /// anticlockwise with x to the right and h up. The observed sense is clockwise (negative):
    /// out high in +x (the effective stroke), back low in -x (the recovery).
    pub area: f64,
    /// Fraction of the cycle in which the tip moves in +x (the effective stroke).
    pub effective_fraction: f64,
    /// Highest tip during the recovery (tip moving in -x), units of L.
    pub recovery_height: f64,
    /// Highest tip during the effective stroke, units of L.
    pub effective_height: f64,
    /// Tip sweep in x, units of L.
    pub sweep: f64,
}

impl StrokeMetrics {
    /// The metrics of the tip positions `(x, h)` (units of L) at equal times over a cycle.
    pub fn of(tips: &[(f64, f64)]) -> Self {
        let n = tips.len();
        let (mut area, mut forward) = (0.0, 0usize);
        let (mut rec, mut eff) = (f64::MIN, f64::MIN);
        for l in 0..n {
            let (a, b) = (tips[l], tips[(l + 1) % n]);
            // the shoelace term; anticlockwise (x right, h up) is positive
            area += 0.5 * (a.0 * b.1 - b.0 * a.1);
            let height = 0.5 * (a.1 + b.1);
            if b.0 > a.0 {
                forward += 1;
                eff = eff.max(height);
            } else {
                rec = rec.max(height);
            }
        }
        let xs = tips.iter().map(|t| t.0);
        let sweep = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
        StrokeMetrics {
            area,
            effective_fraction: forward as f64 / n as f64,
            recovery_height: rec,
            effective_height: eff,
            sweep,
        }
    }

    /// The metrics of a simulated cycle (tip `y` along the stroke, `x` the height).
    pub fn of_cycle(cycle: &SimulatedCycle, length: f64) -> Self {
        let tips: Vec<(f64, f64)> = cycle
            .shapes
            .iter()
            .map(|s| {
                let t = s.last().copied().unwrap_or_default();
                (t.y / length, t.x / length)
            })
            .collect();
        Self::of(&tips)
    }

    /// The metrics of `target` at `samples` equal phases.
    pub fn of_target(target: &dyn BeatTarget, samples: usize) -> Self {
        let tips: Vec<(f64, f64)> = (0..samples)
            .map(|l| {
                let shape = target.shape(2.0 * PI * l as f64 / samples as f64, 20);
                shape[20]
            })
            .collect();
        Self::of(&tips)
    }
}

/// One accepted Levenberg-Marquardt iterate, for progress reports.
#[derive(Debug, Clone, PartialEq)]
pub struct FitProgress<P = BeatParameters> {
    /// Iteration (0: the initial guess).
    pub iteration: usize,
    /// RMS centreline distance (units of L).
    pub rms: f64,
    /// Damping parameter λ after the iteration.
    pub damping: f64,
    /// Simulations so far.
    pub simulations: usize,
    /// The parameters.
    pub parameters: P,
}

/// Why [`fit`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitStop {
    /// An accepted step lowered the RMS by less than the relative tolerance.
    Tolerance,
    /// The iteration limit was reached.
    MaxIterations,
    /// No trial step lowered the cost before the damping exceeded 1e8: every step along the
    /// descent direction failed to simulate (the structure buckles) or raised the cost.
    Damping,
}

/// Result of [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct FitReport<P = BeatParameters> {
    /// The best parameters found.
    pub parameters: P,
    /// Their simulated cycle.
    pub cycle: SimulatedCycle,
    /// RMS centreline distance to the observed beat (units of L).
    pub rms: f64,
    /// Accepted iterations.
    pub iterations: usize,
    /// Simulations run (including failed ones).
    pub simulations: usize,
    /// Trial simulations that failed (rejected steps).
    pub failed_simulations: usize,
    /// RMS after each accepted iteration, the initial guess first.
    pub history: Vec<f64>,
    /// Why the iteration stopped.
    pub stop: FitStop,
}

/// Levenberg-Marquardt fit of [`BeatParameters`] to `target` from `initial`; at most `max_iterations`
/// Jacobian evaluations; stops when an accepted step lowers the RMS by less than
/// `relative_tolerance` or the damping exceeds 1e8. `progress` sees every accepted iterate.
pub fn fit<P: FitParameters>(
    setup: &CycleSetup,
    target: &dyn BeatTarget,
    initial: &P,
    fluid: &dyn CentrelineFluid,
    max_iterations: usize,
    relative_tolerance: f64,
    progress: &mut dyn FnMut(&FitProgress<P>),
) -> Result<FitReport<P>> {
    setup.validate()?;
    let length = setup.config.geometry.length;
    let omega = setup.angular_frequency;
    let nodes = setup.config.elements_per_microtubule + 1;
    let simulate = |u: &[f64]| -> Result<(SimulatedCycle, Vec<f64>)> {
        let p = initial.with_unknowns(u, length);
        let cycle = simulate_cycle(setup, &p.forcing(nodes, length, omega)?, fluid)?;
        let r = residuals(&cycle, target, length, omega, p.phase_shift());
        Ok((cycle, r))
    };
    let mut u = initial.to_unknowns(length);
    let n = u.len();
    let (mut cycle, mut r) = simulate(&u)?;
    let mut simulations = 1;
    let mut failed = 0;
    let cost = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
    let mut c = cost(&r);
    let mut history = vec![rms_distance(&r)];
    let mut lambda = 1e-2;
    progress(&FitProgress {
        iteration: 0,
        rms: history[0],
        damping: lambda,
        simulations,
        parameters: initial.with_unknowns(&u, length),
    });
    let mut iterations = 0;
    let mut stop = FitStop::MaxIterations;
    let h = 1e-2;
    'outer: while iterations < max_iterations {
        // Jacobian: forcing columns simulated in parallel, the phase column from the cycle.
        let phase = usize::from(initial.fits_phase_shift());
        let columns: Vec<std::result::Result<Vec<f64>, usize>> = (0..n - phase)
            .into_par_iter()
            .map(|j| {
                let mut up = u.clone();
                up[j] += h;
                match simulate(&up) {
                    Ok((_, rp)) => Ok(rp.iter().zip(&r).map(|(a, b)| (a - b) / h).collect()),
                    Err(_) => {
                        // beyond a stability limit: backward difference; failing both ways,
                        // the unknown is held for this iteration (a zero column)
                        up[j] = u[j] - h;
                        match simulate(&up) {
                            Ok((_, rm)) => {
                                Ok(r.iter().zip(&rm).map(|(a, b)| (a - b) / h).collect())
                            }
                            Err(_) => Err(r.len()),
                        }
                    }
                }
            })
            .collect();
        simulations += n - phase;
        let m = r.len();
        let mut jac = DMatrix::<f64>::zeros(m, n);
        for (j, col) in columns.into_iter().enumerate() {
            match col {
                Ok(col) => jac.column_mut(j).copy_from_slice(&col),
                Err(_) => failed += 2,
            }
        }
        if phase == 1 {
            let psi = u[n - 1];
            let rp = residuals(&cycle, target, length, omega, psi + h);
            for i in 0..m {
                jac[(i, n - 1)] = (rp[i] - r[i]) / h;
            }
        }
        let rv = DVector::from_column_slice(&r);
        let jtj = jac.transpose() * &jac;
        let g = jac.transpose() * rv;
        loop {
            let mut a = jtj.clone();
            for i in 0..n {
                a[(i, i)] += lambda * jtj[(i, i)].max(1e-12);
            }
            let Some(step) = a.cholesky().map(|ch| ch.solve(&(-&g))) else {
                lambda *= 4.0;
                continue;
            };
            let trial: Vec<f64> = u.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            simulations += 1;
            match simulate(&trial) {
                Ok((tc, tr)) if cost(&tr) < c => {
                    let old = history.last().copied().unwrap_or(f64::INFINITY);
                    u = trial;
                    cycle = tc;
                    r = tr;
                    c = cost(&r);
                    lambda = (lambda / 3.0).max(1e-7);
                    iterations += 1;
                    let rms = rms_distance(&r);
                    history.push(rms);
                    progress(&FitProgress {
                        iteration: iterations,
                        rms,
                        damping: lambda,
                        simulations,
                        parameters: initial.with_unknowns(&u, length),
                    });
                    if old - rms < relative_tolerance * old {
                        stop = FitStop::Tolerance;
                        break 'outer;
                    }
                    break;
                }
                Ok(_) => lambda *= 4.0,
                Err(_) => {
                    failed += 1;
                    lambda *= 4.0;
                }
            }
            if lambda > 1e8 {
                stop = FitStop::Damping;
                break 'outer;
            }
        }
    }
    Ok(FitReport {
        parameters: initial.with_unknowns(&u, length),
        rms: rms_distance(&r),
        cycle,
        iterations,
        simulations,
        failed_simulations: failed,
        history,
        stop,
    })
}

#[cfg(test)]
mod tests {
    use super::BeatParameters;

    /// The unknowns of both layouts give back the parameters (ψ wrapped to [0, 2π)).
    #[test]
    fn unknowns_round_trip() {
        let l = 7e-6;
        let reduced = BeatParameters::reduced(vec![3e-4, 5e-4, 4e-4], 4e5, 1.5);
        let mut pair = reduced.per_pair();
        for m in 0..9 {
            pair.pair_amplitudes[m] = 0.1 * m as f64 - 0.3;
            pair.pair_wavenumbers[m] = 4e5 + 1e4 * m as f64;
        }
        pair.wavenumber = pair.pair_wavenumbers.iter().sum::<f64>() / 9.0;
        for p in [reduced, pair] {
            let u = p.to_unknowns(l);
            assert_eq!(u.len(), if p.is_per_pair() { 3 + 18 + 1 } else { 3 + 2 });
            let q = p.with_unknowns(&u, l);
            let close = |a: &[f64], b: &[f64]| {
                a.len() == b.len()
                    && a.iter()
                        .zip(b)
                        .all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1e-12))
            };
            assert!(close(&q.knots, &p.knots), "{q:?}");
            assert!(close(&q.pair_amplitudes, &p.pair_amplitudes), "{q:?}");
            assert!(close(&q.pair_wavenumbers, &p.pair_wavenumbers), "{q:?}");
            assert!((q.wavenumber - p.wavenumber).abs() < 1e-9 * p.wavenumber);
            assert!((q.phase_shift - p.phase_shift).abs() < 1e-15);
        }
    }
}
