//! The structural FMU of the cilia interface (`docs/interface.md`) for the reduced elastic
//! filament of `metachron-filament`: a row of cilia, each a clamped elastic filament driven by
//! a travelling active moment (the analogue of the paper's eq. 12).
//!
//! Inputs are the fluid's `Frest` and `R` of every node, treated implicitly inside the step
//! (`F = Frest - R v`); with `R = 0` and `Frest = F` the coupling is the paper's explicit
//! splitting (Section 4.4). Cilia are stepped in parallel with rayon.
//!
//! Each cilium starts at rest, straight along the wall normal, unless its parameter
//! `cilium[i].theta0` \[rad\] is set: it then starts as a circular arc bent towards +y whose
//! tangent turns by `theta0` from the clamp to the tip (segment angles `theta0 (k + 1/2) / N_s`
//! at the segment midpoints). Tests release such a bend to measure the relaxation time.
//!
//! The boolean parameter `phase_adaptation` (default false) turns on the phase adaptation of
//! the paper's Section 5 for the filament: after every step each cilium shifts the phase φ of
//! its active moment by the rule `phase_rule` (`"gradient"`, the default: a gradient flow on
//! the work of its active moment over the last beat cycle, at most `phase_rate` rad/s fast,
//! default 0.1 ω; `"paper"`: the paper's update; `"load"`: the beat phase advances at
//! `ω (1 − λ (P − P₀(ψ))/P̄₀)` with `phase_rate = λ ω`, P its active power and P₀ the power
//! of the same cilium alone in the resistive-force fluid, computed by the FMU at its first
//! step), `metachron_interface::phase`, `docs/phase.md`.

use metachron_filament::rft::PAPER_PCL_VISCOSITY;
use metachron_filament::{
    ActiveMoment, DragCoefficients, Filament, FilamentConfig, FilamentError, FilamentParams,
    FilamentState, IntegrationParameters, NodeLoads, ResistiveForceTheory, RftConfig,
};
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use metachron_interface::phase::{
    LOAD_RULE, LoadAdaptation, PhaseAdaptation, PhaseRule, PowerProfile, WorkHarmonics,
};
use metachron_interface::{
    CiliaLayout, Field, Identity, Role, Row, Shape, Slot, StructureInterface, fields,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// `resources/config.toml` of the filament FMU (every key required, unknown keys are errors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Packaging identity, e.g. `"Filament"` or `"FilamentRow8"`.
    pub fmu: Identity,
    /// The row of cilia: count (fixes the variable table), base spacing \[m\], phase lag \[rad\].
    pub row: Row,
    /// Filament geometry and material.
    pub filament: FilamentParams,
    /// The active moment.
    pub active: ActiveMoment,
    /// Newton and blow-up settings.
    pub integration: IntegrationParameters,
}

impl Config {
    fn filament_config(&self) -> FilamentConfig {
        FilamentConfig {
            filament: self.filament.clone(),
            active: self.active.clone(),
            integration: self.integration.clone(),
        }
    }

    fn layout(&self) -> CiliaLayout {
        CiliaLayout::new(self.row.count, self.filament.segments + 1, &FIELDS)
    }

    /// The start values of bases, phases, `Frest` and `R`.
    fn interface(&self) -> StructureInterface {
        StructureInterface::new(&self.row, self.filament.segments + 1)
    }

    /// The start values of the phase adaptation parameters: off, the gradient rule, at most a
    /// tenth of the beat's angular frequency.
    fn adaptation(&self) -> Adaptation {
        Adaptation {
            on: false,
            rule: Rule::Work(PhaseRule::Gradient),
            rate: 0.1 * self.active.angular_frequency(),
        }
    }

    /// The reference liquid of the load rule: resistive-force theory with Lighthill's
    /// coefficients at the PCL viscosity, the filament's radius, its length as the wavelength
    /// (the `Rft.fmu` packagings).
    fn reference_liquid(&self) -> RftConfig {
        RftConfig {
            viscosity: PAPER_PCL_VISCOSITY,
            radius: self.filament.radius,
            coefficients: DragCoefficients::Lighthill {
                wavelength: self.filament.length,
            },
            shear_rate: 0.0,
        }
    }
}

/// The phase rule: one on the work of the active moment, or the load rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Rule {
    /// `"gradient"` or `"paper"`.
    Work(PhaseRule),
    /// `"load"`.
    Load,
}

impl Rule {
    fn from_name(name: &str) -> Result<Self, String> {
        if name == LOAD_RULE {
            return Ok(Self::Load);
        }
        PhaseRule::from_name(name).map(Self::Work).map_err(|_| {
            let [a, b] = PhaseRule::NAMES;
            format!(
                "unknown phase rule `{name}`; expected one of {:?}",
                [a, b, LOAD_RULE]
            )
        })
    }

