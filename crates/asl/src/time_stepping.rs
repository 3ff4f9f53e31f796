//! The projection time step of Sections 4.1-4.2 (eq. 13 and eq. 15) and the run loop.
//!
//! One step from $t^n$ to $t^{n+1}$:
//! 1. with [`crate::HoleTreatment::InitialValue`] only, imposed face velocities are written into
//!    $\vec v^n$, $\vec a^n$ (the paper's overset coupling; by default they are constraints of
//!    step 5 instead, see [`crate::holes`]);
//! 2. CFL check on $\vec v^n$;
//! 3. the viscoelastic stress is advanced with the extrapolated velocity
//!    $\vec v^{n+1/2} = \tfrac32\vec v^n - \tfrac12\vec v^{n-1}$; the momentum source is
//!    $\nabla\cdot\tau^{n+1/2} = \tfrac12(\nabla\cdot\tau^n + \nabla\cdot\tau^{n+1})$ (the first
//!    term kept from the previous step);
//! 4. Crank-Nicolson for the gauge velocity with the full viscous stress
//!    $\nabla\cdot(\mu(\nabla\vec v + \nabla\vec v^T))$ (eq. 15 with the viscosity jump),
//!    $\rho(\vec a^{n+1}-\vec a^n)/\Delta t + \rho\,[\tfrac32 N^n - \tfrac12 N^{n-1}] =
//!    \tfrac12 L(\vec a^n + \vec a^{n+1}) +
//!    \tfrac12 T'[(2\vec v - \vec a)^n + (2\vec v - \vec a)^{n+1}] +
//!    \nabla\cdot\tau^{n+1/2} + \vec f$,
//!    with $L$ the per-component operator $\nabla\cdot(\mu\nabla\,\cdot)$, $T'$ the interface
//!    operator of [`crate::stokes::InterfaceCoupling`], $\vec v = \vec a + \nabla_h\phi$,
//!    $N = (\vec v\cdot\nabla)\vec v$ in the mucus and the tangential wall value
//!    $\vec a_T^{n+1} = \vec V_T - (2\partial_T\phi^n - \partial_T\phi^{n-1})$ (eq. 15);
//! 5. $\nabla_h^2\phi^{n+1} = -\nabla_h\cdot\vec a^{n+1}$ by the FFT solver,
//!    $\vec v^{n+1} = \vec a^{n+1} + \nabla_h\phi^{n+1}$ (eq. 13); with constrained faces, steps
//!    4 and 5 together are solved for the increments on those faces that make
//!    $\vec v^{n+1}$ take the imposed values there (below);
//! 6. pressure $p^{n+1/2} = -\rho(\phi^{n+1}-\phi^n)/\Delta t + \mu\nabla_h^2\phi^{n+1/2}$;
//! 7. NaN checks.
//!
//! **BDF2** ([`crate::TimeScheme::Bdf2`]): step 4 becomes
//! $\rho(\alpha_0\vec a^{n+1} - (1+\omega)\vec a^n + \tfrac{\omega^2}{1+\omega}\vec a^{n-1})/\Delta t +
//! \rho[(1+\omega)N^n - \omega N^{n-1}] = (L + T'(2\Pi - I))\vec a^{n+1} + \nabla\cdot\tau^{n+1} + \vec f$
//! with $\omega = \Delta t/\Delta t_{prev}$, $\alpha_0 = (1+2\omega)/(1+\omega)$ (backward Euler
//! after a restart), the same implicit operator with $h = \Delta t/(\alpha_0\rho)$, and the
//! pressure is
//! $p^{n+1} = -\rho(\alpha_0\phi^{n+1} - (1+\omega)\phi^n + \tfrac{\omega^2}{1+\omega}\phi^{n-1})/\Delta t +
//! \mu\nabla_h^2\phi^{n+1}$.
//!
//! **Why step 4 is the full stress.** The discrete stress divergence is
//! $V = L + T' + G(\mu D\,\cdot)$, and $D\vec v = 0$, so the momentum equation for $\vec v$ is
//! $\rho\,\delta_t\vec v = -Gp + \tfrac12 (L + T')(\vec v^n + \vec v^{n+1}) + \dots$. With
//! $\vec v = \vec a + G\phi$ and the commutator $(L + T')G\phi - G(\mu\nabla_h^2\phi) = 2T'G\phi$
//! (the gauge commutator of the viscosity jump, exact on the MAC grid), everything that is not a
//! gradient stays in the equation for $\vec a$: $T'\vec a + 2T'G\phi = T'(2\vec v - \vec a)$;
//! the gradient part is the pressure of step 6, unchanged. Where $\mu$ is uniform $T' = 0$ and
//! the scheme is the paper's.
//!
//! **How step 4 is solved.** $T'$ couples the components and, through $\vec v^{n+1}$, the
//! projection, so the system $(I - hL)\vec a - hT'(2\Pi\vec a - \vec a) = \vec b$
//! ($h = \Delta t/2\rho$, $\Pi$ the projection of step 5) is solved implicitly by GMRES
//! ([`crate::krylov`]), right-preconditioned by $P = I - hL$, i.e. by the per-mode
//! FFT/tridiagonal solves. The unknown is a correction $w$ of the right-hand side on the five
//! interface planes only, $\vec a = P^{-1}(\vec b + w)$, $(I - B)w = B\vec b$,
//! $Bq = hT'(2\Pi - I)P^{-1}q$; one application of $B$ costs three tridiagonal solves and one
//! Poisson solve. $B\vec b$ comes from the plain solve and projection at no extra cost; when it
//! is below the tolerance (flows without $\partial_y v_x$, $\partial_z v_x$ or tangential
//! divergence at the interface, such as the flat shear flows) no iteration is done.
//! Otherwise the step pays the iterations plus one more solve and projection.
//!
//! **Hole constraints.** The same GMRES carries the increments $\vec f$ on the constrained faces
//! as further unknowns: their equations are $E^T\Pi P^{-1}(\vec b + w + E\vec f) = \vec V$, rows
//! weighted so that their residual is measured against the imposed values. GMRES is restarted
//! every `interface_max_iterations` iterations when there is a viscosity jump (the band vectors are
//! large) and runs up to `hole_max_iterations` in all. `crates/overset/examples/hole_retention.rs`
//! measures 6 to 12 iterations for a cilium-sized column of holes at diffusion numbers
//! $\nu\Delta t/h^2$ from 0.016 to 3800.
use crate::error::AslError;
use crate::field::{Field, VectorField};
use crate::grid::{CartesianGrid, Center};
use crate::holes::HoleConstraints;
use crate::krylov::Gmres;
use crate::model::{AslModel, AslParameters, BottomBoundary, TimeScheme, TopBoundary};
use crate::operators::{convective_term, divergence, gradient};
use crate::poisson::{PoissonSolver, XLineOperator};
use crate::stokes::{InterfaceCoupling, TangentialCondition, ViscousOperator};
use rayon::prelude::*;

