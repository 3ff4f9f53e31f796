//! The fluid FMU of the cilia interface (`docs/interface.md`) for resistive-force theory
//! (`metachron_filament::rft`): local drag on every node of every cilium, with an optional
//! background shear flow, and no cilium-cilium interaction.
//!
//! Its outputs follow its inputs at once (direct feedthrough, declared in `ModelStructure`):
//! `F` at the positions and velocities received, and for the implicit interface the force at
//! rest `Frest = F + R v` and the resistance tensor `R`. With the parameter
//! `implicit_interface = false` it outputs `R = 0` and `Frest = F`, which turns the same wiring
//! into the paper's explicit splitting (Section 4.4).

use metachron_filament::{FluidLoads, ResistiveForceTheory, RftConfig, Vec3};
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use metachron_interface::{CiliaLayout, Field, Role, Slot, fields};
use serde::{Deserialize, Serialize};

/// Identity of one packaging (section `[fmu]` of `config.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Identity {
    /// `modelIdentifier` (and model name), e.g. `"Rft"` or `"RftRow8"`.
    pub model_identifier: String,
}

/// The cilia whose drag this FMU computes; fixes the variable table and the start values of
/// the position inputs (straight cilia standing on their bases).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Number of cilia.
    pub count: usize,
    /// Base spacing along y \[m\] (start values only).
    pub spacing: f64,
    /// Cilium length \[m\] (start values only).
    pub length: f64,
    /// Segments per cilium N_s (N_s + 1 nodes).
    pub segments: usize,
}

/// `resources/config.toml` of the RFT FMU (every key required, unknown keys are errors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Packaging identity.
    pub fmu: Identity,
    /// The cilia.
    pub geometry: Geometry,
    /// The drag law and background flow.
    pub rft: RftConfig,
}

const FIELDS: [Field; 5] = [
    fields::POSITION.with_role(Role::Input),
    fields::VELOCITY.with_role(Role::Input),
    fields::FORCE_AT_REST.with_role(Role::Output),
    fields::RESISTANCE.with_role(Role::Output),
    fields::FORCE,
];
const POSITION: usize = 0;
const VELOCITY: usize = 1;
const FREST: usize = 2;
const R: usize = 3;
const FORCE: usize = 4;

impl Config {
    fn layout(&self) -> CiliaLayout {
        CiliaLayout::new(self.geometry.count, self.geometry.segments + 1, &FIELDS)
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    /// The configuration as TOML text (its serde form has tagged enums, which the binary
    /// state format cannot hold).
    config: String,
    time: f64,
    implicit: bool,
    positions: Vec<Vec<Vec3>>,
    velocities: Vec<Vec<Vec3>>,
}

/// The RFT fluid FMU.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct RftFmu {
    config: Config,
    rft: ResistiveForceTheory,
    layout: CiliaLayout,
    time: f64,
    implicit: bool,
    positions: Vec<Vec<Vec3>>,
    velocities: Vec<Vec<Vec3>>,
    loads: Vec<FluidLoads>,
    flux_y: f64,
    /// Inputs changed since the outputs were computed.
    stale: bool,
}

impl TryFrom<Saved> for RftFmu {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let config: Config = toml::from_str(&s.config).map_err(|e| e.to_string())?;
        let rft = ResistiveForceTheory::new(config.rft.clone()).map_err(|e| e.to_string())?;
        let nodes = config.geometry.segments + 1;
        Ok(Self {
            layout: config.layout(),
            loads: vec![FluidLoads::zeros(nodes); config.geometry.count],
            config,
            rft,
            time: s.time,
            implicit: s.implicit,
            positions: s.positions,
            velocities: s.velocities,
            flux_y: 0.0,
            stale: true,
        })
    }
}

impl From<RftFmu> for Saved {
    fn from(m: RftFmu) -> Self {
        Self {
            config: toml::to_string(&m.config).unwrap_or_default(),
            time: m.time,
            implicit: m.implicit,
            positions: m.positions,
            velocities: m.velocities,
        }
    }
}

/// Straight cilium `i` standing on its base: the start value of its positions.
fn straight(g: &Geometry, i: usize, node: usize) -> Vec3 {
    [
        node as f64 * g.length / g.segments as f64,
        i as f64 * g.spacing,
        0.0,
    ]
}

