//! The structural FMU of the cilia interface (`docs/interface.md`) for the 9+2 axoneme of
//! `metachron-axoneme`: microtubule beams, nexin links, spokes, membrane and sheath, driven by
//! the dynein forces of eq. 12 (paper Sections 2, 3.2, 3.4, 5).
//!
//! It has the variables of the `Filament` FMU (less its `theta0`), so it replaces that FMU in a
//! scenario by changing one line. The n_B + 1 centreline stations (the average of the eleven
//! microtubule nodes, the paper's `F`) are the interface nodes: with n_B = 20 there are 21, as
//! `Rft.fmu` expects. Inputs `Frest` and `R` act on the membrane nodes of each station, with the
//! resistance implicit inside the step (`F = Frest - R v`). Each cilium is integrated by BDF2,
//! one step per communication step, with Newton's method keeping a Jacobian within a step only
//! (none is kept between steps, so that a restored FMU state continues bit for bit); cilia are
//! stepped in parallel with rayon. The output `power` is the dynein power: the motors' work
//! over the last step divided by the step (`Axoneme::dynein_step_work`).
//!
//! Each cilium starts at rest in the static equilibrium of its dynein forces at the start time
//! (no impulsive onset of the motors). The boolean parameter `phase_adaptation` (default false)
//! turns on the work-minimising phase adaptation of Section 5 after every step, by the rule
//! `phase_rule` (`"gradient"`, the default: a gradient flow on the work of the last beat cycle
//! at most `phase_rate` rad/s fast, default 0.1 ω; `"paper"`: the paper's update), see
//! `metachron_interface::phase` and `docs/phase.md`.

use metachron_axoneme::{
    Axoneme, AxonemeConfig, AxonemeError, AxonemeState, Bdf2, Bdf2History, CentrelineLoad,
    DyneinForcing, NewtonParameters,
};
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use metachron_interface::phase::{PhaseAdaptation, PhaseRule, WorkHarmonics};
use metachron_interface::{CiliaLayout, Identity, Mat3, Row, Slot, StructureInterface, fields};
use nalgebra::{Matrix3, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Integration settings (numerical).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Integration {
    /// Load increments of the initial static equilibrium.
    pub initial_load_steps: usize,
    /// Newton tolerances of the BDF2 steps and of the initial equilibrium.
    pub newton: NewtonParameters,
}

/// Start values of the inputs: what the FMU sees when it runs alone (section `[inputs]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputDefaults {
    /// Isotropic drag per unit length ζ (N·s/m²) giving the start values of `R`: ζ Δs on the
    /// diagonal of every station (half at the tip, none at the clamped base). Without any
    /// drag the fitted beat has no static path to follow at some phases and the steps are
    /// rejected; a fluid FMU overwrites `R` every step.
    pub drag_per_length: f64,
}

impl InputDefaults {
    /// Start values of `R[j, a, b]` for `nodes` stations over the length `length` (m).
    fn resistances(&self, nodes: usize, length: f64) -> Vec<Mat3> {
        CentrelineLoad::isotropic_drag(self.drag_per_length, length, nodes)
            .iter()
            .map(|l| std::array::from_fn(|a| std::array::from_fn(|b| l.resistance[(a, b)])))
            .collect()
    }
}

/// `resources/config.toml` of the axoneme FMU (unknown keys are errors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Packaging identity, e.g. `"Axoneme"`.
    pub fmu: Identity,
    /// The row of cilia.
    pub row: Row,
    /// The axoneme (fields left out take the paper's values, `AxonemeConfig::paper`).
    pub axoneme: AxonemeConfig,
    /// Dynein forcing, eq. 12 (the same for every cilium, shifted by its phase).
    pub dynein: DyneinForcing,
    /// Start values of the inputs.
    pub inputs: InputDefaults,
    /// Newton settings.
    pub integration: Integration,
}

impl Config {
    fn layout(&self) -> CiliaLayout {
        CiliaLayout::new(
            self.row.count,
            self.axoneme.elements_per_microtubule + 1,
            &FIELDS,
        )
    }

    /// The start values of bases, phases, `Frest` and `R`.
    fn interface(&self) -> StructureInterface {
        let nodes = self.axoneme.elements_per_microtubule + 1;
        StructureInterface::new(&self.row, nodes)
            .with_resistance(&self.inputs.resistances(nodes, self.axoneme.geometry.length))
    }

    fn beat_frequency(&self) -> f64 {
        self.dynein.angular_frequency / (2.0 * std::f64::consts::PI)
    }