/// Solvers and work arrays of the projection scheme, planned once per grid.
#[derive(Debug)]
pub struct ProjectionStepper {
    poisson: PoissonSolver,
    viscous_normal: ViscousOperator,
    viscous_tangential: ViscousOperator,
    /// `I - h L` for the normal and tangential components, keyed by `h`.
    crank_nicolson: Option<(f64, XLineOperator, XLineOperator)>,
    /// phi^{n-1} kept through the step (BDF2 pressure).
    phi_prev: Field<Center>,
    rhs: VectorField,
    convection: VectorField,
    polymer: VectorField,
    divergence: Field<Center>,
    new_bottom: [Vec<f64>; 2],
    new_lid: [Vec<f64>; 2],
    interface: Option<InterfaceSolve>,
    constraint: ConstraintSolve,
}

/// The interface terms of the full viscous stress and their band work vectors.
#[derive(Debug)]
struct InterfaceSolve {
    coupling: InterfaceCoupling,
    /// Band work vectors.
    work: Vec<f64>,
    image: Vec<f64>,
}

/// Restarted GMRES for the interface band and the hole increments, with its vectors; sized
/// for the current number of unknowns (the vectors keep their capacity across steps).
#[derive(Debug)]
struct ConstraintSolve {
    gmres: Gmres,
    rhs: Vec<f64>,
    residual: Vec<f64>,
    solution: Vec<f64>,
    increment: Vec<f64>,
    image: Vec<f64>,
    /// GMRES iterations of the last step.
    last_iterations: usize,
    /// Force of the hole constraints on the liquid in the last step \[N\].
    last_hole_force: [f64; 3],
}

impl ConstraintSolve {
    fn new(restart: usize) -> Self {
        Self {
            gmres: Gmres::new(0, restart),
            rhs: Vec::new(),
            residual: Vec::new(),
            solution: Vec::new(),
            increment: Vec::new(),
            image: Vec::new(),
            last_iterations: 0,
            last_hole_force: [0.0; 3],
        }
    }

    fn resize(&mut self, n: usize) {
        self.gmres.resize(n);
        for v in [
            &mut self.rhs,
            &mut self.residual,
            &mut self.solution,
            &mut self.increment,
            &mut self.image,
        ] {
            v.resize(n, 0.0);
        }
    }

    /// Solves `op x = rhs` into `solution` by GMRES restarted every `gmres` capacity
    /// iterations, at most `max_iterations` applications in all (the restarts' residual
    /// evaluations included).
    fn solve(
        &mut self,
        op: &mut ConstrainedOperator<'_>,
        tolerance: f64,
        max_iterations: usize,
    ) -> crate::krylov::GmresOutcome {
        self.solution.fill(0.0);
        self.residual.copy_from_slice(&self.rhs);
        let mut total = 0;
        loop {
            let outcome = self.gmres.solve(
                |q, out| op.apply(q, out),
                &self.residual,
                &mut self.increment,
                tolerance,
            );
            total += outcome.iterations;
            self.solution
                .iter_mut()
                .zip(&self.increment)
                .for_each(|(x, d)| *x += d);
            if outcome.converged || total >= max_iterations || outcome.iterations == 0 {
                return crate::krylov::GmresOutcome {
                    iterations: total,
                    ..outcome
                };
            }
            // Restart from the true residual.
            op.apply(&self.solution, &mut self.image);
            total += 1;
            self.residual
                .iter_mut()
                .zip(self.rhs.iter().zip(&self.image))
                .for_each(|(r, (b, a))| *r = b - a);
        }
    }
}

