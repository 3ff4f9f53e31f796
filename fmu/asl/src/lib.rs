//! The fluid FMU of the cilia interface (`docs/interface.md`) in the airway's periciliary
//! liquid, resolved around every cilium by the overset method of the paper (Sections 3.3,
//! 4.3): a body-fitted grid on each cilium, the Cartesian background of the liquid layer on
//! a periodic patch of the epithelium, coupled both ways
//! ([`metachron_overset::QuasiSteadyOverset`], `docs/overset.md`).
//!
//! **What it solves.** The Stokes flow of the cilia's node positions and velocities at each
//! instant (quasi-steady: the Womersley number of a beating cilium in the PCL is about
//! 5e-3). The liquid is one Newtonian layer of the PCL's viscosity (no mucus layer yet: the
//! viscoelastic mucus needs the unsteady coupling, which this FMU does not have). Its
//! outputs follow its inputs at once (direct feedthrough): `F` is the membrane traction
//! lumped on the nodes as `docs/interface.md` defines it; `R` is a local resistance estimate
//! for the implicit interface (below) and `Frest = F + R v`. With `implicit_interface = false`
//! it outputs `R = 0` and `Frest = F`.
//!
//! **Where `R` comes from.** The overset solve gives `F` for the velocities received, not
//! its derivative. `R` is the drag of the node when its whole cilium translates, from the
//! regularized Stokeslets with the wall images on the same cilium (`metachron_stokeslet`,
//! `resistance = "cilium-translation"`, no periodic images: a local estimate). The implicit
//! interface only needs `R` close to the true local resistance to be stable; the coupled
//! answer is the overset `F`, whatever `R` is.
//!
//! **State.** The configuration, the time, the inputs, the outputs when they are current, and
//! the warm start of the next Schwarz iteration (the hole values of the last solve): a
//! restored state gives the same outputs, and the same outputs after the next inputs, bit for
//! bit. The solvers themselves hold nothing else between solves and are built again.
//!
//! **Snapshots.** With the parameter `snapshot_folder` set (empty: none), every
//! `snapshot_every`-th communication step writes the flow at the step's start, for ParaView
//! (legacy VTK, binary): the background `asl_NNNNNN.vtk` (cell-centred velocity, pressure;
//! `metachron_asl::output::write_vtk`) and each cilium grid `cilium<i>_NNNNNN.vtk`
//! ([`metachron_overset::write_cilium_vtk`]), `NNNNNN` the step number from 0, so ParaView
//! opens each as a time series; and `flow_NNNNNN.png`, the background flow in the beat plane
//! of the first cilium (the cell plane through its base, normal to z) with the centrelines
//! of the cilia based in that plane. A snapshot right after a restored state solves the flow of
//! the current inputs again for the fields (its outputs are not changed: the fields agree
//! with them to the Schwarz tolerance). A folder that cannot be made or written is an error
//! naming it.
//!
//! **Declared dependencies.** As for the Stokeslet FMU, `ModelStructure` lists for each node's
//! outputs that node's `r` and `v`, and for the scalar outputs all inputs.

use metachron_asl::{
    AslParameters, GridParameters, ImposedVelocity, Simulation, TimeScheme, TopBoundary,
};
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use metachron_interface::{FluidInterface, FluidOutputs, Geometry, Identity};
use metachron_overset::{
    CentrelineInput, CiliumGridParameters, Interpolation, OverlapRule, OversetSettings,
    OversetSolution, QuasiSteadyOverset, write_cilium_vtk,
};
use metachron_stokeslet::{
    CiliumLoads, ResistanceEstimate, Solver, StokesletConfig, StokesletFluid,
};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `resources/config.toml` of the ASL FMU (unknown keys are errors; SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Packaging identity, e.g. `"Asl"`.
    pub fmu: Identity,
    /// The cilia.
    pub geometry: Geometry,
    /// The liquid layer and its background grid.
    pub liquid: Liquid,
    /// The body-fitted grid of every cilium.
    pub cilium_grid: CiliumGridConfig,
    /// The coupling of the grids and the resistance estimate.
    pub overset: OversetConfig,
}

