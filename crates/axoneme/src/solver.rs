//! Solvers for eq. 17, `M Ẍ + f_int(X) = F_fluid + F_dynein`:
//!
//! * [`Structure::solve_static`]: Newton on the tangent `K_m + K_G` with load stepping;
//! * [`Bdf2`]: implicit second-order backward differentiation with Newton (the default
//!   integrator; the nodal resistance of [`crate::structure::NodalLoad`] enters the Jacobian, so
//!   fluid drag is implicit);
//! * [`Rk23`]: the paper's explicit second-order Runge-Kutta advanced with a third-order error
//!   estimate and variable steps (Section 4.4), a reference for short windows.

use crate::error::{AxonemeError, Result, positive};
use crate::structure::{Assembly, Structure};
use crate::units;

/// Tunables of the Newton iterations (numerical, not physical).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NewtonParameters {
    /// Maximum Newton iterations per load step or time step.
    pub max_iterations: usize,
    /// Convergence when the largest translational correction is below this (m). Default
    /// 1e-12 m, 1e-6 of the 1 µm scale of a beat: Newton converges quadratically there (the
    /// next correction of a beat step is below 1e-14 m), so the error left is far smaller.
    pub displacement_tolerance: f64,
    /// ... and the largest rotational correction below this (rad). Default 1e-7 rad: it moves
    /// a point 100 nm off the node (a link's lever) by 1e-14 m.
    pub rotation_tolerance: f64,
    /// Alternatively, convergence when the largest nodal force residual is below this (N)...
    pub force_tolerance: f64,
    /// ... and the largest nodal moment residual below this (N·m).
    pub moment_tolerance: f64,
    /// Keeping the Jacobian (BDF2 steps): the factorisation of a step's first iteration is
    /// kept for its next iterations (chord iterations: a force assembly and a solve, where a
    /// fresh Jacobian costs a tangent assembly and a factorisation) while each correction is
    /// at most this fraction of the one before; a correction that contracts less gets a fresh
    /// Jacobian for the next iteration. `0` is full Newton (a fresh Jacobian every
    /// iteration). Default 0.5: more but cheaper iterations and fewer factorisations than full
    /// Newton, and less wall time on the axoneme's beats (`docs/axoneme.md`, "Speed of one
    /// beat"). A step that fails with a kept Jacobian is tried again with full Newton before
    /// it is split. Must lie in [0, 1).
    #[serde(default = "default_jacobian_contraction")]
    pub jacobian_contraction: f64,
    /// Newton solves with the symmetric part `(J + Jᵀ)/2` of the tangent (default `true`),
    /// factorised by block `LDLᵀ`, about half the floating-point work of the block LU of `J`
    /// (`crate::block`; structures with stations, such as the axoneme; others always use
    /// `J`). `J` is unsymmetric away from equilibrium through the spin terms of the rotations
    /// and the follower dynein forces. The symmetric part is often
    /// indefinite, and the `LDLᵀ` has no pivoting: where a pivot is zero or the factor grows
    /// beyond 1e6, that factorisation is the LU of `J` instead. The converged state does not
    /// depend on this choice, only the path to it. Where the skew part of `J` is large
    /// against the softest modes of the symmetric part (modes without drag and with little
    /// mass, such as the axoneme's internal ones, which halving the step hardly stiffens),
    /// Newton with the symmetric part does not contract; a BDF2 step that fails with it down
    /// to its smallest split is therefore tried again with `J` (`docs/axoneme.md`, "Time
    /// integration and Newton").
    #[serde(default = "default_symmetric_tangent")]
    pub symmetric_tangent: bool,
}

fn default_symmetric_tangent() -> bool {
    true
}

fn default_jacobian_contraction() -> f64 {
    0.5
}

impl Default for NewtonParameters {
    fn default() -> Self {
        NewtonParameters {
            max_iterations: 25,
            displacement_tolerance: 1e-12,
            rotation_tolerance: 1e-7,
            force_tolerance: 1e-23,
            moment_tolerance: 1e-29,
            jacobian_contraction: default_jacobian_contraction(),
            symmetric_tangent: default_symmetric_tangent(),
        }
    }
}

