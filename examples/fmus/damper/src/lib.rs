//! Test FMU with a known answer: a linear damper. Its force output `F = -c v` follows the
//! velocity input `v` at once (direct feedthrough, declared in `ModelStructure`), and it
//! integrates the energy it dissipates, `E' = c v^2`, so that it has a state to save.

use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use serde::{Deserialize, Serialize};

/// Start values read from `resources/damper.toml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Damping coefficient c [N s/m].
    pub damping: f64,
}

/// The damper's parameter, input and dissipated energy.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Damper {
    c: f64,
    v: f64,
    energy: f64,
}

mod vr {
    pub const C: u32 = 0;
    pub const V: u32 = 1;
    pub const F: u32 = 2;
    pub const E: u32 = 3;
}

impl FmuModel for Damper {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("damper.toml")
    }

    fn info(_: &Config) -> ModelInfo {
        ModelInfo {
            model_name: "Damper".to_owned(),
            model_identifier: "Damper".to_owned(),
            description: "Linear damper F = -c v with velocity input (direct feedthrough)"
                .to_owned(),
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 0.01,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        vec![
            Variable::real_parameter("c", "Damping coefficient", Some("N.s/m"), c.damping).min(0.0),
            Variable::real_input("v", "Velocity of the damped body", Some("m/s"), 0.0),
            Variable::real_output("F", "Damping force on the body, -c v", Some("N"))
                .depends_on(["v"]),
            Variable::real_output("E", "Energy dissipated since the start", Some("J")),
        ]
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            c: c.damping,
            v: 0.0,
            energy: 0.0,
        })
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.energy = 0.0;
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        self.energy += self.c * self.v * self.v * h;
        Ok(StepResult::Completed)
    }

    fn get_real(&self, r: u32) -> f64 {
        match r {
            vr::C => self.c,
            vr::V => self.v,
            vr::F => -self.c * self.v,
            vr::E => self.energy,
            _ => f64::NAN,
        }
    }

    fn set_real(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        match r {
            vr::C => self.c = value,
            vr::V => self.v = value,
            _ => {}
        }
        Ok(())
    }
}

metachron_fmi::export_fmu!(Damper);