    fn name(&self) -> &'static str {
        match self {
            Self::Work(r) => r.name(),
            Self::Load => LOAD_RULE,
        }
    }
}

/// Steps per cycle of the load rule's isolated reference beat: those of the first step,
/// within these bounds.
const REFERENCE_STEPS: (usize, usize) = (16, 1000);

/// The phase adaptation parameters `phase_adaptation`, `phase_rule`, `phase_rate` (after the
/// per-cilium variables, in that order).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Adaptation {
    on: bool,
    rule: Rule,
    /// Bound on |dφ/dt| of the gradient rule \[rad/s\].
    rate: f64,
}

/// Position of `phase_rate` after the per-cilium variables.
const PHASE_RATE: usize = 2;

/// Initial bend of a cilium \[rad\] (structure-only parameter, see the crate docs).
const INITIAL_BEND: Field = Field {
    name: "theta0",
    shape: Shape::Scalar,
    unit: Some("rad"),
    description: "Initial bend at rest (tip tangent angle of a circular arc, 0 = straight)",
    role: Role::Parameter,
};

/// The per-cilium variables, in value-reference order.
const FIELDS: [Field; 9] = [
    fields::BASE,
    fields::PHASE_OFFSET,
    INITIAL_BEND,
    fields::FORCE_AT_REST,
    fields::RESISTANCE,
    fields::POSITION,
    fields::VELOCITY,
    fields::PHASE,
    fields::POWER,
];
const THETA0: usize = 2;
const POSITION: usize = 5;
const VELOCITY: usize = 6;
const PHASE: usize = 7;
const POWER: usize = 8;

/// What the FMU state holds (the filament discretisation and the layout are rebuilt from the
/// configuration).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    /// The configuration as TOML text (its serde form has tagged enums, which the binary
    /// state format cannot hold).
    config: String,
    start_time: f64,
    interface: StructureInterface,
    bends: Vec<f64>,
    states: Vec<FilamentState>,
    adapt: Adaptation,
    adaptations: Vec<PhaseAdaptation>,
    load: Option<LoadAdaptation>,
}

/// The filament FMU.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct FilamentFmu {
    config: Config,
    filament: Filament,
    layout: CiliaLayout,
    start_time: f64,
    /// Bases, phases, `Frest`, `R`, and whether the states must be built again.
    interface: StructureInterface,
    /// Initial bend `theta0` of each cilium \[rad\].
    bends: Vec<f64>,
    states: Vec<FilamentState>,
    /// Copy of the states before a step, restored if any cilium fails.
    backup: Vec<FilamentState>,
    /// Phase adaptation: on or off, rule and rate.
    adapt: Adaptation,
    /// Each cilium's phase adaptation and the work of its recent past (empty when off or
    /// under the load rule).
    adaptations: Vec<PhaseAdaptation>,
    /// The load rule, the same for every cilium (built at the first step).
    load: Option<LoadAdaptation>,
}

impl TryFrom<Saved> for FilamentFmu {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let config: Config = toml::from_str(&s.config).map_err(|e| e.to_string())?;
        let filament = Filament::new(config.filament_config()).map_err(|e| e.to_string())?;
        Ok(Self {
            layout: config.layout(),
            config,
            filament,
            start_time: s.start_time,
            interface: s.interface,
            bends: s.bends,
            backup: s.states.clone(),
            states: s.states,
            adapt: s.adapt,
            adaptations: s.adaptations,
            load: s.load,
        })
    }
}

impl From<FilamentFmu> for Saved {
    fn from(m: FilamentFmu) -> Self {
        Self {
            config: toml::to_string(&m.config).unwrap_or_default(),
            start_time: m.start_time,
            interface: m.interface,
            bends: m.bends,
            states: m.states,
            adapt: m.adapt,
            adaptations: m.adaptations,
            load: m.load,
        }
    }
}

/// Maps a filament error to the FMI status a master acts on: a step that did not converge or
/// blew up is rejected (`fmi2Discard`, retry smaller), anything else is an error.
fn model_error(cilium: usize, e: FilamentError) -> ModelError {
    match e {
        FilamentError::NewtonDidNotConverge { time, .. }
        | FilamentError::SingularJacobian { time, .. }
        | FilamentError::BlowUp { time, .. } => ModelError::StepRejected {
            time,
            reason: format!("cilium {}: {e}", cilium + 1),
        },
        FilamentError::NonFiniteInput { time, .. } | FilamentError::InvalidStep { time, .. } => {
            ModelError::Solver {
                time,
                message: format!("cilium {}: {e}", cilium + 1),
            }
        }
        other => ModelError::Fatal(format!("cilium {}: {other}", cilium + 1)),
    }
}

