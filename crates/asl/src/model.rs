//! The two-layer airway-surface-liquid model: parameters, boundary conditions and state.

use crate::error::AslError;
use crate::field::{Field, SymmetricTensorField, VectorField};
use crate::grid::{CartesianGrid, Center, GridParameters};
use crate::holes::{HoleConstraints, HoleTreatment};
use crate::viscoelastic::{InterfaceClosure, Limiter, MaxwellParameters, ViscoelasticStress};
use serde::{Deserialize, Serialize};

/// Condition at the epithelium, x = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BottomBoundary {
    /// No-slip wall (default; the paper's condition, Section 5).
    #[default]
    NoSlip,
    /// Free-slip wall (no normal flow, no shear): for verification in a periodic-like setting.
    FreeSlip,
}

/// Condition at the top of the mucus. The surface is flat with no normal flow in both cases.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum TopBoundary {
    /// Tidal-breathing air shear (Section 5: "a time-periodic air flow is imposed"): total
    /// tangential traction $s(t) = A \sin(2\pi t / T)$ on the mucus surface. The paper gives no
    /// values; both must be set.
    AirShear {
        /// Traction amplitude `[A_y, A_z]` \[Pa\].
        amplitude: [f64; 2],
        /// Breathing period `T` \[s\].
        period: f64,
    },
    /// No-slip lid moving with a constant tangential velocity (for tests).
    Lid {
        /// Lid velocity `[v_y, v_z]` \[m/s\].
        velocity: [f64; 2],
    },
}

impl TopBoundary {
    /// Surface traction `[s_y, s_z]` \[Pa\] at time `t` \[s\] (zero for a lid).
    pub fn traction(&self, t: f64) -> [f64; 2] {
        match *self {
            TopBoundary::AirShear { amplitude, period } => {
                let s = (2.0 * std::f64::consts::PI * t / period).sin();
                [amplitude[0] * s, amplitude[1] * s]
            }
            TopBoundary::Lid { .. } => [0.0, 0.0],
        }
    }
}

/// Numerical tunables of the scheme (not physical parameters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumericalParameters {
    /// Largest admissible advective Courant number $|u|\Delta t/h$ (default: `0.5`); above it a
    /// step returns [`AslError::CflViolation`].
    pub cfl_limit: f64,
    /// Limiter of the wave-propagation stress advection (default: monotonised central).
    pub limiter: Limiter,
    /// Relative tolerance of the GMRES iteration that adds the interface terms of the full
    /// viscous stress to the Crank-Nicolson solve (default: `1e-8`; see
    /// [`crate::time_stepping`]). The residual is measured against the size of the interface
    /// right-hand side and of the coupling term.
    #[serde(default = "default_interface_tolerance")]
    pub interface_tolerance: f64,
    /// Largest number of those GMRES iterations per step (default: `30`); above it a step
    /// returns [`AslError::NotConverged`].
    #[serde(default = "default_interface_iterations")]
    pub interface_max_iterations: usize,
    /// How imposed face velocities (the overset holes) enter the step (default: as constraints
    /// on the velocity at the end of the step; see [`crate::holes`]).
    #[serde(default)]
    pub hole_treatment: HoleTreatment,
    /// Largest number of GMRES iterations per step of the constrained solve when faces are
    /// constrained (default: `200`); the tolerance is `interface_tolerance`. Above it a step
    /// returns [`AslError::NotConverged`].
    #[serde(default = "default_hole_iterations")]
    pub hole_max_iterations: usize,
    /// Time discretisation of the viscous terms (default: Crank-Nicolson, eq. 15).
    #[serde(default)]
    pub time_scheme: TimeScheme,
}

/// Time discretisation of the viscous step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TimeScheme {
    /// Crank-Nicolson with the extrapolations of eq. 15 (the paper's scheme; default). Its
    /// amplification factor tends to -1 for the grid-scale modes at large `nu dt / h^2`, so
    /// what excites them (moving holes, a sudden start) rings from step to step.
    #[default]
    CrankNicolson,
    /// Second-order backward differentiation (variable step, backward Euler for the first step
    /// after a restart): L-stable, so the grid-scale modes are damped at any `nu dt / h^2`.
    /// The convection is extrapolated to the new level and the pressure is at `t^{n+1}`.
    Bdf2,
}