impl NewtonParameters {
    pub(crate) fn validate(&self) -> Result<()> {
        if self.max_iterations == 0 {
            return Err(AxonemeError::InvalidParameter {
                name: "max_iterations",
                value: 0.0,
                reason: "must be >= 1",
            });
        }
        positive("displacement_tolerance", self.displacement_tolerance)?;
        positive("rotation_tolerance", self.rotation_tolerance)?;
        positive("force_tolerance", self.force_tolerance)?;
        positive("moment_tolerance", self.moment_tolerance)?;
        if !(0.0..1.0).contains(&self.jacobian_contraction) {
            return Err(AxonemeError::InvalidParameter {
                name: "jacobian_contraction",
                value: self.jacobian_contraction,
                reason: "must lie in [0, 1)",
            });
        }
        Ok(())
    }

    /// Largest correction in units of the tolerances.
    fn scaled_size(&self, delta: &[f64], rot: &[bool]) -> f64 {
        let dt = self.displacement_tolerance / units::LENGTH;
        delta
            .iter()
            .zip(rot)
            .map(|(d, r)| {
                if *r {
                    d.abs() / self.rotation_tolerance
                } else {
                    d.abs() / dt
                }
            })
            .fold(0.0, f64::max)
    }

    fn residual_converged(&self, force: f64, moment: f64) -> bool {
        force <= self.force_tolerance && moment <= self.moment_tolerance
    }

    /// Whether every correction is within its tolerance.
    fn converged(&self, delta: &[f64], rot: &[bool]) -> bool {
        self.scaled_size(delta, rot) <= 1.0
    }
}

