//! The elastic filament: a clamped, inextensible, planar Kirchhoff rod driven by an internal
//! active moment, integrated implicitly (variable-step BDF2, Newton on the segment angles).
//!
//! ## Discretisation
//! The centreline has nodes $r_0 \dots r_N$ ($N = N_s$ segments of length $h = L/N$), node 0 at
//! the base on the epithelium. Segment $j$ has the angle $\theta_j$ from the wall normal $+x$
//! towards $+y$, tangent $t_j = (\cos\theta_j, \sin\theta_j, 0)$, so
//! $r_i = r_0 + h\sum_{j<i} t_j$: the rod is exactly inextensible and its length is conserved to
//! round-off. The base clamp normal to the wall is $\theta_{-1} = 0$. The bending energy with
//! the active moment $M_a$ (the analogue of the paper's eq. 12, see [`ActiveMoment`]) is
//!
//! $$ E = \sum_{b=0}^{N-1} \frac{EI}{2\ell_b}\Delta_b^2 - M_a(s_b,t)\,\Delta_b,
//!    \qquad \Delta_b = \theta_b - \theta_{b-1}, $$
//!
//! with the Voronoi length $\ell_b$ of node $b$ ($h/2$ at the clamp, $h$ inside), which makes the
//! cantilever deflection second-order accurate. Each node $i \ge 1$ carries the lumped mass
//! $m_i = \rho\pi a^2 \ell_i$ (share $h/2$ at the tip) and receives the external force
//! $F_i - R_i v_i$ (see [`NodeLoads`]). The equations of motion are d'Alembert's principle
//! projected on the admissible variations $\partial r_i/\partial\theta_j$, which removes the
//! inextensibility constraint forces:
//!
//! $$ G_j(\theta) = \sum_{i>j} \frac{\partial r_i}{\partial\theta_j}\cdot
//!    \big(m_i a_i + R_i v_i - F_i\big) + \frac{\partial E}{\partial\theta_j} = 0 . $$
//!
//! ## Time integration
//! Node velocities and accelerations are the variable-step BDF2 derivatives of positions and
//! velocities (backward Euler on the first step), the forcing and the resistance are taken at
//! $t^{n+1}$: the step is fully implicit, so a resistance $R$ passed in by the fluid damps the
//! stiff bending modes unconditionally. With
//! [`IntegrationParameters::corotate_resistance`](crate::IntegrationParameters) each node's
//! $R_i$ is rotated from the orientation it was evaluated at (its principal axis nearest the
//! node tangent) to the node tangent at $t^{n+1}$, $R_i(\theta) = Q R_i Q^{\mathsf T}$, which
//! removes the one-step geometry lag of a fluid resistance (exact for RFT) and leaves an
//! $R$ already evaluated at the end of the step (strong coupling) unrotated. Newton's
//! method (damped to at most 0.5 rad per iteration) runs on the $N$ angles with the exact
//! Jacobian, dense $N\times N$.

use serde::{Deserialize, Serialize};

use crate::config::{ActiveMoment, FilamentConfig};
use crate::error::FilamentError;
use crate::linalg::{DenseMatrix, ZeroPivot};

/// Largest Newton increment of any angle per iteration \[rad\].
const MAX_ANGLE_INCREMENT: f64 = 0.5;

/// A 3-vector \[x, y, z\] in the interface coordinates (x wall-normal, y effective stroke).
pub type Vec3 = [f64; 3];
/// A 3x3 tensor, row-major: `m[a][b]` is row a, column b.
pub type Mat3 = [[f64; 3]; 3];

/// The forces the structure receives for one step, per node (node 0 = base), in SI.
///
/// The force on node $i$ during the step is treated implicitly as
/// $F_i^{\text{ext}} - R_i\,v_i^{n+1}$. A coupling master that holds the fluid force $F_n$
/// computed at the velocities $v_n$, with the fluid's resistance estimate $R$, passes
/// `force = F_n + R v_n` (the fluid FMU's `Frest` output) and `resistance = R`, so that the
/// structure sees $F_n + R(v_n - v)$. With `resistance = None` the force is explicit
/// (the paper's splitting, Section 4.4). Only the x-y components act on this planar model: the
/// z components are reacted by the planarity constraint.
#[derive(Debug, Clone, Copy)]
pub struct NodeLoads<'a> {
    /// Velocity-independent force per node \[N\], `N_s + 1` entries.
    pub force: &'a [Vec3],
    /// Linear resistance tensor per node \[N s/m\] (`N_s + 1` entries) or none.
    pub resistance: Option<&'a [Mat3]>,
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Newton iterations used.
    pub newton_iterations: usize,
}