fn default_hole_iterations() -> usize {
    200
}

fn default_interface_tolerance() -> f64 {
    1e-8
}
fn default_interface_iterations() -> usize {
    30
}

impl Default for NumericalParameters {
    fn default() -> Self {
        Self {
            cfl_limit: 0.5,
            limiter: Limiter::MonotonizedCentral,
            interface_tolerance: default_interface_tolerance(),
            interface_max_iterations: default_interface_iterations(),
            hole_treatment: HoleTreatment::default(),
            hole_max_iterations: default_hole_iterations(),
            time_scheme: TimeScheme::default(),
        }
    }
}

/// All parameters of the airway-surface-liquid model (serde, unknown keys rejected).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AslParameters {
    /// Grid sizes and layer thicknesses (defaults: Section 5).
    pub grid: GridParameters,
    /// PCL dynamic viscosity $\mu$ \[Pa s\] (default: `1e-3` Pa s, Section 3.1.5).
    pub pcl_viscosity: f64,
    /// Mucus (solvent) viscosity $\mu_s$ \[Pa s\] (default: `0.1` Pa s, Section 3.1.6).
    pub mucus_viscosity: f64,
    /// Density of both layers \[kg/m³\] (default: `1010` kg/m³, $\rho_s$ of Section 3.1.6; the paper
    /// gives no separate PCL density).
    pub density: f64,
    /// Upper-convected Maxwell parameters of the mucus (default: Section 3.1.6); `None` makes the
    /// mucus Newtonian.
    pub maxwell: Option<MaxwellParameters>,
    /// Share $\theta$ of the PCL tangential traction carried by the mucus extra stress at the
    /// interface (default: `0.5`, Section 4.2: "half of the tangential stress ... is transferred
    /// to the tangential viscous stress within the viscoelastic fluid and half to the
    /// viscoelastic extra stress"). Ignored (taken as 0) for a Newtonian mucus.
    pub interface_polymer_share: f64,
    /// Keep the convective term $(\vec v\cdot\nabla)\vec v$ in the mucus (default: `true`,
    /// Section 3.3.2); the PCL is always unsteady Stokes (eq. 10).
    pub mucus_convection: bool,
    /// Condition at the epithelium (default: no-slip, Section 5).
    pub bottom: BottomBoundary,
    /// Condition at the top of the mucus (no default).
    pub top: TopBoundary,
    /// Uniform body force density `[f_x, f_y, f_z]` \[N/m³\] (default: zero).
    pub body_force: [f64; 3],
    /// Numerical tunables.
    pub numerics: NumericalParameters,
}

impl AslParameters {
    /// The paper's configuration with the given top condition.
    pub fn paper(top: TopBoundary) -> Self {
        Self {
            grid: GridParameters::default(),
            pcl_viscosity: 1e-3,
            mucus_viscosity: 0.1,
            density: 1010.0,
            maxwell: Some(MaxwellParameters::default()),
            interface_polymer_share: 0.5,
            mucus_convection: true,
            bottom: BottomBoundary::NoSlip,
            top,
            body_force: [0.0; 3],
            numerics: NumericalParameters::default(),
        }
    }

    /// Effective interface share (0 for a Newtonian mucus or a single layer).
    pub fn effective_share(&self) -> f64 {
        if self.maxwell.is_some() && self.grid.pcl_cells > 0 && self.grid.mucus_cells > 0 {
            self.interface_polymer_share
        } else {
            0.0
        }
    }