/// The operator of the constrained solve, `x = (w, f) -> (w - B(w + E f), E^T Pi P^{-1}(w + E f))`
/// (see the comment in [`Simulation::step`]). One application: three FFT/tridiagonal
/// solves and one Poisson solve.
struct ConstrainedOperator<'a> {
    g: &'a CartesianGrid,
    poisson: &'a mut PoissonSolver,
    cn: [&'a XLineOperator; 2],
    /// Work fields: the scattered unknowns, `P^{-1}` of them, the potential and its source.
    input: &'a mut VectorField,
    solved: &'a mut VectorField,
    psi: &'a mut Field<Center>,
    divergence: &'a mut Field<Center>,
    interface: Option<&'a mut InterfaceSolve>,
    holes: &'a HoleConstraints,
    h: f64,
    nb: usize,
    /// Weight of the hole rows.
    hole_weight: f64,
}

impl ConstrainedOperator<'_> {
    fn apply(&mut self, q: &[f64], out: &mut [f64]) {
        let (g, nb) = (self.g, self.nb);
        self.input.fill(0.0);
        if let Some(ifc) = self.interface.as_ref() {
            ifc.coupling.scatter(&q[..nb], self.input);
        }
        let mut off = nb;
        for (d, field) in [
            self.input.x.data_mut(),
            self.input.y.data_mut(),
            self.input.z.data_mut(),
        ]
        .into_iter()
        .enumerate()
        {
            for &f in &self.holes.faces[d] {
                field[f] += q[off];
                off += 1;
            }
        }
        let spectral = self.poisson.spectral_mut();
        spectral.solve(self.cn[0], &self.input.x, &mut self.solved.x);
        spectral.solve(self.cn[1], &self.input.y, &mut self.solved.y);
        spectral.solve(self.cn[1], &self.input.z, &mut self.solved.z);
        divergence(g, self.solved, self.divergence);
        self.divergence
            .data_mut()
            .par_iter_mut()
            .for_each(|d| *d = -*d);
        self.poisson.solve(self.divergence, self.psi);
        if let Some(ifc) = self.interface.as_mut() {
            let InterfaceSolve {
                coupling, image, ..
            } = &mut **ifc;
            let out = &mut out[..nb];
            coupling.gather(self.solved, image);
            image.iter_mut().for_each(|v| *v = -*v);
            coupling.add_gradient(2.0, self.psi, image);
            // image = 2 G psi - z; 2 v - z = z + 2 G psi = image + 2 z.
            coupling.gather(self.solved, out);
            image
                .iter_mut()
                .zip(out.iter())
                .for_each(|(i, z)| *i += 2.0 * z);
            coupling.apply(self.h, image, out);
            out.iter_mut().zip(&q[..nb]).for_each(|(o, q)| *o = q - *o);
        }
        let mut off = nb;
        for (d, field) in [
            self.solved.x.data(),
            self.solved.y.data(),
            self.solved.z.data(),
        ]
        .into_iter()
        .enumerate()
        {
            for &f in &self.holes.faces[d] {
                out[off] = self.hole_weight * (field[f] + face_gradient(g, self.psi, d, f));
                off += 1;
            }
        }
    }
}

/// The face gradient of a cell-centred scalar on face `f` (flat index) of family `d`, as
/// [`gradient`] computes it.
fn face_gradient(g: &CartesianGrid, phi: &Field<Center>, d: usize, f: usize) -> f64 {
    let (nx, ny, nz) = (g.nx(), g.ny(), g.nz());
    let plane = ny * nz;
    let (i, j, k) = (f / plane, (f % plane) / nz, f % nz);
    let p = phi.data();
    match d {
        0 if i == 0 || i == nx => 0.0,
        0 => (p[f] - p[f - plane]) / g.dx_centres(i),
        1 => (p[f] - p[i * plane + ((j + ny - 1) % ny) * nz + k]) / g.dy(),
        _ => (p[f] - p[i * plane + j * nz + (k + nz - 1) % nz]) / g.dz(),
    }
}

/// The control volume of face `f` of family `d` \[m³\].
fn face_volume(g: &CartesianGrid, d: usize, f: usize) -> f64 {
    let i = f / (g.ny() * g.nz());
    let dx = if d == 0 { g.dx_centres(i) } else { g.dx(i) };
    dx * g.dy() * g.dz()
}

impl ProjectionStepper {
    /// Plans the solvers for `model`.
    pub fn new(model: &AslModel) -> Self {
        let g = &model.grid;
        let p = &model.params;
        let bottom = match p.bottom {
            BottomBoundary::NoSlip => TangentialCondition::Dirichlet,
            BottomBoundary::FreeSlip => TangentialCondition::Neumann,
        };
        let top = match p.top {
            TopBoundary::AirShear { .. } => TangentialCondition::Neumann,
            TopBoundary::Lid { .. } => TangentialCondition::Dirichlet,
        };
        let plane = g.ny() * g.nz();
        Self {
            poisson: PoissonSolver::new(g),
            viscous_normal: ViscousOperator::normal(g, &model.viscosity, p.effective_share()),
            viscous_tangential: ViscousOperator::tangential(
                g,
                &model.viscosity,
                p.effective_share(),
                bottom,
                top,
            ),
            crank_nicolson: None,
            phi_prev: Field::zeros(g),
            rhs: VectorField::zeros(g),
            convection: VectorField::zeros(g),
            polymer: VectorField::zeros(g),
            divergence: Field::zeros(g),
            new_bottom: [vec![0.0; plane], vec![0.0; plane]],
            new_lid: [vec![0.0; plane], vec![0.0; plane]],
            interface: InterfaceCoupling::new(g, &model.viscosity, p.effective_share()).map(
                |coupling| {
                    let n = coupling.band_len();
                    InterfaceSolve {
                        coupling,
                        work: vec![0.0; n],
                        image: vec![0.0; n],
                    }
                },
            ),
            constraint: ConstraintSolve::new(if p.grid.mucus_cells > 0 && p.grid.pcl_cells > 0 {
                p.numerics.interface_max_iterations
            } else {
                p.numerics.hole_max_iterations
            }),
        }
    }