impl FmuModel for RftFmu {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("config.toml")
    }

    fn info(c: &Config) -> ModelInfo {
        ModelInfo {
            model_name: c.fmu.model_identifier.clone(),
            model_identifier: c.fmu.model_identifier.clone(),
            description: format!(
                "Resistive-force-theory drag on {} cilia ({} nodes each), optional background \
                 shear; fluid side of the metachron cilia interface",
                c.geometry.count,
                c.geometry.segments + 1
            ),
            start_time: 0.0,
            stop_time: 0.1,
            step_size: 1e-4,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let layout = c.layout();
        let nodes = c.geometry.segments + 1;
        let mut variables = layout.variables(
            |slot| match slot.field {
                POSITION => straight(&c.geometry, slot.cilium, slot.index / 3)[slot.index % 3],
                _ => 0.0,
            },
            // The force on a node depends on its velocity and on the positions of its
            // neighbours (the local tangent).
            |slot| {
                let node = slot.index / if slot.field == R { 9 } else { 3 };
                let mut deps = Vec::new();
                for j in node.saturating_sub(1)..(node + 2).min(nodes) {
                    for a in 0..3 {
                        deps.push(layout.name(Slot {
                            cilium: slot.cilium,
                            field: POSITION,
                            index: 3 * j + a,
                        }));
                    }
                }
                for a in 0..3 {
                    deps.push(layout.name(Slot {
                        cilium: slot.cilium,
                        field: VELOCITY,
                        index: 3 * node + a,
                    }));
                }
                deps
            },
        );
        variables.push(Variable::boolean_parameter(
            "implicit_interface",
            "Output the resistance R and Frest = F + R v (true), or R = 0 and Frest = F for the \
             explicit splitting of the paper (false)",
            true,
        ));
        let all_inputs: Vec<String> = variables
            .iter()
            .filter(|v| v.causality == metachron_fmi::Causality::Input)
            .map(|v| v.name.clone())
            .collect();
        variables.push(
            Variable::real_output(
                "flux_y",
                "Volume flux along +y that the cilia forces produce above a no-slip wall \
                 (Blake's Stokeslet image flux, a diagnostic)",
                Some("m3/s"),
            )
            .depends_on(all_inputs),
        );
        variables
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        let rft = ResistiveForceTheory::new(c.rft.clone()).map_err(|e| ModelError::Config {
            file: "config.toml".into(),
            message: e.to_string(),
        })?;
        let g = &c.geometry;
        let nodes = g.segments + 1;
        Ok(Self {
            layout: c.layout(),
            rft,
            time: 0.0,
            implicit: true,
            positions: (0..g.count)
                .map(|i| (0..nodes).map(|j| straight(g, i, j)).collect())
                .collect(),
            velocities: vec![vec![[0.0; 3]; nodes]; g.count],
            loads: vec![FluidLoads::zeros(nodes); g.count],
            flux_y: 0.0,
            stale: true,
            config: c.clone(),
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>, _: Option<f64>) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.stale = true;
        Ok(())
    }

    fn prepare_outputs(&mut self) -> Result<(), ModelError> {
        if !self.stale {
            return Ok(());
        }
        self.flux_y = 0.0;
        for (i, loads) in self.loads.iter_mut().enumerate() {
            self.rft
                .evaluate(self.time, &self.positions[i], &self.velocities[i], loads)
                .map_err(|e| ModelError::Solver {
                    time: self.time,
                    message: format!("RFT on cilium {}: {e}", i + 1),
                })?;
            if !self.implicit {
                loads.force_at_rest.clone_from(&loads.force);
                for r in &mut loads.resistance {
                    *r = [[0.0; 3]; 3];
                }
            }
            self.flux_y += self.rft.flux_y(&self.positions[i], &loads.force);
        }
        self.stale = false;
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        self.time += h;
        self.stale = true;
        Ok(StepResult::Completed)
    }

    fn get_real(&self, vr: u32) -> f64 {
        let Some(Slot {
            cilium: i,
            field,
            index,
        }) = self.layout.locate(vr)
        else {
            return if vr as usize == self.layout.len() + 1 {
                self.flux_y
            } else {
                f64::NAN
            };
        };
        let (node, a) = (index / 3, index % 3);
        match field {
            POSITION => self.positions[i][node][a],
            VELOCITY => self.velocities[i][node][a],
            FREST => self.loads[i].force_at_rest[node][a],
            R => self.loads[i].resistance[index / 9][index / 3 % 3][index % 3],
            FORCE => self.loads[i].force[node][a],
            _ => f64::NAN,
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if let Some(Slot {
            cilium: i,
            field,
            index,
        }) = self.layout.locate(vr)
        {
            match field {
                POSITION => self.positions[i][index / 3][index % 3] = value,
                VELOCITY => self.velocities[i][index / 3][index % 3] = value,
                _ => {}
            }
            self.stale = true;
        }
        Ok(())
    }

    fn get_boolean(&self, _: u32) -> bool {
        self.implicit
    }

    fn set_boolean(&mut self, _: u32, value: bool) -> Result<(), ModelError> {
        self.implicit = value;
        self.stale = true;
        Ok(())
    }
}

metachron_fmi::export_fmu!(RftFmu);