    fn validate(&self) -> Result<(), AslError> {
        let positive = |name: &'static str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(AslError::InvalidParameter {
                    name,
                    reason: format!("must be positive and finite, got {v}"),
                })
            }
        };
        positive("pcl_viscosity", self.pcl_viscosity)?;
        positive("mucus_viscosity", self.mucus_viscosity)?;
        positive("density", self.density)?;
        positive("cfl_limit", self.numerics.cfl_limit)?;
        positive("interface_tolerance", self.numerics.interface_tolerance)?;
        if !(0.0..1.0).contains(&self.interface_polymer_share) {
            return Err(AslError::InvalidParameter {
                name: "interface_polymer_share",
                reason: "must lie in [0, 1)".into(),
            });
        }
        if let TopBoundary::AirShear { period, .. } = self.top {
            positive("period", period)?;
        }
        Ok(())
    }
}

/// Velocity component selector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Component {
    /// x (depth), on x-faces.
    X,
    /// y, on y-faces.
    Y,
    /// z, on z-faces.
    Z,
}

/// A velocity value imposed on one face of the background grid before each step (the overset
/// coupling of Section 4.3, step 3: background nodes inside a cilium grid take the cilium
/// solution, and the background grid is then advanced from these values).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImposedVelocity {
    /// Which component (and so which face family).
    pub component: Component,
    /// Index `[i, j, k]` of the face in that component's array.
    pub index: [usize; 3],
    /// Velocity \[m/s\].
    pub value: f64,
}

impl ImposedVelocity {
    /// The six faces of cell `[i, j, k]` set to the velocity `v` \[m/s\] (periodic wrap in y, z).
    pub fn cell(grid: &CartesianGrid, [i, j, k]: [usize; 3], v: [f64; 3]) -> [Self; 6] {
        let (jp, kp) = ((j + 1) % grid.ny(), (k + 1) % grid.nz());
        let f = |component, index, value| Self {
            component,
            index,
            value,
        };
        [
            f(Component::X, [i, j, k], v[0]),
            f(Component::X, [i + 1, j, k], v[0]),
            f(Component::Y, [i, j, k], v[1]),
            f(Component::Y, [i, jp, k], v[1]),
            f(Component::Z, [i, j, k], v[2]),
            f(Component::Z, [i, j, kp], v[2]),
        ]
    }
}

/// State of the two-layer model on the background grid.
#[derive(Debug)]
pub struct AslModel {
    pub(crate) params: AslParameters,
    pub(crate) grid: CartesianGrid,
    /// $\vec v^n$ \[m/s\].
    pub(crate) velocity: VectorField,
    /// $\vec v^{n-1}$ \[m/s\].
    pub(crate) velocity_old: VectorField,
    /// Gauge velocity $\vec a^n = \vec v^n - \nabla\phi^n$ \[m/s\] (eq. 13).
    pub(crate) gauge: VectorField,
    /// $\vec a^{n-1}$ \[m/s\] (BDF2 only).
    pub(crate) gauge_old: VectorField,
    /// Length of the last step \[s\] (BDF2 step ratio).
    pub(crate) last_dt: f64,
    /// Gauge potential $\phi^n$ \[m²/s\].
    pub(crate) phi: Field<Center>,
    /// $\phi^{n-1}$.
    pub(crate) phi_old: Field<Center>,
    /// $\nabla_h^2\phi^n$ \[1/s\].
    pub(crate) lap_phi: Field<Center>,
    /// Pressure at the last half step \[Pa\].
    pub(crate) pressure: Field<Center>,
    /// Convective term of the previous step \[m/s²\].
    pub(crate) convection_old: VectorField,
    /// Whether a previous step exists (for the eq. 15 extrapolations).
    pub(crate) history: bool,
    pub(crate) stress: Option<ViscoelasticStress>,
    /// $\nabla_h\cdot\tau^n$ \[Pa/m\], kept from the previous step.
    pub(crate) polymer_force: VectorField,
    /// Whether `polymer_force` matches the current stress.
    pub(crate) polymer_force_valid: bool,
    /// Gauge boundary values of `a_y`, `a_z` at the bottom wall and at the lid, level n.
    pub(crate) bottom_gauge: [Vec<f64>; 2],
    pub(crate) lid_gauge: [Vec<f64>; 2],
    pub(crate) imposed: Vec<ImposedVelocity>,
    /// The constrained faces built from `imposed` ([`HoleTreatment::Constraint`]).
    pub(crate) holes: HoleConstraints,
    pub(crate) body_force_field: Option<VectorField>,
    pub(crate) viscosity: Vec<f64>,
    pub(crate) time: f64,
    pub(crate) iteration: u64,
}