impl FilamentFmu {
    fn rebuild_states(&mut self) -> Result<(), ModelError> {
        let segments = self.filament.segments();
        let (bases, phis) = (self.interface.bases(), self.interface.phis());
        for (i, state) in self.states.iter_mut().enumerate() {
            let angles = (0..segments)
                .map(|k| self.bends[i] * (k as f64 + 0.5) / segments as f64)
                .collect();
            *state = FilamentState::from_angles(
                &self.filament,
                bases[i],
                phis[i],
                self.start_time,
                angles,
            )
            .map_err(|e| ModelError::InvalidValue {
                variable: format!("cilium[{}].base / phi / theta0", i + 1),
                value: format!("{:?}, {}, {}", bases[i], phis[i], self.bends[i]),
                expected: e.to_string(),
            })?;
        }
        self.adaptations = match self.adapt.rule {
            Rule::Work(rule) if self.adapt.on => {
                let c = &self.config;
                let adaptation =
                    PhaseAdaptation::new(rule, self.adapt.rate, 1.0 / c.active.frequency).map_err(
                        |expected| ModelError::InvalidValue {
                            variable: "phase_rate".into(),
                            value: self.adapt.rate.to_string(),
                            expected,
                        },
                    )?;
                vec![adaptation; self.states.len()]
            }
            _ => Vec::new(),
        };
        self.load = None;
        self.interface.mark_built();
        Ok(())
    }

    /// The load rule from the isolated cilium's power at the steps per cycle of `h`, acting
    /// one beat period after the start (the start from rest is no neighbour's load).
    fn build_load_rule(&self, h: f64) -> Result<LoadAdaptation, ModelError> {
        let c = &self.config;
        let (lo, hi) = REFERENCE_STEPS;
        let steps = (1.0 / (c.active.frequency * h))
            .round()
            .clamp(lo as f64, hi as f64) as usize;
        let fluid = ResistiveForceTheory::new(c.reference_liquid())
            .map_err(|e| ModelError::Fatal(format!("load rule reference liquid: {e}")))?;
        let alone =
            self.filament
                .isolated_power(&fluid, steps)
                .map_err(|e| ModelError::Solver {
                    time: self.start_time,
                    message: format!("phase_rule \"load\": the isolated cilium: {e}"),
                })?;
        let reference =
            PowerProfile::from_samples(&alone.samples).map_err(|e| ModelError::Solver {
                time: self.start_time,
                message: format!("phase_rule \"load\": the isolated cilium's power: {e}"),
            })?;
        LoadAdaptation::new(
            self.adapt.rate,
            reference,
            self.start_time + 1.0 / c.active.frequency,
        )
        .map_err(|expected| ModelError::InvalidValue {
            variable: "phase_rate".into(),
            value: self.adapt.rate.to_string(),
            expected,
        })
    }
}