/// One earlier time level, kept for BDF2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct History {
    /// Step that led from this level to the current one \[s\].
    dt: f64,
    angles: Vec<f64>,
    positions: Vec<Vec3>,
    velocities: Vec<Vec3>,
}

/// The complete state of one cilium: everything an FMU must save and restore
/// (serde serialisable; a restored state continues bit-identically).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilamentState {
    time: f64,
    base: Vec3,
    phase: f64,
    angles: Vec<f64>,
    positions: Vec<Vec3>,
    velocities: Vec<Vec3>,
    history: Option<History>,
    active_power: f64,
}

impl FilamentState {
    /// A straight cilium at rest, normal to the wall, at time `time` \[s\] with its base at `base`
    /// \[m\] (base x must be 0, on the epithelium) and beat phase offset `phase` \[rad\] (the paper's
    /// $\phi^{(m)}$ of eq. 12).
    pub fn new(
        filament: &Filament,
        base: Vec3,
        phase: f64,
        time: f64,
    ) -> Result<Self, FilamentError> {
        Self::from_angles(filament, base, phase, time, vec![0.0; filament.segments()])
    }

    /// A cilium at rest with the given segment angles \[rad\] from the wall normal towards +y
    /// (`N_s` entries, base segment first).
    pub fn from_angles(
        filament: &Filament,
        base: Vec3,
        phase: f64,
        time: f64,
        angles: Vec<f64>,
    ) -> Result<Self, FilamentError> {
        if angles.len() != filament.segments() {
            return Err(FilamentError::WrongLength {
                quantity: "angles",
                expected: filament.segments(),
                got: angles.len(),
            });
        }
        crate::config::finite("time", time)?;
        crate::config::finite("phase", phase)?;
        for (i, &b) in base.iter().enumerate() {
            crate::config::finite(["base.x", "base.y", "base.z"][i], b)?;
        }
        if base[0] != 0.0 {
            return Err(FilamentError::InvalidParameter {
                name: "base.x",
                value: base[0],
                reason: "the base lies on the epithelium, x = 0",
            });
        }
        for (node, a) in angles.iter().enumerate() {
            if !a.is_finite() {
                return Err(FilamentError::NonFiniteInput {
                    time,
                    node,
                    quantity: "angles",
                });
            }
        }
        let mut positions = vec![[0.0; 3]; filament.nodes()];
        filament.positions_from_angles(&base, &angles, &mut positions);
        let velocities = vec![[0.0; 3]; filament.nodes()];
        Ok(Self {
            time,
            base,
            phase,
            angles,
            positions,
            velocities,
            history: None,
            active_power: 0.0,
        })
    }

    /// The same state without its BDF2 history: the next step is a backward Euler step.
    pub fn without_history(mut self) -> Self {
        self.history = None;
        self
    }

    /// Simulated time \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Node positions \[m\], base (node 0) to tip.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }
    /// Node velocities \[m/s\], base (node 0) to tip.
    pub fn velocities(&self) -> &[Vec3] {
        &self.velocities
    }
    /// Segment angles from the wall normal towards +y \[rad\], base segment first.
    pub fn angles(&self) -> &[f64] {
        &self.angles
    }
    /// Base position \[m\].
    pub fn base(&self) -> Vec3 {
        self.base
    }
    /// Phase offset $\phi$ of this cilium \[rad\].
    pub fn phase_offset(&self) -> f64 {
        self.phase
    }
    /// Mechanical power of the active moment at the current time \[W\]:
    /// $P = \sum_b M_a(s_b, t)\,\dot\Delta_b$ (BDF2 rate; 0 before the first step).
    pub fn active_power(&self) -> f64 {
        self.active_power
    }
    /// Beat phase of the active forcing \[rad\], see [`Filament::beat_phase`].
    pub fn beat_phase(&self, filament: &Filament) -> f64 {
        filament.beat_phase(self)
    }