    /// Bytes of solver work space and scratch fields.
    pub fn memory_bytes(&self) -> usize {
        let f = |v: &VectorField| 8 * (v.x.data().len() + v.y.data().len() + v.z.data().len());
        self.poisson.memory_bytes()
            + self
                .interface
                .as_ref()
                .map_or(0, |i| 8 * (i.work.len() + i.image.len()))
            + self.constraint.gmres.memory_bytes()
            + 8 * 5 * self.constraint.rhs.capacity()
            + f(&self.rhs)
            + f(&self.convection)
            + f(&self.polymer)
            + 8 * (self.divergence.data().len() + self.phi_prev.data().len())
    }

    /// The Poisson solver (also usable on its own).
    pub fn poisson_mut(&mut self) -> &mut PoissonSolver {
        &mut self.poisson
    }
}

/// Largest Courant number and where; error above `limit`.
fn cfl_check(
    g: &CartesianGrid,
    v: &VectorField,
    dt: f64,
    limit: f64,
    time: f64,
) -> Result<f64, AslError> {
    let nx = g.nx();
    let (cx, ix) = {
        let pl = g.ny() * g.nz();
        let (n, c) =
            v.x.data()
                .par_iter()
                .enumerate()
                .map(|(n, u)| {
                    let f = n / pl;
                    let h = if f == 0 || f == nx {
                        g.dx(f.min(nx - 1))
                    } else {
                        g.dx_centres(f)
                    };
                    let c = u.abs() * dt / h;
                    (n, if c.is_nan() { f64::INFINITY } else { c })
                })
                .reduce(|| (0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        (c, v.x.unravel(n))
    };
    let (iy, uy) = v.y.argmax_abs();
    let (iz, uz) = v.z.argmax_abs();
    let candidates = [
        (cx, ix, "velocity_x"),
        (uy * dt / g.dy(), iy, "velocity_y"),
        (uz * dt / g.dz(), iz, "velocity_z"),
    ];
    let mut worst = candidates[0];
    for c in candidates {
        if !c.0.is_finite() {
            return Err(AslError::NonFinite {
                time,
                cell: c.1,
                variable: c.2,
            });
        }
        if c.0 > worst.0 {
            worst = c;
        }
    }
    if worst.0 > limit {
        return Err(AslError::CflViolation {
            time,
            cell: worst.1,
            variable: worst.2,
            courant: worst.0,
            limit,
        });
    }
    Ok(worst.0)
}

/// Projection (eq. 13): `lap = -D a`, `phi = lap^{-1}(lap)`, `v = a + G phi`.
fn project(
    g: &CartesianGrid,
    poisson: &mut PoissonSolver,
    a: &VectorField,
    lap: &mut Field<Center>,
    phi: &mut Field<Center>,
    v: &mut VectorField,
) {
    divergence(g, a, lap);
    lap.data_mut().par_iter_mut().for_each(|d| *d = -*d);
    poisson.solve(lap, phi);
    gradient(g, phi, v);
    v.axpy(1.0, a);
}

/// `out = c_new a + c_old a_old + extra`, the BDF2 history, for one component.
fn combine_levels(
    out: &mut [f64],
    a: &[f64],
    a_old: &[f64],
    c_new: f64,
    c_old: f64,
    extra: impl Fn(usize) -> f64 + Sync,
) {
    out.par_iter_mut()
        .zip(a.par_iter().zip(a_old.par_iter()))
        .enumerate()
        .for_each(|(n, (o, (a, b)))| *o = c_new * a + c_old * b + extra(n));
}

/// `out = a + h * out + c * (source)`, the explicit half of Crank-Nicolson, for one component.
fn combine(out: &mut [f64], a: &[f64], h: f64, extra: impl Fn(usize) -> f64 + Sync) {
    out.par_iter_mut()
        .zip(a.par_iter())
        .enumerate()
        .for_each(|(n, (o, a))| *o = a + h * *o + extra(n));
}

fn norm2(a: &[f64]) -> f64 {
    a.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// A model together with its stepper: the object a caller drives.
#[derive(Debug)]
pub struct Simulation {
    model: AslModel,
    stepper: ProjectionStepper,
    last_courant: f64,
}

impl Simulation {
    /// Builds the model at rest and plans its solvers.
    pub fn new(params: AslParameters) -> Result<Self, AslError> {
        let model = AslModel::new(params)?;
        let stepper = ProjectionStepper::new(&model);
        Ok(Self {
            model,
            stepper,
            last_courant: 0.0,
        })
    }
    /// The model state.
    pub fn model(&self) -> &AslModel {
        &self.model
    }
    /// Mutable model state (initial conditions, imposed velocities, body force).
    pub fn model_mut(&mut self) -> &mut AslModel {
        &mut self.model
    }
    /// Simulated time \[s\].
    pub fn time(&self) -> f64 {
        self.model.time
    }
    /// Courant number of the last step.
    pub fn last_courant(&self) -> f64 {
        self.last_courant
    }
    /// GMRES iterations of the constrained solve (interface viscous stress and hole
    /// constraints) in the last step, restarts included (zero when the first residual was
    /// already below tolerance, or there is neither a viscosity jump nor a constrained face).
    pub fn last_interface_iterations(&self) -> usize {
        self.stepper.constraint.last_iterations
    }
    /// Force that the hole constraints exerted on the liquid in the last step \[N\]: the sum
    /// over the constrained faces of the increment times the control volume over the factor of
    /// the force densities in the right-hand side ($\rho f V_f/\Delta t$ for Crank-Nicolson,
    /// $\alpha_0\rho f V_f/\Delta t$ for BDF2).
    /// For a body moving through the liquid this is minus the hydrodynamic force on the
    /// body's hole region.
    pub fn hole_force(&self) -> [f64; 3] {
        self.stepper.constraint.last_hole_force
    }
    /// Bytes of all arrays (state, stress, solver work space).
    pub fn memory_bytes(&self) -> usize {
        let m = &self.model;
        let v = |v: &VectorField| 8 * (v.x.data().len() + v.y.data().len() + v.z.data().len());
        let s = |f: &Field<Center>| 8 * f.data().len();
        v(&m.velocity)
            + v(&m.velocity_old)
            + v(&m.gauge)
            + v(&m.gauge_old)
            + v(&m.convection_old)
            + v(&m.polymer_force)
            + s(&m.phi)
            + s(&m.phi_old)
            + s(&m.lap_phi)
            + s(&m.pressure)
            + m.stress.as_ref().map_or(0, |t| t.memory_bytes())
            + self.stepper.memory_bytes()
    }

    /// Runs steps of `dt` until `time >= t_end - dt/2`.
    pub fn run_until(&mut self, t_end: f64, dt: f64) -> Result<(), AslError> {
        while self.model.time < t_end - 0.5 * dt {
            self.step(dt)?;
        }
        Ok(())
    }

    /// Advances the model by one step of `dt` \[s\] (see the module documentation).
    pub fn step(&mut self, dt: f64) -> Result<(), AslError> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(AslError::InvalidParameter {
                name: "dt",
                reason: format!("time step must be positive and finite, got {dt}"),
            });
        }
        let m = &mut self.model;
        let s = &mut self.stepper;
        let (t0, t1) = (m.time, m.time + dt);
        m.apply_imposed()?;
        let g = &m.grid;
        let p = &m.params;
        let (nx, ny, nz) = (g.nx(), g.ny(), g.nz());
        let plane = ny * nz;
        let rho = p.density;
        self.last_courant = cfl_check(g, &m.velocity, dt, p.numerics.cfl_limit, t0)?;

        // Convective term N^n in the mucus (Section 3.3.2), extrapolated as in eq. 15.
        let convect = p.mucus_convection && g.mucus_cells() > 0;
        if convect {
            let pcl = g.pcl_cells();
            convective_term(g, &m.velocity, |i| i > pcl, |i| i >= pcl, &mut s.convection);
        }
        // Time-scheme coefficients. Crank-Nicolson: rhs = a^n + h L a^n + (dt/rho) S with
        // h = dt/(2 rho) and S the sources at n+1/2. BDF2 with step ratio w = dt/dt_prev:
        // rhs = c_new a^n + c_old a^{n-1} + h S^{n+1} with h = dt/(alpha_0 rho),
        // alpha_0 = (1+2w)/(1+w), c_new = (1+w)/alpha_0, c_old = -w^2/((1+w) alpha_0); its first
        // step is backward Euler. Explicit terms are extrapolated with (e_new, e_old).
        let bdf = p.numerics.time_scheme == TimeScheme::Bdf2;
        let (h, c_new, c_old, e_new, e_old) = match (bdf, m.history) {
            (false, true) => (dt / (2.0 * rho), 1.0, 0.0, 1.5, -0.5),
            (false, false) => (dt / (2.0 * rho), 1.0, 0.0, 1.0, 0.0),
            (true, true) => {
                let w = dt / m.last_dt;
                let a0 = (1.0 + 2.0 * w) / (1.0 + w);
                (
                    dt / (a0 * rho),
                    (1.0 + w) / a0,
                    -(w * w / (1.0 + w)) / a0,
                    1.0 + w,
                    -w,
                )
            }
            (true, false) => (dt / rho, 1.0, 0.0, 1.0, 0.0),
        };
        // Multiplier of the force densities in the right-hand side.
        let c = if bdf { h } else { dt / rho };
        let c_conv = if bdf { h * rho } else { dt };
        // Weights of the boundary gauge values and the polymer force at the two levels.
        let (old_level, polymer_new, polymer_old) = if bdf {
            (0.0, 1.0, 0.0)
        } else {
            (1.0, 0.5, 0.5)
        };

        // Viscoelastic stress: tau^{n+1/2} = (tau^n + tau^{n+1}) / 2 (Crank-Nicolson) or
        // tau^{n+1} (BDF2), advanced with the velocity extrapolated to n+1/2.
        let (w_new, w_old) = if m.history { (1.5, -0.5) } else { (1.0, 0.0) };
        let top_is_traction = matches!(p.top, TopBoundary::AirShear { .. });
        if let Some(stress) = m.stress.as_mut() {
            if !m.polymer_force_valid {
                m.polymer_force.fill(0.0);
                stress.add_divergence(g, 1.0, !top_is_traction, &mut m.polymer_force);
            }
            s.rhs
                .set_combination(w_new, &m.velocity, w_old, &m.velocity_old);
            stress.advance(g, &s.rhs, dt, t1)?;
            s.polymer.fill(0.0);
            stress.add_divergence(g, 1.0, !top_is_traction, &mut s.polymer);
        }

        // Implicit operators I - h L for this h (cached).
        if s.crank_nicolson.as_ref().is_none_or(|c| c.0 != h) {
            s.crank_nicolson = Some((
                h,
                s.viscous_normal.crank_nicolson(h),
                s.viscous_tangential.crank_nicolson(h),
            ));
        }
        if bdf {
            s.phi_prev.copy_from(&m.phi_old);
        }

        // Explicit part and sources: rhs = base + c (-rho N + div tau + f).
        let polymer_on = m.stress.is_some();
        let body = m.body_force_field.as_ref();
        let fb = p.body_force;
        {
            let (conv, conv_old) = (&s.convection, &m.convection_old);
            let (pol, pol_old) = (&s.polymer, &m.polymer_force);
            let source = |d: usize, n: usize| {
                let pick = |v: &VectorField| match d {
                    0 => v.x.data()[n],
                    1 => v.y.data()[n],
                    _ => v.z.data()[n],
                };
                let mut e = c * fb[d];
                if convect {
                    e -= c_conv * (e_new * pick(conv) + e_old * pick(conv_old));
                }
                if polymer_on {
                    e += c * (polymer_new * pick(pol) + polymer_old * pick(pol_old));
                }
                if let Some(b) = body {
                    e += c * pick(b);
                }
                e
            };
            let old = &m.gauge_old;
            if bdf {
                combine_levels(
                    s.rhs.x.data_mut(),
                    m.gauge.x.data(),
                    old.x.data(),
                    c_new,
                    c_old,
                    |n| {
                        let f = n / plane;
                        if f == 0 || f == nx {
                            f64::NAN
                        } else {
                            source(0, n)
                        }
                    },
                );
                combine_levels(
                    s.rhs.y.data_mut(),
                    m.gauge.y.data(),
                    old.y.data(),
                    c_new,
                    c_old,
                    |n| source(1, n),
                );
                combine_levels(
                    s.rhs.z.data_mut(),
                    m.gauge.z.data(),
                    old.z.data(),
                    c_new,
                    c_old,
                    |n| source(2, n),
                );
            } else {
                s.viscous_normal.apply(g, &m.gauge.x, &mut s.rhs.x);
                combine(s.rhs.x.data_mut(), m.gauge.x.data(), h, |n| {
                    let f = n / plane;
                    if f == 0 || f == nx {
                        f64::NAN // pinned rows, overwritten below
                    } else {
                        source(0, n)
                    }
                });
                s.viscous_tangential.apply(g, &m.gauge.y, &mut s.rhs.y);
                combine(s.rhs.y.data_mut(), m.gauge.y.data(), h, |n| source(1, n));
                s.viscous_tangential.apply(g, &m.gauge.z, &mut s.rhs.z);
                combine(s.rhs.z.data_mut(), m.gauge.z.data(), h, |n| source(2, n));
            }
            s.rhs.x.plane_mut(0).fill(0.0);
            s.rhs.x.plane_mut(nx).fill(0.0);
        }

        // Boundary values of the tangential gauge velocity (eq. 15) and surface traction.
        let tangential_phi = |phi: &Field<Center>, i: usize, comp: usize, n: usize| -> f64 {
            let (j, k) = (n / nz, n % nz);
            if comp == 0 {
                (phi.get(i, j, k) - phi.get(i, (j + ny - 1) % ny, k)) / g.dy()
            } else {
                (phi.get(i, j, k) - phi.get(i, j, (k + nz - 1) % nz)) / g.dz()
            }
        };
        // phi^{n+1} extrapolated: 2 phi^n - phi^{n-1} (eq. 15), or with the BDF2 step ratio.
        let (x_new, x_old) = if bdf { (e_new, e_old) } else { (2.0, -1.0) };
        if p.bottom == BottomBoundary::NoSlip {
            let bc = s.viscous_tangential.bottom_coefficient;
            for comp in 0..2 {
                let new = &mut s.new_bottom[comp];
                for (n, v) in new.iter_mut().enumerate() {
                    *v = -(x_new * tangential_phi(&m.phi, 0, comp, n)
                        + x_old * tangential_phi(&m.phi_old, 0, comp, n));
                }
                let rhs = if comp == 0 {
                    s.rhs.y.plane_mut(0)
                } else {
                    s.rhs.z.plane_mut(0)
                };
                for ((r, a), b) in rhs.iter_mut().zip(new.iter()).zip(&m.bottom_gauge[comp]) {
                    *r += h * bc * (a + old_level * b);
                }
            }
        }
        match p.top {
            TopBoundary::AirShear { .. } => {
                let (s0, s1) = (p.top.traction(t0), p.top.traction(t1));
                let q = c / g.dx(nx - 1);
                let add = if bdf {
                    [q * s1[0], q * s1[1]]
                } else {
                    [q * 0.5 * (s0[0] + s1[0]), q * 0.5 * (s0[1] + s1[1])]
                };
                s.rhs
                    .y
                    .plane_mut(nx - 1)
                    .iter_mut()
                    .for_each(|r| *r += add[0]);
                s.rhs
                    .z
                    .plane_mut(nx - 1)
                    .iter_mut()
                    .for_each(|r| *r += add[1]);
            }
            TopBoundary::Lid { velocity } => {
                let tc = s.viscous_tangential.top_coefficient;
                for (comp, &lid) in velocity.iter().enumerate() {
                    let new = &mut s.new_lid[comp];
                    for (n, v) in new.iter_mut().enumerate() {
                        *v = lid
                            - (x_new * tangential_phi(&m.phi, nx - 1, comp, n)
                                + x_old * tangential_phi(&m.phi_old, nx - 1, comp, n));
                    }
                    let rhs = if comp == 0 {
                        s.rhs.y.plane_mut(nx - 1)
                    } else {
                        s.rhs.z.plane_mut(nx - 1)
                    };
                    for ((r, a), b) in rhs.iter_mut().zip(new.iter()).zip(&m.lid_gauge[comp]) {
                        *r += h * tc * (a + old_level * b);
                    }
                }
            }
        }
        if bdf {
            m.gauge_old.copy_from(&m.gauge);
        }

        // Explicit half of the interface terms (Crank-Nicolson only):
        // h T'(a^n + 2 G phi^n) = h T'(2 v^n - a^n).
        if let Some(ifc) = s.interface.as_mut().filter(|_| !bdf) {
            ifc.coupling.gather(&m.velocity, &mut ifc.work);
            ifc.coupling.gather(&m.gauge, &mut ifc.image);
            ifc.work
                .iter_mut()
                .zip(&ifc.image)
                .for_each(|(w, a)| *w = 2.0 * *w - a);
            ifc.coupling.apply(h, &ifc.work, &mut ifc.image);
            ifc.coupling.scatter_add(1.0, &ifc.image, &mut s.rhs);
        }

        // Implicit solves for a^{n+1} with P = I - h L (per component, FFT + tridiagonal), then
        // the projection: lap phi^{n+1} = -div a^{n+1}; v^{n+1} = a^{n+1} + grad phi^{n+1}.
        let (_, cn_x, cn_t) = s.crank_nicolson.as_ref().expect("set above");
        let solve_p = |poisson: &mut PoissonSolver, rhs: &VectorField, out: &mut VectorField| {
            let spectral = poisson.spectral_mut();
            spectral.solve(cn_x, &rhs.x, &mut out.x);
            spectral.solve(cn_t, &rhs.y, &mut out.y);
            spectral.solve(cn_t, &rhs.z, &mut out.z);
        };
        solve_p(&mut s.poisson, &s.rhs, &mut m.gauge);
        project(
            g,
            &mut s.poisson,
            &m.gauge,
            &mut s.divergence,
            &mut m.phi_old,
            &mut m.velocity_old,
        );

        // The implicit half of the interface terms and the hole constraints. The system is
        // (I - h L) a - h T'(2 v(a) - a) = b + E f with v(a) = a + G phi(a) the projected
        // velocity and E f the increments on the constrained faces, which must end with
        // E^T v = V. With a = P^{-1}(b + w + E f) for a band vector w, the unknowns x = (w, f)
        // solve (w - B(w + E f), E^T Pi P^{-1}(w + E f)) = (B b, V - E^T Pi P^{-1} b),
        // B q = h T'(2 Pi - I) P^{-1} q, by restarted GMRES; the right-hand side comes from the
        // first solve and projection above.
        let nb = s.interface.as_ref().map_or(0, |i| i.coupling.band_len());
        let holes = &m.holes;
        let nh = holes.len();
        let cs = &mut s.constraint;
        cs.last_iterations = 0;
        cs.last_hole_force = [0.0; 3];
        if nb + nh > 0 {
            let n = nb + nh;
            cs.resize(n);
            let mut band_scale = 0.0;
            if let Some(ifc) = s.interface.as_mut() {
                let InterfaceSolve {
                    coupling,
                    work,
                    image,
                } = ifc;
                coupling.gather(&s.rhs, image);
                let b_norm = norm2(image);
                coupling.gather(&m.velocity_old, work);
                coupling.gather(&m.gauge, image);
                work.iter_mut()
                    .zip(image.iter())
                    .for_each(|(w, a)| *w = 2.0 * *w - a);
                band_scale = b_norm + h * coupling.norm_bound() * norm2(work);
                coupling.apply(h, work, &mut cs.rhs[..nb]);
            }
            // The hole rows are weighted so that their residual is measured against the hole
            // values, not against the (often much larger) interface terms.
            let hole_weight;
            let scale;
            {
                let (mut off, mut v_norm, mut v0_norm) = (nb, 0.0_f64, 0.0_f64);
                for (d, v0) in [
                    m.velocity_old.x.data(),
                    m.velocity_old.y.data(),
                    m.velocity_old.z.data(),
                ]
                .into_iter()
                .enumerate()
                {
                    for (&f, &target) in holes.faces[d].iter().zip(&holes.values[d]) {
                        let now = v0[f];
                        cs.rhs[off] = target - now;
                        v_norm += target * target;
                        v0_norm += now * now;
                        off += 1;
                    }
                }
                let hole_scale = v_norm.sqrt() + v0_norm.sqrt();
                hole_weight = if hole_scale > 0.0 {
                    (band_scale / hole_scale).max(1.0)
                } else {
                    1.0
                };
                cs.rhs[nb..].iter_mut().for_each(|r| *r *= hole_weight);
                scale = band_scale + hole_weight * hole_scale;
            }
            let tolerance = p.numerics.interface_tolerance * scale;
            if norm2(&cs.rhs) > tolerance {
                let max_iterations = if nh > 0 {
                    p.numerics.hole_max_iterations
                } else {
                    p.numerics.interface_max_iterations
                };
                let (_, cn_x, cn_t) = s.crank_nicolson.as_ref().expect("set above");
                let mut op = ConstrainedOperator {
                    g,
                    poisson: &mut s.poisson,
                    cn: [cn_x, cn_t],
                    input: &mut m.velocity_old,
                    solved: &mut m.gauge,
                    psi: &mut m.phi_old,
                    divergence: &mut s.divergence,
                    interface: s.interface.as_mut(),
                    holes,
                    h,
                    nb,
                    hole_weight,
                };
                let outcome = cs.solve(&mut op, tolerance, max_iterations);
                cs.last_iterations = outcome.iterations;
                if !outcome.converged {
                    return Err(AslError::NotConverged {
                        time: t1,
                        solver: if nh > 0 {
                            "hole-constrained viscous GMRES"
                        } else {
                            "interface viscous-stress GMRES"
                        },
                        iterations: outcome.iterations,
                        residual: outcome.residual / scale,
                    });
                }
                if let Some(ifc) = s.interface.as_ref() {
                    ifc.coupling
                        .scatter_add(1.0, &cs.solution[..nb], &mut s.rhs);
                }
                let mut off = nb;
                let mut force = [0.0; 3];
                for (d, rhs) in [s.rhs.x.data_mut(), s.rhs.y.data_mut(), s.rhs.z.data_mut()]
                    .into_iter()
                    .enumerate()
                {
                    for &f in &holes.faces[d] {
                        let inc = cs.solution[off];
                        rhs[f] += inc;
                        force[d] += inc * face_volume(g, d, f) / c;
                        off += 1;
                    }
                }
                cs.last_hole_force = force;
                solve_p(&mut s.poisson, &s.rhs, &mut m.gauge);
                project(
                    g,
                    &mut s.poisson,
                    &m.gauge,
                    &mut s.divergence,
                    &mut m.phi_old,
                    &mut m.velocity_old,
                );
            }
        }
        // Pressure at t^{n+1/2}.
        {
            let (phi_new, phi, lap_old, lap_new) = (&m.phi_old, &m.phi, &m.lap_phi, &s.divergence);
            let phi_prev = &s.phi_prev;
            let mu = &m.viscosity;
            m.pressure
                .data_mut()
                .par_iter_mut()
                .enumerate()
                .for_each(|(n, pr)| {
                    let i = n / plane;
                    *pr = if bdf {
                        // p^{n+1} = -(phi^{n+1} - c_new phi^n - c_old phi^{n-1}) / h + mu lap phi^{n+1}
                        -(phi_new.data()[n] - c_new * phi.data()[n] - c_old * phi_prev.data()[n])
                            / h
                            + mu[i] * lap_new.data()[n]
                    } else {
                        -rho * (phi_new.data()[n] - phi.data()[n]) / dt
                            + mu[i] * 0.5 * (lap_old.data()[n] + lap_new.data()[n])
                    };
                });
        }

        // Rotate levels.
        std::mem::swap(&mut m.velocity, &mut m.velocity_old);
        std::mem::swap(&mut m.phi, &mut m.phi_old);
        std::mem::swap(&mut m.lap_phi, &mut s.divergence);
        if convect {
            std::mem::swap(&mut m.convection_old, &mut s.convection);
        }
        if polymer_on {
            std::mem::swap(&mut m.polymer_force, &mut s.polymer);
            m.polymer_force_valid = true;
        }
        std::mem::swap(&mut m.bottom_gauge, &mut s.new_bottom);
        std::mem::swap(&mut m.lid_gauge, &mut s.new_lid);
        m.history = true;
        m.last_dt = dt;
        m.time = t1;
        m.iteration += 1;

        m.velocity
            .check_finite(t1, ["velocity_x", "velocity_y", "velocity_z"])?;
        m.phi.check_finite(t1, "gauge_potential")?;
        m.pressure.check_finite(t1, "pressure")?;
        Ok(())
    }
}