/// Everything a step of [`AslModel`] reads and writes besides the parameters, the imposed
/// velocities and the body force: a snapshot to roll back to ([`AslModel::state`],
/// [`AslModel::restore`]), bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct AslState {
    time: f64,
    iteration: u64,
    history: bool,
    last_dt: f64,
    fields: [VectorField; 5],
    scalars: [Field<Center>; 4],
    walls: [[Vec<f64>; 2]; 2],
    stress: Option<(SymmetricTensorField, bool)>,
}

impl AslState {
    /// Simulated time of the snapshot \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }
}

impl AslModel {
    /// A snapshot of the state (see [`AslState`]).
    pub fn state(&self) -> AslState {
        AslState {
            time: self.time,
            iteration: self.iteration,
            history: self.history,
            last_dt: self.last_dt,
            fields: [
                self.velocity.clone(),
                self.velocity_old.clone(),
                self.gauge.clone(),
                self.gauge_old.clone(),
                self.convection_old.clone(),
            ],
            scalars: [
                self.phi.clone(),
                self.phi_old.clone(),
                self.lap_phi.clone(),
                self.pressure.clone(),
            ],
            walls: [self.bottom_gauge.clone(), self.lid_gauge.clone()],
            stress: self
                .stress
                .as_ref()
                .map(|s| (s.stress().clone(), s.reverse_sweeps())),
        }
    }

    /// Returns to a snapshot taken of this model (or of one with the same parameters). The
    /// polymer force is recomputed from the stress at the next step.
    ///
    /// # Errors
    /// [`AslError::InvalidParameter`] (name `state`) when the snapshot's arrays do not fit this
    /// grid or it has a stress where the model has none (or the reverse); the model is then
    /// unchanged.
    pub fn restore(&mut self, state: &AslState) -> Result<(), AslError> {
        let fits = state.fields[0].x.shape() == self.velocity.x.shape()
            && state.scalars[0].shape() == self.phi.shape()
            && state.walls[0][0].len() == self.bottom_gauge[0].len()
            && match (&state.stress, &self.stress) {
                (Some((t, _)), Some(s)) => t.shape() == s.stress().shape(),
                (None, None) => true,
                _ => false,
            };
        if !fits {
            return Err(AslError::InvalidParameter {
                name: "state",
                reason: "the snapshot was taken of a model with another grid or mucus".into(),
            });
        }
        self.time = state.time;
        self.iteration = state.iteration;
        self.history = state.history;
        self.last_dt = state.last_dt;
        let [v, vo, a, ao, c] = &state.fields;
        self.velocity.copy_from(v);
        self.velocity_old.copy_from(vo);
        self.gauge.copy_from(a);
        self.gauge_old.copy_from(ao);
        self.convection_old.copy_from(c);
        let [p, po, l, pr] = &state.scalars;
        self.phi.copy_from(p);
        self.phi_old.copy_from(po);
        self.lap_phi.copy_from(l);
        self.pressure.copy_from(pr);
        self.bottom_gauge.clone_from(&state.walls[0]);
        self.lid_gauge.clone_from(&state.walls[1]);
        if let (Some((t, reverse)), Some(s)) = (&state.stress, self.stress.as_mut()) {
            s.stress_mut().clone_from(t);
            s.set_reverse_sweeps(*reverse);
        }
        self.polymer_force_valid = false;
        Ok(())
    }