/// What a solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveReport {
    /// Total Newton iterations.
    pub iterations: usize,
    /// Jacobian factorisations (equal to `iterations` for full Newton).
    pub factorisations: usize,
    /// Largest force residual at the last assembled iterate (N).
    pub force_residual: f64,
    /// Largest moment residual at the last assembled iterate (N·m).
    pub moment_residual: f64,
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl Structure {
    /// Static equilibrium `f_int(X) = λ F` under the current nodal loads and the dynein forces
    /// frozen at time `time` (s), reached in `load_steps` equal load increments, each solved by
    /// Newton's method on the tangent `K_m + K_G`. An increment whose Newton iteration fails is
    /// bisected (up to 12 times) before [`AxonemeError::StaticDiverged`] is returned with the
    /// load factor λ that could not be reached. Node
    /// velocities are set to zero (a static state is at rest).
    pub fn solve_static(
        &mut self,
        time: f64,
        load_steps: usize,
        newton: &NewtonParameters,
    ) -> Result<SolveReport> {
        newton.validate()?;
        if load_steps == 0 {
            return Err(AxonemeError::InvalidParameter {
                name: "load_steps",
                value: 0.0,
                reason: "must be >= 1",
            });
        }
        self.ensure_dofs();
        // a static state is at rest
        let n = self.dof_count();
        self.scatter_velocity(&vec![0.0; n]);
        let drive_full: Vec<f64> = self.drive.iter().map(|d| d.amplitude).collect();
        let mut report = SolveReport {
            iterations: 0,
            factorisations: 0,
            force_residual: 0.0,
            moment_residual: 0.0,
        };
        let mut lambda = 0.0;
        let mut dl = 1.0 / load_steps as f64;
        let mut bisections = 0;
        let result = loop {
            if lambda >= 1.0 - 1e-12 {
                break Ok(report);
            }
            let target = (lambda + dl).min(1.0);
            let start = self.configuration();
            match self.newton_static(time, target, &drive_full, newton) {
                Ok(r) => {
                    report.iterations += r.iterations;
                    report.factorisations += r.factorisations;
                    report.force_residual = r.force_residual;
                    report.moment_residual = r.moment_residual;
                    lambda = target;
                }
                Err(e @ AxonemeError::NewtonDiverged { .. }) => {
                    self.restore(&start);
                    bisections += 1;
                    if bisections > 12 {
                        break Err(match e {
                            AxonemeError::NewtonDiverged {
                                iteration,
                                residual,
                                ..
                            } => AxonemeError::StaticDiverged {
                                time,
                                load_factor: target,
                                iteration,
                                residual,
                            },
                            other => other,
                        });
                    }
                    dl *= 0.5;
                }
                Err(e) => break Err(e),
            }
        };
        for (d, a) in self.drive.iter_mut().zip(&drive_full) {
            d.amplitude = *a;
        }
        if let Some(st) = &mut self.stroke {
            st.scale = 1.0;
        }
        result
    }

    /// One Newton iteration of the static problem at full load and dynein forces frozen at
    /// `time` (s): assemble `K_m + K_G`, factorise (its symmetric part, as by default in
    /// [`NewtonParameters`]), solve and update. The report's residuals are those before the
    /// update. (The building block of every solver; benchmarked.)
    pub fn newton_iteration(&mut self, time: f64) -> Result<SolveReport> {
        self.ensure_dofs();
        let t = time / units::TIME;
        let rot = self.rotational_mask();
        let mut asm = Assembly::default();
        self.assemble(t, true, 0.0, 0.0, &mut asm)?;
        let mut rhs: Vec<f64> = asm
            .external
            .iter()
            .zip(&asm.internal)
            .map(|(e, i)| e - i)
            .collect();
        let (fr, mr) = self.residual_norms(&rhs, &rot);
        if !all_finite(&rhs) {
            return Err(AxonemeError::NonFinite { time });
        }
        self.solve(&asm.values, &mut rhs, time, true)?;
        self.apply_increment(&rhs);
        Ok(SolveReport {
            iterations: 1,
            factorisations: 1,
            force_residual: fr,
            moment_residual: mr,
        })
    }

    fn newton_static(
        &mut self,
        time: f64,
        lambda: f64,
        drive_full: &[f64],
        newton: &NewtonParameters,
    ) -> Result<SolveReport> {
        let t = time / units::TIME;
        let rot = self.rotational_mask();
        for (d, a) in self.drive.iter_mut().zip(drive_full) {
            d.amplitude = a * lambda;
        }
        if let Some(st) = &mut self.stroke {
            st.scale = lambda;
        }
        let mut asm = Assembly::default();
        let mut report = SolveReport {
            iterations: 0,
            factorisations: 0,
            force_residual: 0.0,
            moment_residual: 0.0,
        };
        for _ in 0..newton.max_iterations {
            self.assemble(t, true, 0.0, 0.0, &mut asm)?;
            let mut rhs: Vec<f64> = asm
                .external
                .iter()
                .zip(&asm.internal)
                .map(|(e, i)| lambda * e - i)
                .collect();
            let (fr, mr) = self.residual_norms(&rhs, &rot);
            report.force_residual = fr;
            report.moment_residual = mr;
            if !all_finite(&rhs) {
                return Err(AxonemeError::NonFinite { time });
            }
            if newton.residual_converged(fr, mr) {
                return Ok(report);
            }
            let values = std::mem::take(&mut asm.values);
            self.solve(&values, &mut rhs, time, newton.symmetric_tangent)?;
            asm.values = values;
            self.apply_increment(&rhs);
            report.iterations += 1;
            report.factorisations += 1;
            if newton.converged(&rhs, &rot) {
                return Ok(report);
            }
        }
        Err(AxonemeError::NewtonDiverged {
            time: lambda,
            iteration: report.iterations,
            residual: report.force_residual,
        })
    }
}

/// A Newton correction this many times larger than the first one of the same step means the
/// iteration diverges: the step is given up at once and split, rather than run to the
/// iteration limit.
const DIVERGENCE_GROWTH: f64 = 10.0;

/// Implicit BDF2 integrator with Newton iterations on
/// `J = K_m + K_G + c² M + c R`, `c = 3/(2h)` (first step: backward Euler, `c = 1/h`).
///
/// With `Δ = q_{n+1} - q_n` (rotations as spatial rotation vectors),
/// `v_{n+1} = (3Δ - Δ_{n})/(2h)` and `a_{n+1} = (3v_{n+1} - 4vₙ + v_{n-1})/(2h)`; the step is
/// L-stable, so the massless-like rotational and membrane DOFs are integrated without a
/// stability limit. Loads are held at their values set on the structure (the paper's splitting,
/// Section 4.4), the dynein forces are evaluated at `t_{n+1}`.
#[derive(Debug, Clone)]
pub struct Bdf2 {
    newton: NewtonParameters,
    history: Option<Bdf2History>,
    reuse_tangent: bool,
    /// Assembly buffers kept between steps (no reallocation of the ~10⁶ tangent entries).
    scratch: Assembly,
}

