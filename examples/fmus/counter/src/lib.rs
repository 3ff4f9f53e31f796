//! Test FMU with discrete variables and a known answer: a step counter (like the Stair
//! model of the Modelica Reference FMUs). At every step it adds its Integer input
//! `increment` to its Integer output `count` when its Boolean input `enabled` is true, and
//! reports whether the count is even (Boolean output `even`), the count modulo 3 (Integer
//! output `phase`, an Enumeration in the test that declares it so) and the count as a Real
//! (`x = count`, so that a Real column checks the others). Two counters connected count to
//! increment and even to enabled exercise Integer and Boolean connections. A step whose
//! count would leave the Integer range ends the simulation (`fmi2Terminated`).

use metachron_fmi::{
    Causality, FmuModel, Initial, Logger, ModelError, ModelInfo, Resources, Start, StepResult,
    Variability, Variable, VariableType,
};
use serde::{Deserialize, Serialize};

/// Start values read from `resources/counter.toml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Start value of the input `increment`.
    pub increment: i32,
    /// Start value of the input `enabled`.
    pub enabled: bool,
}

/// The counter's inputs and count.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Counter {
    increment: i32,
    enabled: bool,
    count: i32,
}

mod vr {
    pub const INCREMENT: u32 = 0;
    pub const ENABLED: u32 = 1;
    pub const COUNT: u32 = 2;
    pub const EVEN: u32 = 3;
    pub const PHASE: u32 = 4;
    pub const X: u32 = 5;
}

fn discrete(
    name: &str,
    description: &str,
    kind: VariableType,
    causality: Causality,
    start: Option<Start>,
) -> Variable {
    Variable {
        name: name.to_owned(),
        description: description.to_owned(),
        kind,
        causality,
        variability: Variability::Discrete,
        initial: (causality == Causality::Output).then_some(Initial::Calculated),
        start,
        depends_on: Vec::new(),
    }
}

impl FmuModel for Counter {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("counter.toml")
    }

    fn info(_: &Config) -> ModelInfo {
        ModelInfo {
            model_name: "Counter".to_owned(),
            model_identifier: "Counter".to_owned(),
            description: "Step counter with Integer and Boolean inputs and outputs".to_owned(),
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        let integer = VariableType::Integer {
            min: None,
            max: None,
        };
        vec![
            discrete(
                "increment",
                "Added to the count at every enabled step",
                integer.clone(),
                Causality::Input,
                Some(Start::Integer(c.increment)),
            ),
            discrete(
                "enabled",
                "Whether steps count",
                VariableType::Boolean,
                Causality::Input,
                Some(Start::Boolean(c.enabled)),
            ),
            discrete(
                "count",
                "Sum of the increments of the enabled steps",
                integer.clone(),
                Causality::Output,
                None,
            ),
            discrete(
                "even",
                "Whether the count is even",
                VariableType::Boolean,
                Causality::Output,
                None,
            ),
            discrete(
                "phase",
                "The count modulo 3, plus 1 (1, 2, 3)",
                VariableType::Integer {
                    min: Some(1),
                    max: Some(3),
                },
                Causality::Output,
                None,
            ),
            Variable::real_output("x", "The count as a Real", None),
        ]
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            increment: c.increment,
            enabled: c.enabled,
            count: 0,
        })
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.count = 0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, _: f64, _: &Logger) -> Result<StepResult, ModelError> {
        if self.enabled {
            // A count that would leave the Integer range ends the simulation (fmi2Discard
            // with fmi2Terminated), the count unchanged: a model that ends by itself.
            let Some(count) = self.count.checked_add(self.increment) else {
                return Ok(StepResult::Terminate {
                    reason: format!(
                        "the count {} plus the increment {} leaves the Integer range at t = {t} s",
                        self.count, self.increment
                    ),
                });
            };
            self.count = count;
        }
        Ok(StepResult::Completed)
    }

    fn get_real(&self, r: u32) -> f64 {
        match r {
            vr::X => f64::from(self.count),
            _ => f64::NAN,
        }
    }

    fn set_real(&mut self, _: u32, _: f64) -> Result<(), ModelError> {
        Ok(())
    }

    fn get_integer(&self, r: u32) -> i32 {
        match r {
            vr::INCREMENT => self.increment,
            vr::COUNT => self.count,
            vr::PHASE => self.count.rem_euclid(3) + 1,
            _ => 0,
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) -> Result<(), ModelError> {
        if r == vr::INCREMENT {
            self.increment = value;
        }
        Ok(())
    }

    fn get_boolean(&self, r: u32) -> bool {
        match r {
            vr::ENABLED => self.enabled,
            vr::EVEN => self.count % 2 == 0,
            _ => false,
        }
    }

    fn set_boolean(&mut self, r: u32, value: bool) -> Result<(), ModelError> {
        if r == vr::ENABLED {
            self.enabled = value;
        }
        Ok(())
    }
}

metachron_fmi::export_fmu!(Counter);