    /// Start value of `phase_rate` (rad/s): a tenth of the beat's angular frequency.
    fn default_phase_rate(&self) -> f64 {
        0.1 * self.dynein.angular_frequency
    }
}

/// The phase adaptation settings (FMU parameters `phase_adaptation`, `phase_rule`,
/// `phase_rate`, after the per-cilium variables in that order).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Adaptation {
    on: bool,
    rule: PhaseRule,
    /// Bound on |dφ/dt| of the gradient rule (rad/s).
    rate: f64,
}

impl Adaptation {
    /// Each cilium's adaptation with no past, its window one beat period.
    fn start(&self, c: &Config) -> Result<PhaseAdaptation, ModelError> {
        PhaseAdaptation::new(self.rule, self.rate, 1.0 / c.beat_frequency()).map_err(|e| {
            ModelError::InvalidValue {
                variable: "phase_rate".into(),
                value: self.rate.to_string(),
                expected: e,
            }
        })
    }
}

/// The per-cilium variables, in value-reference order.
const FIELDS: [metachron_interface::Field; 8] = [
    fields::BASE,
    fields::PHASE_OFFSET,
    fields::FORCE_AT_REST,
    fields::RESISTANCE,
    fields::POSITION,
    fields::VELOCITY,
    fields::PHASE,
    fields::POWER,
];
const POSITION: usize = 4;
const VELOCITY: usize = 5;
const PHASE: usize = 6;
const POWER: usize = 7;
/// Position of `phase_rate` after the per-cilium variables (`phase_adaptation`, `phase_rule`,
/// `phase_rate`).
const PHASE_RATE: usize = 2;

/// One cilium: its axoneme, integrator and the outputs of the last communication point.
#[derive(Debug)]
struct Cilium {
    axoneme: Axoneme,
    bdf2: Bdf2,
    /// Centreline positions (m, relative to the base) and velocities (m/s).
    r: Vec<Vector3<f64>>,
    v: Vec<Vector3<f64>>,
    /// Mean dynein power over the last step (W): `Axoneme::dynein_step_work` divided by the
    /// step.
    power: f64,
    /// The phase adaptation and the work of its recent past (used when adaptation is on).
    adaptation: Option<PhaseAdaptation>,
}

impl Cilium {
    fn new(c: &Config, phi: f64) -> Result<Self, AxonemeError> {
        let mut axoneme = Axoneme::new(&c.axoneme)?;
        axoneme.set_dynein(&c.dynein)?;
        axoneme.set_phase(phi)?;
        // no Jacobian kept across steps (the default): a step depends on the state and history
        // only
        let bdf2 = Bdf2::new(c.integration.newton)?;
        let mut cilium = Cilium {
            axoneme,
            bdf2,
            r: Vec::new(),
            v: Vec::new(),
            power: 0.0,
            adaptation: None,
        };
        cilium.refresh_outputs();
        Ok(cilium)
    }

    fn refresh_outputs(&mut self) {
        self.r = self.axoneme.centreline();
        self.v = self.axoneme.centreline_velocity();
    }

    fn step(&mut self, time: f64, h: f64, loads: &[CentrelineLoad]) -> Result<(), AxonemeError> {
        self.axoneme.set_centreline_loads(loads)?;
        let before = self.axoneme.dynein_slidings();
        self.axoneme.step(&mut self.bdf2, time, h)?;
        self.power = self.axoneme.dynein_step_work(&before, time, h)? / h;
        if let Some(adaptation) = &mut self.adaptation {
            let (alpha, beta) = self.axoneme.phase_work_harmonics(&before, time, h)?;
            let phi = self.axoneme.phase();
            let next = adaptation.update(phi, &WorkHarmonics { alpha, beta }, h);
            self.axoneme.set_phase(next)?;
        }
        self.refresh_outputs();
        Ok(())
    }
}

/// What the FMU state holds (the axonemes are rebuilt from the configuration, then their
/// dynamic state and BDF2 history are restored exactly).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    /// The configuration as TOML text.
    config: String,
    start_time: f64,
    time: f64,
    interface: StructureInterface,
    adapt: Adaptation,
    states: Vec<AxonemeState>,
    histories: Vec<Option<Bdf2History>>,
    powers: Vec<f64>,
    adaptations: Vec<Option<PhaseAdaptation>>,
}

