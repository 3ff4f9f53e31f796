//! The fluid FMU of the cilia interface (`docs/interface.md`) in which cilia interact:
//! regularized Stokeslets above the no-slip epithelium (`metachron_stokeslet`), one dense
//! mobility solve over every node of every cilium per evaluation.
//!
//! It has the variables of `Rft.fmu` (same names, units, causalities and packaging sizes), so
//! it replaces it in a scenario by changing the fluid's `path` line
//! (`examples/scenarios/row8-stokeslet.toml`). Its outputs follow its inputs at once (direct
//! feedthrough): `F` at the positions and velocities received, `R` a local resistance (by default the
//! node's drag when its whole cilium translates; `resistance` in the resource file,
//! `metachron_stokeslet::ResistanceEstimate`) and `Frest = F + R v`. With `implicit_interface = false` it outputs `R = 0` and `Frest = F`.
//!
//! **Declared dependencies.** Every output depends on every input (the solve couples all
//! nodes), but `ModelStructure` lists for each node's outputs only that node's `r` and `v`,
//! and for `flux_y` all inputs: the full lists would be 1008 inputs for each of 2520 outputs
//! of the row (some 12 MB of XML), and `metachron_fmi` cannot yet write an output without a
//! `dependencies` attribute (FMI 2.0's "depends on all inputs"). For a master the feedthrough
//! between the instances, which decides the coupling order, is the same.

use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use metachron_interface::{FluidInterface, Geometry, Identity};
use metachron_stokeslet::{CiliumLoads, StokesletConfig, StokesletFluid};
use serde::{Deserialize, Serialize};

/// `resources/config.toml` of the Stokeslet FMU (unknown keys are errors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Packaging identity, e.g. `"Stokeslet"` or `"StokesletRow8"`.
    pub fmu: Identity,
    /// The cilia.
    pub geometry: Geometry,
    /// The liquid and the regularization.
    pub stokeslet: StokesletConfig,
}

/// What an FMU state holds: the inputs; the outputs are recomputed from them.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    config: Config,
    time: f64,
    interface: FluidInterface,
}

/// The Stokeslet fluid FMU.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct StokesletFmu {
    config: Config,
    fluid: StokesletFluid,
    time: f64,
    /// Inputs, outputs, `implicit_interface`, and whether the outputs are current.
    interface: FluidInterface,
    /// The loads on every cilium, as the mobility solve returns them.
    loads: Vec<CiliumLoads>,
}

impl StokesletFmu {
    fn new(config: Config, time: f64, interface: FluidInterface) -> Result<Self, ModelError> {
        let fluid =
            StokesletFluid::new(config.stokeslet.clone()).map_err(|e| ModelError::Config {
                file: "config.toml".into(),
                message: e.to_string(),
            })?;
        let g = &config.geometry;
        Ok(Self {
            loads: vec![CiliumLoads::zeros(g.nodes()); g.count],
            fluid,
            time,
            interface,
            config,
        })
    }
}

impl TryFrom<Saved> for StokesletFmu {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        Self::new(s.config, s.time, s.interface).map_err(|e| e.to_string())
    }
}

impl From<StokesletFmu> for Saved {
    fn from(m: StokesletFmu) -> Self {
        Self {
            config: m.config,
            time: m.time,
            interface: m.interface,
        }
    }
}

impl FmuModel for StokesletFmu {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("config.toml")
    }

    fn info(c: &Config) -> ModelInfo {
        ModelInfo {
            model_name: c.fmu.model_identifier.clone(),
            model_identifier: c.fmu.model_identifier.clone(),
            description: format!(
                "Regularized Stokeslets above the no-slip wall (Ainley et al. 2008) on {} \
                 interacting cilia ({} nodes each); fluid side of the metachron cilia interface",
                c.geometry.count,
                c.geometry.nodes()
            ),
            start_time: 0.0,
            stop_time: 0.1,
            step_size: 1e-4,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let start = FluidInterface::new(&c.geometry);
        start.variables(
            // Declared: the node's own position and velocity (crate docs: every output
            // depends on every input).
            |slot| start.own_node_inputs(slot),
            "Volume flux along +y that the cilia forces drive through a plane y = const \
             above the no-slip wall (h g_y / (pi mu) per Stokeslet)",
        )
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        Self::new(c.clone(), 0.0, FluidInterface::new(&c.geometry))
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
        let positions = self.interface.positions();
        self.fluid
            .evaluate(positions, self.interface.velocities(), &mut self.loads)
            .map_err(|e| ModelError::Solver {
                time: self.time,
                message: format!("Stokeslet fluid: {e}"),
            })?;
        let flux_y = self.fluid.flux_y(positions, &self.loads);
        for (i, loads) in self.loads.iter().enumerate() {
            self.interface
                .publish(i, &loads.force, &loads.force_at_rest, &loads.resistance);
        }
        self.interface.publish_flux_y(flux_y);
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        self.time += h;
        self.interface.mark_stale();
        Ok(StepResult::Completed)
    }

    fn get_real(&self, vr: u32) -> f64 {
        self.interface.get_real(vr)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.interface.set_real(vr, value);
        Ok(())
    }

    fn get_boolean(&self, _: u32) -> bool {
        self.interface.implicit()
    }

    fn set_boolean(&mut self, _: u32, value: bool) -> Result<(), ModelError> {
        self.interface.set_implicit(value);
        Ok(())
    }
}

metachron_fmi::export_fmu!(StokesletFmu);