/// The BDF2 history (internal units): the last step size, the last increment `Δ_n` and the
/// velocity `v_{n-1}`; saved and restored with [`Bdf2::history`] / [`Bdf2::set_history`] for an
/// exact continuation.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bdf2History {
    step: f64,
    delta: Vec<f64>,
    velocity: Vec<f64>,
}

impl Bdf2 {
    /// A new integrator; its first step is backward Euler.
    pub fn new(newton: NewtonParameters) -> Result<Self> {
        newton.validate()?;
        Ok(Bdf2 {
            newton,
            history: None,
            reuse_tangent: false,
            scratch: Assembly::default(),
        })
    }

    /// Whether the factorised Jacobian is also kept across steps (modified Newton, default
    /// `false`). It is rebuilt when the step size changes, when a correction contracts less
    /// than [`NewtonParameters::jacobian_contraction`] says, or when a step fails with it.
    /// On the axoneme the first iteration of a step needs a fresh Jacobian (the predictor's
    /// state is far from the last one), so this is slower than the default, which keeps it
    /// within a step only. That default also makes a step a function of the state and
    /// history alone (exact FMU restores).
    pub fn with_tangent_reuse(mut self, reuse: bool) -> Self {
        self.reuse_tangent = reuse;
        self
    }

    /// The history of the last step (`None` before the first or after [`Bdf2::reset`]).
    pub fn history(&self) -> Option<&Bdf2History> {
        self.history.as_ref()
    }

    /// Replace the history (e.g. when an FMU state is restored).
    pub fn set_history(&mut self, history: Option<Bdf2History>) {
        self.history = history;
    }

    /// Forget the history (next step is backward Euler), e.g. after the state was changed.
    pub fn reset(&mut self) {
        self.history = None;
    }

    /// Advance `structure` from time `time` (s) by `step` (s). A step size different from the
    /// previous one restarts with backward Euler. If Newton fails with a kept Jacobian, the
    /// step is tried again with full Newton; if that fails, the step is split in halves (up to
    /// 6 levels). Where all of that fails with the symmetric part of the tangent, the whole
    /// step is tried again the same way with Newton on the tangent `J` (so that a run that
    /// converges with the symmetric part takes exactly its path) before the error is
    /// returned; the structure is then left at `time`.
    pub fn step(&mut self, structure: &mut Structure, time: f64, step: f64) -> Result<SolveReport> {
        positive("step", step)?;
        let symmetric = self.newton.symmetric_tangent;
        match self.step_split(structure, time, step, 0, symmetric) {
            // Newton with the symmetric part failed down to the smallest split: the whole step
            // again with Newton on `J` (the structure is back at `time`)
            Err(AxonemeError::NewtonDiverged { .. }) if symmetric => {
                self.step_split(structure, time, step, 0, false)
            }
            other => other,
        }
    }

    /// One step with Newton on the symmetric part of the tangent where `symmetric`, else on
    /// `J`: a kept Jacobian that fails is replaced by full Newton, then the step is split.
    fn step_split(
        &mut self,
        structure: &mut Structure,
        time: f64,
        step: f64,
        depth: usize,
        symmetric: bool,
    ) -> Result<SolveReport> {
        let kept = self.reuse_tangent || self.newton.jacobian_contraction > 0.0;
        let mut attempt = self.try_step(structure, time, step, self.reuse_tangent, kept, symmetric);
        // a kept Jacobian failed: full Newton before splitting
        if kept && matches!(attempt, Err(AxonemeError::NewtonDiverged { .. })) {
            attempt = self.try_step(structure, time, step, false, false, symmetric);
        }
        match attempt {
            Err(AxonemeError::NewtonDiverged { .. }) if depth < 6 => {
                let start = structure.configuration();
                let v = structure.gather_velocity();
                let history = self.history.clone();
                let first = self.step_split(structure, time, 0.5 * step, depth + 1, symmetric);
                let second = first.and_then(|a| {
                    self.step_split(
                        structure,
                        time + 0.5 * step,
                        0.5 * step,
                        depth + 1,
                        symmetric,
                    )
                    .map(|b| SolveReport {
                        iterations: a.iterations + b.iterations,
                        factorisations: a.factorisations + b.factorisations,
                        ..b
                    })
                });
                if second.is_err() {
                    structure.restore(&start);
                    structure.scatter_velocity(&v);
                    self.history = history;
                }
                second
            }
            other => other,
        }
    }