/// The liquid layer on the epithelium (section `[liquid]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Liquid {
    /// Dynamic viscosity \[Pa s\]; the PCL's is `1e-3` (paper Section 3.1.5).
    pub viscosity: f64,
    /// Depth of the layer from the no-slip epithelium to its flat top \[m\].
    pub depth: f64,
    /// Background cells `[n_x, n_y, n_z]`: across the depth, along y, along z (the paper's
    /// spacing is 0.25 um in all three, Section 5).
    pub cells: [usize; 3],
    /// The periodic patch `[L_y, L_z]` \[m\]; the cilia's bases must lie in
    /// `[0, L_y) x [0, L_z)`.
    pub patch: [f64; 2],
    /// The top of the layer: `{ air_shear = { amplitude = [A_y, A_z], period = T } }` (a
    /// traction `A sin(2 pi t / T)` \[Pa\]; zero amplitude is a stress-free surface) or
    /// `{ lid = { velocity = [v_y, v_z] } }` (a no-slip lid \[m/s\]).
    pub top: TopBoundary,
}

/// The cilium grids (section `[cilium_grid]`); the outer radius and the hole radius follow
/// from the background spacing by [`OverlapRule`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CiliumGridConfig {
    /// Cells `[n_r, n_theta, n_s]` (the paper: `[16, 18, 448]`, Section 5).
    pub cells: [usize; 3],
    /// Cilium radius \[m\] (paper Table 1: `112.5e-9`).
    pub radius: f64,
    /// Arc length of the base collar \[m\] (the sections turn from the wall plane into the
    /// normal sections over it; `CiliumGridParameters::base_collar`).
    pub base_collar: f64,
    /// Shorten radial lines that would cross the wall (`CiliumGridParameters::clip_at_wall`).
    pub clip_at_wall: bool,
    /// Background -> cilium-grid interpolation: `"trilinear"` (the paper's eq. 16) or
    /// `"tricubic"`.
    pub interpolation: Interpolation,
}

/// The Schwarz iteration and the resistance estimate (section `[overset]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OversetConfig {
    /// The iteration stops when no hole value changes by more than this fraction of the
    /// largest node speed (or of the largest hole value of the first sweep, where the cilia
    /// rest).
    pub schwarz_tolerance: f64,
    /// Largest number of Schwarz iterations (more is a solver error naming the residual).
    pub max_schwarz_iterations: usize,
    /// Relative GMRES tolerance of the cilium-grid Stokes solves.
    pub stokes_tolerance: f64,
    /// Regularization length over radius of the Stokeslet resistance estimate `R` (the
    /// slender-body rule is `sqrt(e) = 1.6487...`, `docs/stokeslet.md`).
    pub resistance_regularization_ratio: f64,
}

impl Config {
    fn background(&self) -> AslParameters {
        let l = &self.liquid;
        let mut p = AslParameters::paper(l.top);
        p.grid = GridParameters {
            pcl_thickness: l.depth,
            mucus_thickness: 0.0,
            pcl_cells: l.cells[0],
            mucus_cells: 0,
            ny: l.cells[1],
            nz: l.cells[2],
            length_y: l.patch[0],
            length_z: l.patch[1],
        };
        p.pcl_viscosity = l.viscosity;
        p.maxwell = None;
        // A steady solve is one very long BDF2 step (QuasiSteadyOverset); no CFL limit.
        p.numerics.time_scheme = TimeScheme::Bdf2;
        p.numerics.cfl_limit = 1e12;
        p
    }

    fn solver(&self) -> Result<QuasiSteadyOverset, ModelError> {
        let bad = |message: String| ModelError::Config {
            file: "config.toml".into(),
            message,
        };
        let background =
            Simulation::new(self.background()).map_err(|e| bad(format!("[liquid]: {e}")))?;
        let c = &self.cilium_grid;
        let rule = OverlapRule::new(background.model().grid(), c.radius, c.interpolation);
        let mut params = CiliumGridParameters::sized(c.cells, c.radius, rule.outer_radius);
        params.base_collar = c.base_collar;
        params.clip_at_wall = c.clip_at_wall;
        let settings = OversetSettings {
            interpolation: c.interpolation,
            schwarz_tolerance: self.overset.schwarz_tolerance,
            max_schwarz_iterations: self.overset.max_schwarz_iterations,
            stokes_tolerance: self.overset.stokes_tolerance,
            ..OversetSettings::default()
        };
        QuasiSteadyOverset::new(background, params, rule.hole_radius, settings)
            .map_err(|e| bad(format!("[cilium_grid]: {e}")))
    }