    /// Builds the model at rest at t = 0.
    pub fn new(params: AslParameters) -> Result<Self, AslError> {
        params.validate()?;
        let grid = CartesianGrid::new(&params.grid)?;
        let share = params.effective_share();
        let stress = match params.maxwell {
            Some(m) if grid.mucus_cells() > 0 => {
                let interface = (grid.pcl_cells() > 0).then(|| InterfaceClosure {
                    share,
                    resistance_pcl: grid.dx(grid.pcl_cells() - 1) / (2.0 * params.pcl_viscosity),
                    resistance_mucus: (1.0 - share) * grid.dx(grid.pcl_cells())
                        / (2.0 * params.mucus_viscosity),
                });
                Some(ViscoelasticStress::new(
                    &grid,
                    m,
                    params.numerics.limiter,
                    interface,
                )?)
            }
            _ => None,
        };
        let viscosity = (0..grid.nx())
            .map(|i| {
                if grid.is_mucus(i) {
                    params.mucus_viscosity
                } else {
                    params.pcl_viscosity
                }
            })
            .collect();
        let plane = grid.ny() * grid.nz();
        let mut model = Self {
            velocity: VectorField::zeros(&grid),
            velocity_old: VectorField::zeros(&grid),
            gauge: VectorField::zeros(&grid),
            gauge_old: VectorField::zeros(&grid),
            last_dt: 0.0,
            phi: Field::zeros(&grid),
            phi_old: Field::zeros(&grid),
            lap_phi: Field::zeros(&grid),
            pressure: Field::zeros(&grid),
            convection_old: VectorField::zeros(&grid),
            history: false,
            stress,
            polymer_force: VectorField::zeros(&grid),
            polymer_force_valid: false,
            bottom_gauge: [vec![0.0; plane], vec![0.0; plane]],
            lid_gauge: [vec![0.0; plane], vec![0.0; plane]],
            imposed: Vec::new(),
            holes: HoleConstraints::default(),
            body_force_field: None,
            viscosity,
            time: 0.0,
            iteration: 0,
            params,
            grid,
        };
        model.reset_boundary_gauge();
        Ok(model)
    }

    /// Parameters.
    pub fn parameters(&self) -> &AslParameters {
        &self.params
    }
    /// The background grid.
    pub fn grid(&self) -> &CartesianGrid {
        &self.grid
    }
    /// Simulated time \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Steps taken.
    pub fn iteration(&self) -> u64 {
        self.iteration
    }
    /// Velocity $\vec v^n$ \[m/s\] on the faces.
    pub fn velocity(&self) -> &VectorField {
        &self.velocity
    }
    /// Pressure \[Pa\] at cell centres, $p = -\rho\phi_t + \mu\nabla^2\phi$ at the last half step.
    pub fn pressure(&self) -> &Field<Center> {
        &self.pressure
    }
    /// Gauge potential $\phi$ \[m²/s\] (eq. 13).
    pub fn gauge_potential(&self) -> &Field<Center> {
        &self.phi
    }
    /// Viscoelastic extra stress of the mucus, if the mucus is a Maxwell fluid.
    pub fn stress(&self) -> Option<&ViscoelasticStress> {
        self.stress.as_ref()
    }
    /// Mutable access to the stress (initial conditions).
    pub fn stress_mut(&mut self) -> Option<&mut ViscoelasticStress> {
        self.polymer_force_valid = false;
        self.stress.as_mut()
    }
    /// Viscosity \[Pa s\] of each cell along x.
    pub fn viscosity_profile(&self) -> &[f64] {
        &self.viscosity
    }

    /// Sets the velocity (initial condition) and restarts the time history: the gauge potential
    /// is reset to zero and $\vec a = \vec v$. The field should be divergence-free; the first
    /// step projects it.
    pub fn set_velocity(&mut self, v: &VectorField) {
        self.velocity.copy_from(v);
        self.velocity_old.copy_from(v);
        self.gauge.copy_from(v);
        self.gauge_old.copy_from(v);
        for f in [&mut self.phi, &mut self.phi_old, &mut self.lap_phi] {
            f.fill(0.0);
        }
        self.reset_boundary_gauge();
        self.history = false;
    }