    fn try_step(
        &mut self,
        structure: &mut Structure,
        time: f64,
        step: f64,
        reuse: bool,
        keep_in_step: bool,
        symmetric: bool,
    ) -> Result<SolveReport> {
        structure.ensure_dofs();
        let h = step / units::TIME;
        let t1 = (time + step) / units::TIME;
        let n = structure.dof_count();
        let rot = structure.rotational_mask();
        let mass = structure.dof_mass();
        let v_n = structure.gather_velocity();
        let hist = self
            .history
            .as_ref()
            .filter(|hh| (hh.step - h).abs() <= 1e-12 * h && hh.delta.len() == n);
        let (cv, ca) = if hist.is_some() {
            (1.5 / h, 1.5 / h)
        } else {
            (1.0 / h, 1.0 / h)
        };
        let base = structure.configuration();
        // Predictor: constant velocity.
        let pred: Vec<f64> = v_n.iter().map(|v| v * h).collect();
        structure.apply_increment(&pred);
        let mut asm = std::mem::take(&mut self.scratch);
        let mut report = SolveReport {
            iterations: 0,
            factorisations: 0,
            force_residual: 0.0,
            moment_residual: 0.0,
        };
        let velocity_of = |delta: &[f64]| -> Vec<f64> {
            match hist {
                Some(hh) => delta
                    .iter()
                    .zip(&hh.delta)
                    .map(|(d, dp)| (3.0 * d - dp) / (2.0 * h))
                    .collect(),
                None => delta.iter().map(|d| d / h).collect(),
            }
        };
        let accel_of = |v: &[f64]| -> Vec<f64> {
            match hist {
                Some(hh) => v
                    .iter()
                    .zip(&v_n)
                    .zip(&hh.velocity)
                    .map(|((v1, v0), vm)| (3.0 * v1 - 4.0 * v0 + vm) / (2.0 * h))
                    .collect(),
                None => v.iter().zip(&v_n).map(|(v1, v0)| (v1 - v0) / h).collect(),
            }
        };
        let mut converged = false;
        let coeffs = (cv * ca, cv);
        // keep the factorised Jacobian while it contracts the corrections: within the step
        // (`keep_in_step`, after its first factorisation) and across steps (`reuse`)
        let mut fresh_needed = !(reuse && structure.factor_coefficients() == Some(coeffs));
        let mut factorised = false;
        let contraction = self.newton.jacobian_contraction;
        let mut previous: Option<f64> = None;
        let mut first_size: Option<f64> = None;
        let mut initial: Option<f64> = None;
        for _ in 0..self.newton.max_iterations {
            let delta = structure.difference(&base);
            let v1 = velocity_of(&delta);
            let a1 = accel_of(&v1);
            structure.scatter_velocity(&v1);
            let refresh = fresh_needed || !(reuse || (keep_in_step && factorised));
            structure.assemble(t1, refresh, coeffs.0, coeffs.1, &mut asm)?;
            let mut rhs: Vec<f64> = (0..n)
                .map(|g| asm.external[g] - asm.internal[g] - mass[g] * a1[g])
                .collect();
            let (fr, mr) = structure.residual_norms(&rhs, &rot);
            report.force_residual = fr;
            report.moment_residual = mr;
            // a kept Jacobian that lets the residual grow is abandoned at once (the caller
            // retries the step with full Newton)
            match initial {
                None => initial = Some(fr),
                Some(r0) if !refresh && fr > 100.0 * r0 => break,
                _ => {}
            }
            if !all_finite(&rhs) {
                // a wild iterate: reported as divergence so the step is retried / split
                report.force_residual = f64::NAN;
                break;
            }
            if self.newton.residual_converged(fr, mr) {
                converged = true;
                break;
            }
            if refresh {
                if structure
                    .factorise(&asm.values, coeffs, time, symmetric)
                    .is_err()
                {
                    break;
                }
                report.factorisations += 1;
                fresh_needed = false;
                factorised = true;
            }
            if structure.solve_with_factor(&mut rhs, time).is_err() {
                break;
            }
            structure.apply_correction(&rhs);
            report.iterations += 1;
            // the largest correction in units of its tolerance (converged at 1)
            let size = self.newton.scaled_size(&rhs, &rot);
            if size <= 1.0 {
                converged = true;
                break;
            }
            // the error left after this correction, estimated from the contraction ρ of the
            // last two (Hairer & Wanner IV.8): ρ/(1-ρ) |δ| within the tolerances
            if let Some(prev) = previous {
                let rho = size / prev;
                if rho < 1.0 && rho / (1.0 - rho) * size <= 1.0 {
                    converged = true;
                    break;
                }
            }
            if let Some(prev) = previous
                && !refresh
                && size > contraction * prev
            {
                fresh_needed = true;
            }
            previous = Some(size);
            // diverging: a correction ten times the first of this step (the step is split)
            let first = *first_size.get_or_insert(size);
            if size > DIVERGENCE_GROWTH * first {
                break;
            }
        }
        self.scratch = asm;
        if !converged {
            structure.restore(&base);
            structure.scatter_velocity(&v_n);
            return Err(AxonemeError::NewtonDiverged {
                time: time + step,
                iteration: report.iterations,
                residual: report.force_residual,
            });
        }
        let delta = structure.difference(&base);
        let v1 = velocity_of(&delta);
        structure.scatter_velocity(&v1);
        self.history = Some(Bdf2History {
            step: h,
            delta,
            velocity: v_n,
        });
        Ok(report)
    }
}