    fn resistance(&self) -> Result<StokesletFluid, ModelError> {
        StokesletFluid::new(StokesletConfig {
            viscosity: self.liquid.viscosity,
            radius: self.cilium_grid.radius,
            regularization_ratio: self.overset.resistance_regularization_ratio,
            resistance: ResistanceEstimate::CiliumTranslation,
            periodic: None,
            solver: Solver::Cholesky,
        })
        .map_err(|e| ModelError::Config {
            file: "config.toml".into(),
            message: format!("[overset] resistance estimate: {e}"),
        })
    }

    /// The top traction changes with time (air shear of non-zero amplitude).
    fn time_dependent(&self) -> bool {
        matches!(self.liquid.top, TopBoundary::AirShear { amplitude, .. } if amplitude != [0.0, 0.0])
    }
}

/// What an FMU state holds.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    /// The configuration as TOML text (its serde form has tagged enums).
    config: String,
    time: f64,
    interface: FluidInterface,
    /// The interface outputs, when they are current with the inputs.
    outputs: Option<FluidOutputs>,
    diagnostics: [f64; 3],
    /// The warm start of the next solve.
    warm: Vec<ImposedVelocity>,
    snapshots: Snapshots,
}

/// The snapshot parameters and the steps taken (module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Snapshots {
    /// `snapshot_folder`; empty: no snapshots.
    folder: String,
    /// `snapshot_every` (at least 1).
    every: i32,
    /// Communication steps completed since the start.
    steps: u64,
}

impl Default for Snapshots {
    fn default() -> Self {
        Self {
            folder: String::new(),
            every: 10,
            steps: 0,
        }
    }
}

/// The solvers, built from the configuration when first needed (they are not part of the
/// state: a clone or a restored state builds them again).
#[derive(Debug)]
struct Solvers {
    overset: QuasiSteadyOverset,
    resistance: StokesletFluid,
}

/// The ASL fluid FMU (module documentation).
#[derive(Debug, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct AslFmu {
    config: Config,
    time: f64,
    /// Inputs, outputs, `implicit_interface`, and whether the outputs are current.
    interface: FluidInterface,
    /// Warm start of the next solve.
    warm: Vec<ImposedVelocity>,
    /// Power into the liquid \[W\], mean `v_y` of the top cell layer \[m/s\], Schwarz
    /// iterations, of the last solve.
    diagnostics: [f64; 3],
    solvers: Option<Solvers>,
    /// Whether the solvers hold the flow of the current inputs (false after a clone or a
    /// restored state, which build the solvers again).
    fields_current: bool,
    loads: Vec<CiliumLoads>,
    snapshots: Snapshots,
}

impl Clone for AslFmu {
    fn clone(&self) -> Self {
        Self {
            config: self.config.clone(),
            time: self.time,
            interface: self.interface.clone(),
            warm: self.warm.clone(),
            diagnostics: self.diagnostics,
            solvers: None,
            fields_current: false,
            loads: self.loads.clone(),
            snapshots: self.snapshots.clone(),
        }
    }
}

impl AslFmu {
    fn new(config: Config, time: f64, interface: FluidInterface) -> Self {
        let g = &config.geometry;
        Self {
            loads: vec![CiliumLoads::zeros(g.nodes()); g.count],
            time,
            interface,
            warm: Vec::new(),
            diagnostics: [0.0; 3],
            solvers: None,
            fields_current: false,
            config,
            snapshots: Snapshots::default(),
        }
    }

    /// Value reference of the first diagnostic output (after `implicit_interface` and
    /// `flux_y`).
    fn first_diagnostic(&self) -> u32 {
        self.interface.layout().len() as u32 + 2
    }