    /// Gauge boundary values for $\phi = 0$: the wall velocities themselves.
    fn reset_boundary_gauge(&mut self) {
        let lid = match self.params.top {
            TopBoundary::Lid { velocity } => velocity,
            TopBoundary::AirShear { .. } => [0.0; 2],
        };
        for (c, &l) in lid.iter().enumerate() {
            self.bottom_gauge[c].fill(0.0);
            self.lid_gauge[c].fill(l);
        }
    }

    /// Sets the clock (for initial conditions given at t != 0).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// Replaces the list of imposed face velocities \[m/s\] (the overset holes). With
    /// [`HoleTreatment::Constraint`] (the default) every following step ends with these values on
    /// the constrained faces (see [`crate::holes`]); with [`HoleTreatment::InitialValue`] they are
    /// written into the velocity at the start of every step.
    ///
    /// # Errors
    /// [`AslError::InvalidParameter`] (name `imposed_velocity`) for a face outside the grid, a
    /// face listed twice or a non-finite value; the previous list is then kept.
    pub fn set_imposed_velocities(
        &mut self,
        imposed: Vec<ImposedVelocity>,
    ) -> Result<(), AslError> {
        let holes = HoleConstraints::new(&self.grid, &imposed)?;
        self.holes = match self.params.numerics.hole_treatment {
            HoleTreatment::Constraint => holes,
            HoleTreatment::InitialValue => HoleConstraints::default(),
        };
        self.imposed = imposed;
        Ok(())
    }
    /// The constrained faces built from the imposed velocities.
    pub fn hole_constraints(&self) -> &HoleConstraints {
        &self.holes
    }
    /// The imposed face velocities.
    pub fn imposed_velocities(&self) -> &[ImposedVelocity] {
        &self.imposed
    }

    /// Sets a spatially varying body force density \[N/m³\] (added to the uniform one).
    pub fn set_body_force_field(&mut self, f: Option<VectorField>) {
        self.body_force_field = f;
    }

    /// Writes the imposed velocities into $\vec v^n$ and $\vec a^n = \vec v^n - \nabla\phi^n$
    /// ([`HoleTreatment::InitialValue`] only).
    pub(crate) fn apply_imposed(&mut self) -> Result<(), AslError> {
        if self.params.numerics.hole_treatment != HoleTreatment::InitialValue {
            return Ok(());
        }
        let g = &self.grid;
        let (nx, ny, nz) = (g.nx(), g.ny(), g.nz());
        for iv in &self.imposed {
            let [i, j, k] = iv.index;
            let ok = match iv.component {
                Component::X => i <= nx && j < ny && k < nz,
                _ => i < nx && j < ny && k < nz,
            };
            if !ok {
                return Err(AslError::InvalidParameter {
                    name: "imposed_velocity",
                    reason: format!(
                        "face {:?} of {:?} is outside the grid",
                        iv.index, iv.component
                    ),
                });
            }
            let phi = &self.phi;
            match iv.component {
                Component::X => {
                    let grad = if i == 0 || i == nx {
                        0.0
                    } else {
                        (phi.get(i, j, k) - phi.get(i - 1, j, k)) / g.dx_centres(i)
                    };
                    self.velocity.x.set(i, j, k, iv.value);
                    self.gauge.x.set(i, j, k, iv.value - grad);
                }
                Component::Y => {
                    let grad = (phi.get(i, j, k) - phi.get(i, (j + ny - 1) % ny, k)) / g.dy();
                    self.velocity.y.set(i, j, k, iv.value);
                    self.gauge.y.set(i, j, k, iv.value - grad);
                }
                Component::Z => {
                    let grad = (phi.get(i, j, k) - phi.get(i, j, (k + nz - 1) % nz)) / g.dz();
                    self.velocity.z.set(i, j, k, iv.value);
                    self.gauge.z.set(i, j, k, iv.value - grad);
                }
            }
        }
        Ok(())
    }
}