    /// Sets the phase offset $\phi$ \[rad\] of the active moment from now on (phase
    /// adaptation); the shape and its history are kept.
    pub fn set_phase_offset(&mut self, phase: f64) -> Result<(), FilamentError> {
        crate::config::finite("phase", phase)?;
        self.phase = phase;
        Ok(())
    }
}

/// A filament model: validated configuration plus the precomputed discretisation.
/// One `Filament` serves any number of cilia (their states differ).
#[derive(Debug, Clone)]
pub struct Filament {
    config: FilamentConfig,
    /// Segment length h = L / N_s \[m\].
    h: f64,
    /// Voronoi length of every node, `h/2, h, ..., h, h/2` \[m\].
    node_length: Vec<f64>,
    /// Lumped node masses \[kg\].
    mass: Vec<f64>,
}

/// Scratch space of one Newton solve.
struct Workspace {
    jac: DenseMatrix,
    rhs: Vec<f64>,
    pos: Vec<Vec3>,
    /// Per node, d(R v)/d(tangent angle) when R co-rotates (x, y).
    spin: Vec<[f64; 2]>,
    /// Segment normals n_j = (-sin theta_j, cos theta_j).
    normals: Vec<[f64; 2]>,
    moments: Vec<f64>,
    /// Suffix sums over nodes i >= j+1 of the node residual force (x, y).
    s: Vec<[f64; 2]>,
    /// Suffix sums of the node tangent-stiffness blocks (xx, xy, yx, yy).
    w: Vec<[f64; 4]>,
}

impl Filament {
    /// Validates the configuration and builds the model.
    pub fn new(config: FilamentConfig) -> Result<Self, FilamentError> {
        config.validate()?;
        let f = &config.filament;
        let n = f.segments;
        let h = f.length / n as f64;
        let mut node_length = vec![h; n + 1];
        node_length[0] = 0.5 * h;
        node_length[n] = 0.5 * h;
        let area = std::f64::consts::PI * f.radius * f.radius;
        let mass = node_length.iter().map(|l| f.density * area * l).collect();
        Ok(Self {
            config,
            h,
            node_length,
            mass,
        })
    }

    /// The configuration this model was built from.
    pub fn config(&self) -> &FilamentConfig {
        &self.config
    }
    /// Number of segments N_s.
    pub fn segments(&self) -> usize {
        self.config.filament.segments
    }
    /// Number of nodes N_s + 1.
    pub fn nodes(&self) -> usize {
        self.segments() + 1
    }
    /// Segment length h = L / N_s \[m\].
    pub fn segment_length(&self) -> f64 {
        self.h
    }
    /// Voronoi (surface share) length of each node \[m\]: h/2 at base and tip, h inside.
    pub fn node_lengths(&self) -> &[f64] {
        &self.node_length
    }
    /// The active forcing.
    pub fn active(&self) -> &ActiveMoment {
        &self.config.active
    }

    /// Beat phase $\psi = \omega t - \phi$ \[rad\], unwrapped (it grows by $2\pi$ per cycle).
    /// The forcing of eq. (12), $\cos(k s - \omega t + \phi) = \cos(k s - \psi)$, so the
    /// paper's $\phi$ is a phase lag: a cilium with larger $\phi$ beats later.
    pub fn beat_phase(&self, state: &FilamentState) -> f64 {
        self.config.active.angular_frequency() * state.time - state.phase
    }