    /// Every base on the wall, inside the patch and at rest (the clamp of
    /// `docs/interface.md`), or an error naming the variable.
    fn check_bases(&self) -> Result<(), ModelError> {
        let [ly, lz] = self.config.liquid.patch;
        let a = self.config.cilium_grid.radius;
        let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        for (i, (nodes, velocities)) in self
            .interface
            .positions()
            .iter()
            .zip(self.interface.velocities())
            .enumerate()
        {
            let speed = velocities.iter().map(norm).fold(0.0, f64::max);
            let v = velocities[0];
            if norm(&v) > 1e-6 * speed {
                return Err(ModelError::InvalidValue {
                    variable: format!("cilium[{}].v[1,:]", i + 1),
                    value: format!("({:e}, {:e}, {:e}) m/s", v[0], v[1], v[2]),
                    expected: "zero: the base is clamped in the epithelium (docs/interface.md); \
                               at most 1e-6 of the cilium's largest node speed"
                        .into(),
                });
            }
            let b = nodes[0];
            let inside =
                b[0].abs() <= 1e-3 * a && (0.0..ly).contains(&b[1]) && (0.0..lz).contains(&b[2]);
            if !inside {
                return Err(ModelError::InvalidValue {
                    variable: format!("cilium[{}].r[1,:]", i + 1),
                    value: format!("({:e}, {:e}, {:e}) m", b[0], b[1], b[2]),
                    expected: format!(
                        "a base on the wall (x = 0) inside the fluid's periodic patch \
                         [0, {ly:e}) x [0, {lz:e}) m (config.toml [liquid] patch)"
                    ),
                });
            }
            // A node farther from its base than the cilium is long, or out of the layer, is
            // no cilium shape: refused before any grid is built from it.
            let (reach, depth) = (1.5 * self.config.geometry.length, self.config.liquid.depth);
            for (j, x) in nodes.iter().enumerate() {
                let from_base = norm(&std::array::from_fn(|a| x[a] - b[a]));
                if !(from_base <= reach && x[0] < depth) {
                    return Err(ModelError::InvalidValue {
                        variable: format!("cilium[{}].r[{},:]", i + 1, j + 1),
                        value: format!("({:e}, {:e}, {:e}) m", x[0], x[1], x[2]),
                        expected: format!(
                            "a node of the cilium: within 1.5 cilium lengths ({reach:e} m) of \
                             its base and below the top of the liquid (x < {depth:e} m)"
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}

impl AslFmu {
    /// Builds the solvers if they are not built.
    fn build_solvers(&mut self) -> Result<(), ModelError> {
        if self.solvers.is_none() {
            self.solvers = Some(Solvers {
                overset: self.config.solver()?,
                resistance: self.config.resistance()?,
            });
        }
        Ok(())
    }

    /// The overset flow of the current inputs from the warm start `warm`, building the
    /// solvers where needed.
    fn solve(&mut self, warm: Vec<ImposedVelocity>) -> Result<OversetSolution, ModelError> {
        self.build_solvers()?;
        let time = self.time;
        let overset = &mut self.solvers.as_mut().expect("built above").overset;
        let inputs: Vec<CentrelineInput<'_>> = self
            .interface
            .positions()
            .iter()
            .zip(self.interface.velocities())
            .map(|(r, v)| CentrelineInput {
                positions: r,
                velocities: v,
                normals: None,
                reference_normal: [0.0, 0.0, 1.0],
            })
            .collect();
        overset.set_warm_start(warm);
        overset
            .solve(&inputs, time)
            .map_err(|e| ModelError::Solver {
                time,
                message: format!("ASL overset fluid: {e}"),
            })
    }

    /// Writes the snapshot of the flow of the current inputs (module documentation).
    fn write_snapshot(&mut self) -> Result<(), ModelError> {
        let name = self.snapshots.folder.clone();
        let folder = PathBuf::from(&name);
        let failed = |path: &std::path::Path, e: &dyn std::fmt::Display| ModelError::InvalidValue {
            variable: "snapshot_folder".into(),
            value: name.clone(),
            expected: format!(
                "a folder where snapshots can be written: {}: {e}",
                path.display()
            ),
        };
        std::fs::create_dir_all(&folder).map_err(|e| failed(&folder, &e))?;
        self.prepare_outputs()?;
        if !self.fields_current {
            // The solvers were built again (clone, restored state): solve for the fields
            // from a copy of the warm start, leaving the outputs and the warm start as they are.
            self.solve(self.warm.clone())?;
            self.fields_current = true;
        }
        let step = self.snapshots.steps;
        let overset = &self.solvers.as_ref().expect("solved above").overset;
        let path = folder.join(format!("asl_{step:06}.vtk"));
        metachron_asl::output::write_vtk(overset.background().model(), &path)
            .map_err(|e| failed(&path, &e))?;
        for (grid, flow) in overset.cilium_flows() {
            let path = folder.join(format!("cilium{}_{step:06}.vtk", grid.cilium() + 1));
            write_cilium_vtk(grid, flow, &path).map_err(|e| failed(&path, &e))?;
        }
        let path = folder.join(format!("flow_{step:06}.png"));
        self.plot_beat_plane(&path).map_err(|e| failed(&path, &e))
    }

    /// The background flow in the beat plane of the first cilium (the plane of cells through
    /// its base, normal to z), with the centrelines of the cilia based in it.
    fn plot_beat_plane(&self, path: &std::path::Path) -> Result<(), metachron_plot::PlotError> {
        let model = self
            .solvers
            .as_ref()
            .expect("solved before")
            .overset
            .background()
            .model();
        let g = model.grid();
        let positions = self.interface.positions();
        let z = positions[0][0][2];
        let k = ((z / g.dz()) as usize).min(g.nz() - 1);
        let field = metachron_plot::PlaneField {
            horizontal: (0..=g.ny()).map(|j| j as f64 * g.dy()).collect(),
            vertical: (0..=g.nx()).map(|i| g.x_face(i)).collect(),
            velocity: (0..g.nx())
                .flat_map(|i| (0..g.ny()).map(move |j| (i, j)))
                .map(|(i, j)| {
                    let v = metachron_asl::operators::centre_velocity(model.velocity(), i, j, k);
                    [v[1], v[0]]
                })
                .collect(),
        };
        let in_plane: Vec<Vec<(f64, f64)>> = positions
            .iter()
            .filter(|r| ((r[0][2] / g.dz()) as usize).min(g.nz() - 1) == k)
            .map(|r| r.iter().map(|p| (p[1], p[0])).collect())
            .collect();
        metachron_plot::plot_flow_plane(
            &field,
            &in_plane,
            &format!(
                "{}: flow in the beat plane z = {:.2} um, t = {:.4} s",
                self.config.fmu.model_identifier,
                (k as f64 + 0.5) * g.dz() * 1e6,
                self.time
            ),
            path,
        )
    }
}

impl TryFrom<Saved> for AslFmu {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let config: Config = toml::from_str(&s.config).map_err(|e| e.to_string())?;
        let mut m = Self::new(config, s.time, s.interface);
        m.warm = s.warm;
        m.diagnostics = s.diagnostics;
        m.snapshots = s.snapshots;
        if let Some(outputs) = s.outputs {
            m.interface.restore_outputs(outputs);
        }
        Ok(m)
    }
}

impl From<AslFmu> for Saved {
    fn from(m: AslFmu) -> Self {
        Self {
            config: toml::to_string(&m.config).unwrap_or_default(),
            time: m.time,
            outputs: m.interface.outputs(),
            diagnostics: m.diagnostics,
            interface: m.interface,
            warm: m.warm,
            snapshots: m.snapshots,
        }
    }
}

impl FmuModel for AslFmu {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        let config: Config = resources.require_toml("config.toml")?;
        // Build the solvers once here, so that a bad value is reported at instantiation.
        config.solver()?;
        config.resistance()?;
        Ok(config)
    }

    fn info(c: &Config) -> ModelInfo {
        let l = &c.liquid;
        ModelInfo {
            model_name: c.fmu.model_identifier.clone(),
            model_identifier: c.fmu.model_identifier.clone(),
            description: format!(
                "Periciliary liquid ({} um deep, {} x {} um periodic patch, background {} x {} \
                 x {}) resolved around {} cilia ({} nodes each) on body-fitted grids of {} x {} \
                 x {} cells by the overset method, quasi-steady; fluid side of the metachron \
                 cilia interface",
                l.depth * 1e6,
                l.patch[0] * 1e6,
                l.patch[1] * 1e6,
                l.cells[0],
                l.cells[1],
                l.cells[2],
                c.geometry.count,
                c.geometry.nodes(),
                c.cilium_grid.cells[0],
                c.cilium_grid.cells[1],
                c.cilium_grid.cells[2],
            ),
            start_time: 0.0,
            stop_time: 3e-3,
            step_size: 1e-3,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let start = FluidInterface::new(&c.geometry);
        let mut variables = start.variables(
            |slot| start.own_node_inputs(slot),
            "Volume flux along +y through a plane y = const of the liquid layer (the volume \
             integral of v_y over the background divided by the patch length L_y)",
        );
        let inputs: Vec<String> = variables
            .iter()
            .filter(|v| v.causality == metachron_fmi::Causality::Input)
            .map(|v| v.name.clone())
            .collect();
        for (name, description, unit) in [
            (
                "power",
                "Power the cilia put into the liquid (membrane traction times membrane velocity, \
                 summed over the cilia)",
                Some("W"),
            ),
            (
                "surface_velocity_y",
                "Mean v_y of the top cell layer of the background",
                Some("m/s"),
            ),
            (
                "schwarz_iterations",
                "Schwarz iterations of the last solve (a count)",
                None,
            ),
        ] {
            variables
                .push(Variable::real_output(name, description, unit).depends_on(inputs.clone()));
        }
        let defaults = Snapshots::default();
        variables.push(Variable::string_parameter(
            "snapshot_folder",
            "Folder for ParaView snapshots of the background and cilium-grid flow (legacy VTK), \
             made if missing; empty: no snapshots",
            defaults.folder,
        ));
        variables.push(
            Variable::integer_parameter(
                "snapshot_every",
                "Write a snapshot every this many communication steps (at least 1), from step 0",
                defaults.every,
            )
            .min(1.0),
        );
        variables
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        Ok(Self::new(c.clone(), 0.0, FluidInterface::new(&c.geometry)))
    }

    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>, _: Option<f64>) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.interface.mark_stale();
        Ok(())
    }

    fn prepare_outputs(&mut self) -> Result<(), ModelError> {
        if !self.interface.is_stale() {
            return Ok(());
        }
        self.check_bases()?;
        self.build_solvers()?;
        let warm = std::mem::take(&mut self.warm);
        let solved = self.solve(warm);
        // On failure the solver keeps the warm start it was given.
        let solvers = self.solvers.as_mut().expect("built above");
        self.warm = solvers.overset.warm_start().to_vec();
        let solution = solved?;
        self.fields_current = true;
        let time = self.time;
        let positions = self.interface.positions();
        let velocities = self.interface.velocities();
        solvers
            .resistance
            .evaluate(positions, velocities, &mut self.loads)
            .map_err(|e| ModelError::Solver {
                time,
                message: format!("ASL fluid, resistance estimate: {e}"),
            })?;
        let model = solvers.overset.background().model();
        let g = model.grid();
        let top = model.velocity().y.plane(g.nx() - 1);
        let surface = top.iter().sum::<f64>() / top.len() as f64;
        self.diagnostics = [
            solution.power.iter().sum(),
            surface,
            solution.schwarz_iterations as f64,
        ];
        let flux_y = solvers.overset.flux_y();
        let velocities = velocities.to_vec();
        for (i, (forces, loads)) in solution.node_forces.iter().zip(&self.loads).enumerate() {
            let force: Vec<[f64; 3]> = forces.iter().map(|f| [f[0], f[1], f[2]]).collect();
            let at_rest: Vec<[f64; 3]> = force
                .iter()
                .zip(&loads.resistance)
                .zip(&velocities[i])
                .map(|((f, r), v)| {
                    std::array::from_fn(|a| f[a] + (0..3).map(|b| r[a][b] * v[b]).sum::<f64>())
                })
                .collect();
            self.interface
                .publish(i, &force, &at_rest, &loads.resistance);
        }
        self.interface.publish_flux_y(flux_y);
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        let every = self.snapshots.every.max(1) as u64;
        if !self.snapshots.folder.is_empty() && self.snapshots.steps.is_multiple_of(every) {
            self.write_snapshot()?;
        }
        self.snapshots.steps += 1;
        self.time += h;
        if self.config.time_dependent() {
            self.interface.mark_stale();
        }
        Ok(StepResult::Completed)
    }

    fn get_real(&self, vr: u32) -> f64 {
        match vr.checked_sub(self.first_diagnostic()) {
            Some(d @ 0..3) => self.diagnostics[d as usize],
            _ => self.interface.get_real(vr),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.interface.set_real(vr, value);
        Ok(())
    }

    fn get_boolean(&self, _: u32) -> bool {
        self.interface.implicit()
    }

    fn get_integer(&self, _: u32) -> i32 {
        self.snapshots.every
    }

    fn set_integer(&mut self, _: u32, value: i32) -> Result<(), ModelError> {
        if value < 1 {
            return Err(ModelError::InvalidValue {
                variable: "snapshot_every".into(),
                value: value.to_string(),
                expected: "a number of communication steps, at least 1".into(),
            });
        }
        self.snapshots.every = value;
        Ok(())
    }

    fn get_string(&self, _: u32) -> String {
        self.snapshots.folder.clone()
    }

    fn set_string(&mut self, _: u32, value: &str) -> Result<(), ModelError> {
        value.clone_into(&mut self.snapshots.folder);
        Ok(())
    }

    fn set_boolean(&mut self, _: u32, value: bool) -> Result<(), ModelError> {
        self.interface.set_implicit(value);
        Ok(())
    }
}

metachron_fmi::export_fmu!(AslFmu);