/// Parameters of the paper's explicit adaptive Runge-Kutta integrator (Section 4.4).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rk23Parameters {
    /// Relative error bound ε (paper: 1e-3).
    pub relative_tolerance: f64,
    /// Position scale below which errors are measured absolutely (m); rotations are measured
    /// against 1 rad.
    pub position_scale: f64,
    /// Velocity scale below which errors are measured absolutely (m/s).
    pub velocity_scale: f64,
    /// First trial step (s).
    pub initial_step: f64,
    /// Smallest admissible step (s).
    pub min_step: f64,
}

impl Rk23Parameters {
    /// The paper's relative tolerance 1e-3 with the given scales and first step (SI).
    pub fn paper(position_scale: f64, velocity_scale: f64, initial_step: f64) -> Self {
        Rk23Parameters {
            relative_tolerance: 1e-3,
            position_scale,
            velocity_scale,
            initial_step,
            min_step: initial_step * 1e-9,
        }
    }
}

/// The paper's second-order Runge-Kutta (Heun) advanced with variable steps chosen from the
/// difference to the third-order Runge-Kutta that shares its first two stages
/// (`y₃ = y + h(k₁ + k₂ + 4k₃)/6`, `k₃ = f(y + h(k₁ + k₂)/4)`). Explicit: every DOF needs mass.
#[derive(Debug, Clone)]
pub struct Rk23 {
    params: Rk23Parameters,
    step: f64,
    /// Accepted steps so far.
    pub accepted: usize,
    /// Rejected steps so far.
    pub rejected: usize,
}

impl Rk23 {
    /// A new integrator.
    pub fn new(params: Rk23Parameters) -> Result<Self> {
        positive("relative_tolerance", params.relative_tolerance)?;
        positive("position_scale", params.position_scale)?;
        positive("velocity_scale", params.velocity_scale)?;
        positive("initial_step", params.initial_step)?;
        positive("min_step", params.min_step)?;
        Ok(Rk23 {
            params,
            step: params.initial_step,
            accepted: 0,
            rejected: 0,
        })
    }