impl FmuModel for FilamentFmu {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("config.toml")
    }

    fn info(c: &Config) -> ModelInfo {
        ModelInfo {
            model_name: c.fmu.model_identifier.clone(),
            model_identifier: c.fmu.model_identifier.clone(),
            description: format!(
                "Row of {} elastic cilia ({} nodes each), clamped at the epithelium and driven \
                 by a travelling active moment; structural side of the metachron cilia interface",
                c.row.count,
                c.filament.segments + 1
            ),
            start_time: 0.0,
            stop_time: 5.0 / c.active.frequency,
            step_size: 1.0 / (200.0 * c.active.frequency),
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let (layout, start) = (c.layout(), c.interface());
        let mut variables = layout.variables(
            |slot| start.get(&layout, slot).unwrap_or(0.0),
            |_| Vec::new(),
        );
        let adapt = c.adaptation();
        variables.push(Variable::boolean_parameter(
            "phase_adaptation",
            "Adapt each cilium's phase after every step to reduce the work of its active moment \
             (paper Section 5, true), or keep the phases fixed (false)",
            adapt.on,
        ));
        variables.push(Variable::string_parameter(
            "phase_rule",
            "Phase adaptation rule: \"gradient\" (rate-limited gradient flow on the work of the \
             last beat cycle), \"paper\" (the paper's update, fixed point at phi = 0) or \
             \"load\" (the beat speeds up when the active power falls below the isolated \
             cilium's)",
            adapt.rule.name(),
        ));
        variables.push(
            Variable::real_parameter(
                "phase_rate",
                "Rate of the phase rule: the bound on |d phi/dt| of \"gradient\", lambda omega \
                 of \"load\"",
                Some("rad/s"),
                adapt.rate,
            )
            .min(0.0),
        );
        variables
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        let filament = Filament::new(c.filament_config()).map_err(|e| ModelError::Config {
            file: "config.toml".into(),
            message: e.to_string(),
        })?;
        let interface = c.interface();
        let states = (0..c.row.count)
            .map(|i| {
                FilamentState::new(&filament, interface.bases()[i], interface.phis()[i], 0.0)
                    .map_err(|e| model_error(i, e))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            layout: c.layout(),
            config: c.clone(),
            start_time: 0.0,
            backup: states.clone(),
            states,
            filament,
            interface,
            bends: vec![0.0; c.row.count],
            adapt: c.adaptation(),
            adaptations: Vec::new(),
            load: None,
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>, _: Option<f64>) {
        self.start_time = start_time;
        self.interface.mark_stale();
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.rebuild_states()
    }

    fn prepare_outputs(&mut self) -> Result<(), ModelError> {
        if self.interface.is_stale() {
            self.rebuild_states()?;
        }
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        if self.adapt.on && self.adapt.rule == Rule::Load && self.load.is_none() {
            self.load = Some(self.build_load_rule(h)?);
        }
        self.backup.clone_from(&self.states);
        let adaptations_before = self.adaptations.clone();
        let filament = &self.filament;
        let adaptations = &mut self.adaptations;
        let load = &self.load;
        let result = self
            .states
            .par_iter_mut()
            .zip(
                self.interface
                    .force_at_rest()
                    .par_iter()
                    .zip(self.interface.resistance().par_iter()),
            )
            .zip(self.backup.par_iter())
            .enumerate()
            .map(|(i, ((state, (force, resistance)), before))| {
                let loads = NodeLoads {
                    force,
                    resistance: Some(resistance),
                };
                filament
                    .step(state, h, &loads)
                    .map_err(|e| model_error(i, e))?;
                // the work of the step as a function of the phase, for the phase rule
                filament
                    .active_work_harmonics(before, state)
                    .map(|(alpha, beta)| WorkHarmonics { alpha, beta })
                    .map_err(|e| model_error(i, e))
            })
            .collect::<Result<Vec<_>, _>>()
            .and_then(|works| {
                for (i, (a, w)) in adaptations.iter_mut().zip(&works).enumerate() {
                    let state = &mut self.states[i];
                    let next = a.update(state.phase_offset(), w, h);
                    state
                        .set_phase_offset(next)
                        .map_err(|e| model_error(i, e))?;
                }
                if let Some(rule) = load {
                    for (i, state) in self.states.iter_mut().enumerate() {
                        let psi = state.beat_phase(filament);
                        let (power, time) = (state.active_power(), state.time());
                        let next = rule.update(state.phase_offset(), psi, power, time, h);
                        state
                            .set_phase_offset(next)
                            .map_err(|e| model_error(i, e))?;
                    }
                }
                Ok(())
            });
        if result.is_err() {
            std::mem::swap(&mut self.states, &mut self.backup);
            self.adaptations = adaptations_before;
        }
        result.map(|()| StepResult::Completed)
    }

    fn get_real(&self, vr: u32) -> f64 {
        let Some(slot) = self.layout.locate(vr) else {
            return if vr as usize == self.layout.len() + PHASE_RATE {
                self.adapt.rate
            } else {
                f64::NAN
            };
        };
        let Slot {
            cilium: i, index, ..
        } = slot;
        let state = &self.states[i];
        match slot.field {
            THETA0 => self.bends[i],
            POSITION => state.positions()[index / 3][index % 3],
            VELOCITY => state.velocities()[index / 3][index % 3],
            PHASE => state.beat_phase(&self.filament),
            POWER => state.active_power(),
            _ => self.interface.get(&self.layout, slot).unwrap_or(f64::NAN),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        let Some(slot) = self.layout.locate(vr) else {
            if vr as usize == self.layout.len() + PHASE_RATE {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(ModelError::InvalidValue {
                        variable: "phase_rate".into(),
                        value: value.to_string(),
                        expected: "a finite rate >= 0 rad/s".into(),
                    });
                }
                self.adapt.rate = value;
                self.interface.mark_stale();
            }
            return Ok(());
        };
        if slot.field == THETA0 {
            self.bends[slot.cilium] = value;
            self.interface.mark_stale();
        } else {
            self.interface.set(&self.layout, slot, value);
        }
        Ok(())
    }

    fn get_boolean(&self, _: u32) -> bool {
        self.adapt.on
    }

    fn set_boolean(&mut self, _: u32, value: bool) -> Result<(), ModelError> {
        self.adapt.on = value;
        self.interface.mark_stale();
        Ok(())
    }

    fn get_string(&self, _: u32) -> String {
        self.adapt.rule.name().to_owned()
    }

    fn set_string(&mut self, _: u32, value: &str) -> Result<(), ModelError> {
        self.adapt.rule = Rule::from_name(value).map_err(|expected| ModelError::InvalidValue {
            variable: "phase_rule".into(),
            value: value.to_owned(),
            expected,
        })?;
        self.interface.mark_stale();
        Ok(())
    }
}

metachron_fmi::export_fmu!(FilamentFmu);