/// The axoneme FMU.
#[derive(Debug, Serialize, Deserialize)]
#[serde(try_from = "Saved", into = "Saved")]
pub struct AxonemeFmu {
    config: Config,
    layout: CiliaLayout,
    start_time: f64,
    /// Time of the current communication point (s).
    time: f64,
    /// Bases, phases, `Frest`, `R`, and whether the cilia must be initialised again.
    interface: StructureInterface,
    /// Section 5 phase adaptation: on or off, rule and rate.
    adapt: Adaptation,
    cilia: Vec<Cilium>,
}

impl Clone for AxonemeFmu {
    fn clone(&self) -> Self {
        Saved::from(self)
            .try_into()
            .expect("a saved state restores")
    }
}

impl From<&AxonemeFmu> for Saved {
    fn from(m: &AxonemeFmu) -> Self {
        Saved {
            config: toml::to_string(&m.config).unwrap_or_default(),
            start_time: m.start_time,
            time: m.time,
            interface: m.interface.clone(),
            adapt: m.adapt,
            states: m.cilia.iter().map(|c| c.axoneme.state()).collect(),
            histories: m.cilia.iter().map(|c| c.bdf2.history().cloned()).collect(),
            powers: m.cilia.iter().map(|c| c.power).collect(),
            adaptations: m.cilia.iter().map(|c| c.adaptation.clone()).collect(),
        }
    }
}

impl From<AxonemeFmu> for Saved {
    fn from(m: AxonemeFmu) -> Self {
        Saved::from(&m)
    }
}