    fn accel(
        s: &mut Structure,
        t: f64,
        v: &[f64],
        mass: &[f64],
        asm: &mut Assembly,
    ) -> Result<Vec<f64>> {
        s.scatter_velocity(v);
        s.assemble(t, false, 0.0, 0.0, asm)?;
        Ok((0..v.len())
            .map(|g| (asm.external[g] - asm.internal[g]) / mass[g])
            .collect())
    }

    /// Advance from `time` to `end` (s).
    pub fn advance(&mut self, s: &mut Structure, time: f64, end: f64) -> Result<()> {
        s.ensure_dofs();
        let mass = s.dof_mass();
        if let Some(g) = mass.iter().position(|m| *m <= 0.0) {
            return Err(AxonemeError::MasslessDof { dof: g });
        }
        let rot = s.rotational_mask();
        let mut asm = Assembly::default();
        let mut t = time / units::TIME;
        let t_end = end / units::TIME;
        let mut h = self.step / units::TIME;
        let hmin = self.params.min_step / units::TIME;
        let xs = self.params.position_scale / units::LENGTH;
        let vs = self.params.velocity_scale / units::VELOCITY;
        let eps = self.params.relative_tolerance;
        while t < t_end * (1.0 - 1e-14) {
            h = h.min(t_end - t);
            let base = s.configuration();
            let v0 = s.gather_velocity();
            let n = v0.len();
            let k1a = Self::accel(s, t, &v0, &mass, &mut asm)?;
            // stage 2 at y + h k1
            let d2: Vec<f64> = v0.iter().map(|v| v * h).collect();
            s.apply_increment(&d2);
            let v2: Vec<f64> = (0..n).map(|g| v0[g] + h * k1a[g]).collect();
            let k2a = Self::accel(s, t + h, &v2, &mass, &mut asm)?;
            s.restore(&base);
            // stage 3 at y + h (k1 + k2)/4
            let d3: Vec<f64> = (0..n).map(|g| 0.25 * h * (v0[g] + v2[g])).collect();
            s.apply_increment(&d3);
            let v3: Vec<f64> = (0..n)
                .map(|g| v0[g] + 0.25 * h * (k1a[g] + k2a[g]))
                .collect();
            let k3a = Self::accel(s, t + 0.5 * h, &v3, &mass, &mut asm)?;
            s.restore(&base);
            // second-order solution and third-order estimate
            let dq2: Vec<f64> = (0..n).map(|g| 0.5 * h * (v0[g] + v2[g])).collect();
            let dv2: Vec<f64> = (0..n).map(|g| 0.5 * h * (k1a[g] + k2a[g])).collect();
            let mut err: f64 = 0.0;
            for g in 0..n {
                let dq3 = h * (v0[g] + v2[g] + 4.0 * v3[g]) / 6.0;
                let dv3 = h * (k1a[g] + k2a[g] + 4.0 * k3a[g]) / 6.0;
                let qs = if rot[g] { 1.0 } else { xs };
                let eq = (dq3 - dq2[g]).abs() / (eps * qs);
                let ev = (dv3 - dv2[g]).abs() / (eps * (v0[g].abs().max(vs)));
                err = err.max(eq).max(ev);
            }
            if !err.is_finite() {
                s.scatter_velocity(&v0);
                return Err(AxonemeError::NonFinite {
                    time: t * units::TIME,
                });
            }
            let factor = (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 5.0);
            if err <= 1.0 {
                s.apply_increment(&dq2);
                let v: Vec<f64> = (0..n).map(|g| v0[g] + dv2[g]).collect();
                s.scatter_velocity(&v);
                t += h;
                self.accepted += 1;
            } else {
                s.scatter_velocity(&v0);
                self.rejected += 1;
            }
            h *= factor;
            if h < hmin {
                return Err(AxonemeError::StepTooSmall {
                    time: t * units::TIME,
                    step: h * units::TIME,
                });
            }
        }
        self.step = h * units::TIME;
        Ok(())
    }
}