    /// The work of the oscillating active moment over the step from `before` to `after`
    /// (consecutive states of one cilium) as a function of the moment's phase φ:
    /// `W(φ) = α cos φ − β sin φ` \[J\], returned as `(α, β)`. With the bend
    /// $\Delta_b = \theta_b - \theta_{b-1}$ linear over the step,
    ///
    /// $$ W(\phi) = \sum_b m_1(s_b)\,[\Delta_b^{n+1} - \Delta_b^n]
    ///    \int_0^1 \cos(k s_b - \omega (t^n + \xi \Delta t) + \phi)\,d\xi , $$
    ///
    /// the ξ integral exact, `cos(a − c/2) sin(c/2)/(c/2)` with `c = ω Δt`. The static moment
    /// m_0 does not depend on φ and is left out (over a periodic beat it does no work). At the
    /// cilium's own phase it is the active work of the step to second order in Δt, as
    /// [`FilamentState::active_power`] is its power (`tests/adaptation.rs`). This is the W
    /// the phase rules of `metachron_interface::phase` descend.
    pub fn active_work_harmonics(
        &self,
        before: &FilamentState,
        after: &FilamentState,
    ) -> Result<(f64, f64), FilamentError> {
        let n = self.segments();
        if before.angles.len() != n || after.angles.len() != n {
            return Err(FilamentError::WrongLength {
                quantity: "angles",
                expected: n,
                got: before.angles.len().min(after.angles.len()),
            });
        }
        let dt = after.time - before.time;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FilamentError::InvalidStep {
                time: before.time,
                dt,
            });
        }
        let active = &self.config.active;
        let omega = active.angular_frequency();
        let c = omega * dt;
        let half = 0.5 * c;
        let sinc = if half == 0.0 { 1.0 } else { half.sin() / half };
        let length = self.config.filament.length;
        let delta = |angles: &[f64], b: usize| angles[b] - if b == 0 { 0.0 } else { angles[b - 1] };
        let (mut alpha, mut beta) = (0.0, 0.0);
        for b in 0..n {
            let s = b as f64 * self.h;
            let w = active.amplitude_at(s, length)
                * (delta(&after.angles, b) - delta(&before.angles, b));
            let (sn, cs) = (active.wavenumber * s - omega * before.time - half).sin_cos();
            alpha += w * cs * sinc;
            beta += w * sn * sinc;
        }
        Ok((alpha, beta))
    }

    /// Bending energy of a state \[J\] (without the active term).
    pub fn bending_energy(&self, state: &FilamentState) -> f64 {
        let ei = self.config.filament.bending_rigidity;
        let mut prev = 0.0;
        let mut e = 0.0;
        for (b, &th) in state.angles.iter().enumerate() {
            let d = th - prev;
            e += 0.5 * ei * d * d / self.node_length[b];
            prev = th;
        }
        e
    }

    /// Arc length of the discrete centreline of a state \[m\] (sum of segment lengths).
    pub fn centreline_length(state: &FilamentState) -> f64 {
        state
            .positions
            .windows(2)
            .map(|p| norm(sub(p[1], p[0])))
            .sum()
    }

    fn positions_from_angles(&self, base: &Vec3, angles: &[f64], out: &mut [Vec3]) {
        let mut r = *base;
        out[0] = r;
        for (j, &th) in angles.iter().enumerate() {
            r[0] += self.h * th.cos();
            r[1] += self.h * th.sin();
            out[j + 1] = r;
        }
    }

    fn check_loads(&self, time: f64, loads: &NodeLoads<'_>) -> Result<(), FilamentError> {
        let nodes = self.nodes();
        if loads.force.len() != nodes {
            return Err(FilamentError::WrongLength {
                quantity: "force",
                expected: nodes,
                got: loads.force.len(),
            });
        }
        for (node, f) in loads.force.iter().enumerate() {
            if f.iter().any(|x| !x.is_finite()) {
                return Err(FilamentError::NonFiniteInput {
                    time,
                    node,
                    quantity: "force",
                });
            }
        }
        if let Some(r) = loads.resistance {
            if r.len() != nodes {
                return Err(FilamentError::WrongLength {
                    quantity: "resistance",
                    expected: nodes,
                    got: r.len(),
                });
            }
            for (node, m) in r.iter().enumerate() {
                if m.iter().flatten().any(|x| !x.is_finite()) {
                    return Err(FilamentError::NonFiniteInput {
                        time,
                        node,
                        quantity: "resistance",
                    });
                }
            }
        }
        Ok(())
    }

    /// Advances `state` by `dt` \[s\] under `loads` (see [`NodeLoads`] for how the fluid force
    /// and resistance are passed). On error the state is left unchanged, so a master can retry
    /// with a smaller step (FMI `fmi2Discard`).
    pub fn step(
        &self,
        state: &mut FilamentState,
        dt: f64,
        loads: &NodeLoads<'_>,
    ) -> Result<StepReport, FilamentError> {
        let t0 = state.time;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FilamentError::InvalidStep { time: t0, dt });
        }
        self.check_loads(t0, loads)?;
        let n = self.segments();
        let nodes = n + 1;
        let t1 = t0 + dt;
        let fp = &self.config.filament;
        let ip = &self.config.integration;
        let h = self.h;

        // BDF2 coefficients, variable step (ratio w = dt / dt_prev); backward Euler first.
        let (c0, c1, c2, prev) = match &state.history {
            Some(hist) => {
                let w = dt / hist.dt;
                (
                    (1.0 + 2.0 * w) / (1.0 + w),
                    -(1.0 + w),
                    w * w / (1.0 + w),
                    Some(hist),
                )
            }
            None => (1.0, -1.0, 0.0, None),
        };
        // Known parts of the BDF2 derivatives: v = (c0 r + hr)/dt, a = (c0 v + hv)/dt.
        let mut hr = vec![[0.0; 2]; nodes];
        let mut hv = vec![[0.0; 2]; nodes];
        for i in 0..nodes {
            for a in 0..2 {
                hr[i][a] = c1 * state.positions[i][a];
                hv[i][a] = c1 * state.velocities[i][a];
                if let Some(p) = prev {
                    hr[i][a] += c2 * p.positions[i][a];
                    hv[i][a] += c2 * p.velocities[i][a];
                }
            }
        }

        let mut ws = Workspace {
            jac: DenseMatrix::zeros(n),
            rhs: vec![0.0; n],
            pos: vec![[0.0; 3]; nodes],
            normals: vec![[0.0; 2]; n],
            spin: vec![[0.0; 2]; n + 1],
            moments: (0..n)
                .map(|b| {
                    self.config
                        .active
                        .moment(b as f64 * h, t1, fp.length, state.phase)
                })
                .collect(),
            s: vec![[0.0; 2]; n + 1],
            w: vec![[0.0; 4]; n + 1],
        };

        // Initial guess: linear extrapolation of the angles.
        let mut theta: Vec<f64> = match prev {
            Some(p) => {
                let w = dt / p.dt;
                state
                    .angles
                    .iter()
                    .zip(&p.angles)
                    .map(|(a, b)| a + w * (a - b))
                    .collect()
            }
            None => state.angles.clone(),
        };

        let inv_dt = 1.0 / dt;
        let mut converged = None;
        let mut increment = f64::INFINITY;
        for iter in 1..=ip.max_newton_iterations {
            self.assemble(&theta, state, loads, (c0, inv_dt), &hr, &hv, &mut ws);
            ws.jac
                .solve_in_place(&mut ws.rhs)
                .map_err(|ZeroPivot(segment)| FilamentError::SingularJacobian {
                    time: t1,
                    segment,
                })?;
            increment = ws.rhs.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
            if !increment.is_finite() {
                break;
            }
            // Damped Newton: an increment larger than MAX_ANGLE_INCREMENT is scaled down to it,
            // which keeps the iteration inside the region where the trigonometry is
            // well-approximated by its linearisation (a cheap trust region).
            let scale = (MAX_ANGLE_INCREMENT / increment).min(1.0);
            for (th, d) in theta.iter_mut().zip(&ws.rhs) {
                *th -= scale * d;
            }
            if scale == 1.0 && increment < ip.newton_tolerance {
                converged = Some(iter);
                break;
            }
        }
        let Some(newton_iterations) = converged else {
            return Err(FilamentError::NewtonDidNotConverge {
                time: t1,
                iterations: ip.max_newton_iterations,
                increment,
            });
        };

        // Final kinematics at the converged angles.
        let mut pos = vec![[0.0; 3]; nodes];
        self.positions_from_angles(&state.base, &theta, &mut pos);
        let mut vel = vec![[0.0; 3]; nodes];
        for i in 1..nodes {
            for a in 0..2 {
                vel[i][a] = (c0 * pos[i][a] + hr[i][a]) * inv_dt;
            }
            let speed = norm(vel[i]);
            if speed.is_nan() || speed > ip.max_node_speed {
                return Err(FilamentError::BlowUp {
                    time: t1,
                    node: i,
                    quantity: "speed",
                    value: speed,
                    bound: ip.max_node_speed,
                });
            }
        }
        // Active power: sum_b M_b dDelta_b/dt with the same BDF2 derivative.
        let delta = |angles: &[f64], b: usize| angles[b] - if b == 0 { 0.0 } else { angles[b - 1] };
        let mut power = 0.0;
        for b in 0..n {
            let mut rate = c0 * delta(&theta, b) + c1 * delta(&state.angles, b);
            if let Some(p) = prev {
                rate += c2 * delta(&p.angles, b);
            }
            power += ws.moments[b] * rate * inv_dt;
        }

        let old = History {
            dt,
            angles: std::mem::replace(&mut state.angles, theta),
            positions: std::mem::replace(&mut state.positions, pos),
            velocities: std::mem::replace(&mut state.velocities, vel),
        };
        state.history = Some(old);
        state.time = t1;
        state.active_power = power;
        Ok(StepReport { newton_iterations })
    }

    /// Newton residual (into `ws.rhs`) and exact Jacobian (into `ws.jac`) at angles `theta`.
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        theta: &[f64],
        state: &FilamentState,
        loads: &NodeLoads<'_>,
        (c0, inv_dt): (f64, f64),
        hr: &[[f64; 2]],
        hv: &[[f64; 2]],
        ws: &mut Workspace,
    ) {
        let n = theta.len();
        let h = self.h;
        let ei = self.config.filament.bending_rigidity;
        self.positions_from_angles(&state.base, theta, &mut ws.pos);
        let corotate = self.config.integration.corotate_resistance;
        let kv = c0 * inv_dt; // d v / d r
        let ka = kv * kv; // d a / d r
        // Node residual force phi_i = m a + R v - F (x, y) and its tangent block W_i.
        ws.s[n] = [0.0; 2];
        ws.w[n] = [0.0; 4];
        for i in (1..=n).rev() {
            let mut v = [0.0; 2];
            let mut acc = [0.0; 2];
            for a in 0..2 {
                v[a] = (c0 * ws.pos[i][a] + hr[i][a]) * inv_dt;
                acc[a] = (c0 * v[a] + hv[i][a]) * inv_dt;
            }
            let m = self.mass[i];
            let f = loads.force[i];
            let mut phi = [m * acc[0] - f[0], m * acc[1] - f[1]];
            let mut w = [m * ka, 0.0, 0.0, m * ka];
            ws.spin[i] = [0.0; 2];
            if let Some(r) = loads.resistance {
                let r = &r[i];
                let mut r = [[r[0][0], r[0][1]], [r[1][0], r[1][1]]];
                if corotate {
                    // R(theta) = Q R Q^T, Q the rotation from the orientation R was evaluated
                    // at to the node tangent at t^{n+1}.
                    let seen = resistance_axis(&r, node_angle(&state.angles, i));
                    let (sn, cs) = (node_angle(theta, i) - seen).sin_cos();
                    let q = [[cs, -sn], [sn, cs]];
                    let mut qr = [[0.0; 2]; 2];
                    for a in 0..2 {
                        for b in 0..2 {
                            qr[a][b] = q[a][0] * r[0][b] + q[a][1] * r[1][b];
                        }
                    }
                    for a in 0..2 {
                        for b in 0..2 {
                            r[a][b] = qr[a][0] * q[b][0] + qr[a][1] * q[b][1];
                        }
                    }
                    // d(R v)/d(angle) = (J R - R J) v with J the rotation generator.
                    let jr = [
                        [-r[1][0] - r[0][1], r[0][0] - r[1][1]],
                        [r[0][0] - r[1][1], r[0][1] + r[1][0]],
                    ];
                    ws.spin[i] = [
                        jr[0][0] * v[0] + jr[0][1] * v[1],
                        jr[1][0] * v[0] + jr[1][1] * v[1],
                    ];
                }
                phi[0] += r[0][0] * v[0] + r[0][1] * v[1];
                phi[1] += r[1][0] * v[0] + r[1][1] * v[1];
                w[0] += r[0][0] * kv;
                w[1] += r[0][1] * kv;
                w[2] += r[1][0] * kv;
                w[3] += r[1][1] * kv;
            }
            // Suffix sums: entry j collects nodes i >= j + 1.
            let (sn, wn) = (ws.s[i], ws.w[i]);
            ws.s[i - 1] = [sn[0] + phi[0], sn[1] + phi[1]];
            ws.w[i - 1] = [wn[0] + w[0], wn[1] + w[1], wn[2] + w[2], wn[3] + w[3]];
        }
        ws.jac.fill_zero();
        for (nk, th) in ws.normals.iter_mut().zip(theta) {
            let (sk, ck) = th.sin_cos();
            *nk = [-sk, ck];
        }
        // Internal moments mu_b = EI Delta_b / l_b - M_b.
        let mu = |b: usize| {
            let d = theta[b] - if b == 0 { 0.0 } else { theta[b - 1] };
            ei * d / self.node_length[b] - ws.moments[b]
        };
        for j in 0..n {
            let nj = ws.normals[j];
            let tj = [nj[1], -nj[0]];
            let s = ws.s[j];
            let mu_next = if j + 1 < n { mu(j + 1) } else { 0.0 };
            ws.rhs[j] = h * (nj[0] * s[0] + nj[1] * s[1]) + mu(j) - mu_next;
            // Geometric term: d n_j / d theta_j = -t_j.
            ws.jac.add(j, j, -h * (tj[0] * s[0] + tj[1] * s[1]));
            // Kinematic term h^2 n_j . W_{max(j,k)} n_k.
            for (k, nk) in ws.normals.iter().enumerate() {
                let w = ws.w[j.max(k)];
                let wn = [w[0] * nk[0] + w[1] * nk[1], w[2] * nk[0] + w[3] * nk[1]];
                ws.jac.add(j, k, h * h * (nj[0] * wn[0] + nj[1] * wn[1]));
            }
            // Bending stiffness (tridiagonal).
            let kj = ei / self.node_length[j];
            ws.jac.add(j, j, kj);
            if j > 0 {
                ws.jac.add(j, j - 1, -kj);
            }
            if j + 1 < n {
                let kn = ei / self.node_length[j + 1];
                ws.jac.add(j, j, kn);
                ws.jac.add(j, j + 1, -kn);
            }
        }
        // Co-rotation of R: node i's tangent angle is (theta_{i-1} + theta_i) / 2 inside and
        // theta_{N-1} at the tip; its derivative enters every row j < i.
        if corotate && loads.resistance.is_some() {
            for i in 1..=n {
                let c = ws.spin[i];
                let (w_lo, w_hi) = if i == n { (1.0, 0.0) } else { (0.5, 0.5) };
                for j in 0..i {
                    let nj = ws.normals[j];
                    let dot = h * (nj[0] * c[0] + nj[1] * c[1]);
                    ws.jac.add(j, i - 1, w_lo * dot);
                    if i < n {
                        ws.jac.add(j, i, w_hi * dot);
                    }
                }
            }
        }
    }
}