impl TryFrom<Saved> for AxonemeFmu {
    type Error = String;
    fn try_from(s: Saved) -> Result<Self, String> {
        let config: Config = toml::from_str(&s.config).map_err(|e| e.to_string())?;
        let saved: Vec<_> = s
            .states
            .iter()
            .zip(s.histories)
            .zip(&s.powers)
            .zip(s.interface.phis())
            .zip(s.adaptations)
            .collect();
        // the axonemes are rebuilt in parallel
        let cilia = saved
            .into_par_iter()
            .map(|((((state, history), power), phi), adaptation)| {
                let mut c = Cilium::new(&config, *phi).map_err(|e| e.to_string())?;
                c.axoneme.set_state(state).map_err(|e| e.to_string())?;
                c.bdf2.set_history(history);
                c.power = *power;
                c.adaptation = adaptation;
                c.refresh_outputs();
                Ok(c)
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(AxonemeFmu {
            layout: config.layout(),
            config,
            start_time: s.start_time,
            time: s.time,
            interface: s.interface,
            adapt: s.adapt,
            cilia,
        })
    }
}

/// Maps an axoneme error to the FMI status a master acts on: a step that did not converge is
/// rejected (`fmi2Discard`, retry smaller), anything else is an error.
fn model_error(cilium: usize, time: f64, e: AxonemeError) -> ModelError {
    match e {
        AxonemeError::NewtonDiverged { .. }
        | AxonemeError::SingularTangent { .. }
        | AxonemeError::NonFinite { .. } => ModelError::StepRejected {
            time,
            reason: format!("cilium {}: {e}", cilium + 1),
        },
        other => ModelError::Solver {
            time,
            message: format!("cilium {}: {other}", cilium + 1),
        },
    }
}

impl AxonemeFmu {
    /// (Re)build every cilium at its phase and bring it to the static equilibrium of its
    /// dynein forces at the start time.
    fn initialise_cilia(&mut self) -> Result<(), ModelError> {
        let c = &self.config;
        let t0 = self.start_time;
        let adaptation = if self.adapt.on {
            Some(self.adapt.start(c)?)
        } else {
            None
        };
        let cilia: Result<Vec<Cilium>, ModelError> = self
            .interface
            .phis()
            .par_iter()
            .enumerate()
            .map(|(i, phi)| {
                let mut cilium = Cilium::new(c, *phi).map_err(|e| model_error(i, t0, e))?;
                cilium
                    .axoneme
                    .solve_static(t0, c.integration.initial_load_steps, &c.integration.newton)
                    .map_err(|e| model_error(i, t0, e))?;
                cilium.refresh_outputs();
                cilium.adaptation.clone_from(&adaptation);
                Ok(cilium)
            })
            .collect();
        self.cilia = cilia?;
        self.time = t0;
        self.interface.mark_built();
        Ok(())
    }
}

impl FmuModel for AxonemeFmu {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("config.toml")
    }

    fn info(c: &Config) -> ModelInfo {
        let f = c.beat_frequency();
        ModelInfo {
            model_name: c.fmu.model_identifier.clone(),
            model_identifier: c.fmu.model_identifier.clone(),
            description: format!(
                "Row of {} 9+2 axonemes ({} centreline nodes each: 11 microtubule beams, nexin \
                 links, spokes, membrane) clamped at the epithelium and driven by dynein forces; \
                 structural side of the metachron cilia interface",
                c.row.count,
                c.axoneme.elements_per_microtubule + 1
            ),
            start_time: 0.0,
            // a short default experiment (4 communication steps of 1/200 beat) keeps the
            // stand-alone check fast; a scenario sets its own times
            stop_time: 4.0 / (200.0 * f),
            step_size: 1.0 / (200.0 * f),
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let (layout, start) = (c.layout(), c.interface());
        let mut variables = layout.variables(
            |slot| start.get(&layout, slot).unwrap_or(0.0),
            |_| Vec::new(),
        );
        variables.push(Variable::boolean_parameter(
            "phase_adaptation",
            "Adapt each cilium's phase after every step by the work-minimising update of the \
             paper's Section 5 (true), or keep the phases fixed (false)",
            false,
        ));
        variables.push(Variable::string_parameter(
            "phase_rule",
            "Phase adaptation rule: \"gradient\" (rate-limited gradient flow on the work of the \
             last beat cycle) or \"paper\" (the paper's update, fixed point at phi = 0)",
            PhaseRule::Gradient.name(),
        ));
        variables.push(
            Variable::real_parameter(
                "phase_rate",
                "Bound on |d phi/dt| of the gradient phase rule",
                Some("rad/s"),
                c.default_phase_rate(),
            )
            .min(0.0),
        );
        variables
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        let config_error = |e: AxonemeError| ModelError::Config {
            file: "config.toml".into(),
            message: e.to_string(),
        };
        c.axoneme.validate().map_err(config_error)?;
        let interface = c.interface();
        let cilia = interface
            .phis()
            .iter()
            .map(|phi| Cilium::new(c, *phi).map_err(config_error))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            layout: c.layout(),
            config: c.clone(),
            start_time: 0.0,
            time: 0.0,
            interface,
            adapt: Adaptation {
                on: false,
                rule: PhaseRule::Gradient,
                rate: c.default_phase_rate(),
            },
            cilia,
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>, _: Option<f64>) {
        self.start_time = start_time;
        self.interface.mark_stale();
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.initialise_cilia()
    }

    fn prepare_outputs(&mut self) -> Result<(), ModelError> {
        if self.interface.is_stale() {
            self.initialise_cilia()?;
        }
        Ok(())
    }

    fn do_step(&mut self, time: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        let backup = Saved::from(&*self);
        let result = self
            .cilia
            .par_iter_mut()
            .zip(
                self.interface
                    .force_at_rest()
                    .par_iter()
                    .zip(self.interface.resistance().par_iter()),
            )
            .enumerate()
            .try_for_each(|(i, (cilium, (force, resistance)))| {
                let loads: Vec<CentrelineLoad> = force
                    .iter()
                    .zip(resistance)
                    .map(|(f, r)| CentrelineLoad {
                        force: Vector3::from(*f),
                        resistance: Matrix3::from_row_slice(r.as_flattened()),
                        reference_velocity: Vector3::zeros(),
                    })
                    .collect();
                cilium
                    .step(time, h, &loads)
                    .map_err(|e| model_error(i, time + h, e))
            });
        if let Err(e) = result {
            *self = backup.try_into().map_err(ModelError::Fatal)?;
            return Err(e);
        }
        self.time = time + h;
        Ok(StepResult::Completed)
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
        let cilium = &self.cilia[i];
        match slot.field {
            POSITION => cilium.r[index / 3][index % 3] + self.interface.bases()[i][index % 3],
            VELOCITY => cilium.v[index / 3][index % 3],
            // ψ = ω t - φ (eq. 12), unwrapped
            PHASE => self.config.dynein.angular_frequency * self.time - cilium.axoneme.phase(),
            POWER => cilium.power,
            _ => self.interface.get(&self.layout, slot).unwrap_or(f64::NAN),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if let Some(slot) = self.layout.locate(vr) {
            self.interface.set(&self.layout, slot, value);
        } else if vr as usize == self.layout.len() + PHASE_RATE {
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
        self.adapt.rule =
            PhaseRule::from_name(value).map_err(|expected| ModelError::InvalidValue {
                variable: "phase_rule".into(),
                value: value.to_owned(),
                expected,
            })?;
        self.interface.mark_stale();
        Ok(())
    }
}

metachron_fmi::export_fmu!(AxonemeFmu);