/// The node tangent angle a resistance tensor `r` (its x-y block) was evaluated at: the angle
/// of one of its principal axes, the one closest to `guess` (mod pi/2), the node's tangent at
/// the start of the step. For a slender-body drag R = l [zeta_t t t^T + zeta_n (I - t t^T)]
/// the principal axes are the tangent t and the normal, so this recovers t whether the fluid
/// saw the start-of-step geometry (a Gauss-Seidel pass: then it equals `guess`) or an
/// iterate at the end of the step (strong coupling with rollback: then co-rotating from
/// `guess` would rotate R twice). An isotropic R has no axis; then `guess`.
fn resistance_axis(r: &[[f64; 2]; 2], guess: f64) -> f64 {
    let (d, b) = (r[0][0] - r[1][1], 0.5 * (r[0][1] + r[1][0]));
    let anisotropy = d.hypot(2.0 * b);
    if anisotropy <= 1e-12 * (r[0][0].abs() + r[1][1].abs()) {
        return guess;
    }
    // Principal angle psi, defined mod pi/2 as an axis of either eigenvalue.
    let psi = 0.5 * (2.0 * b).atan2(d);
    let quarter = std::f64::consts::FRAC_PI_2;
    psi + ((guess - psi) / quarter).round() * quarter
}

/// Tangent angle of node `i` (1 ..= N): the direction of the chord r_{i+1} - r_{i-1}, i.e. the
/// mean of the adjacent segment angles, and the last segment's angle at the tip. This is the
/// tangent the RFT fluid uses.
fn node_angle(angles: &[f64], i: usize) -> f64 {
    if i == angles.len() {
        angles[i - 1]
    } else {
        0.5 * (angles[i - 1] + angles[i])
    }
}

pub(crate) fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn norm(a: Vec3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}
