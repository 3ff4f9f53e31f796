//! Test FMU with a known answer: a mass-spring oscillator `m x'' = -k x + F` with the force
//! `F` as input. Over a communication step the input is held constant and the motion is
//! integrated exactly, so that in a coupled test the only error left is the coupling error
//! of the master.

use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use serde::{Deserialize, Serialize};

/// Start values read from `resources/oscillator.toml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Mass m \[kg\].
    pub mass: f64,
    /// Spring stiffness k \[N/m\].
    pub stiffness: f64,
    /// Initial position \[m\].
    pub x0: f64,
    /// Initial velocity \[m/s\].
    pub v0: f64,
}

/// The oscillator's state and parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Oscillator {
    m: f64,
    k: f64,
    x0: f64,
    v0: f64,
    force: f64,
    x: f64,
    v: f64,
}

/// Value references (positions in the variable table).
mod vr {
    pub const M: u32 = 0;
    pub const K: u32 = 1;
    pub const X0: u32 = 2;
    pub const V0: u32 = 3;
    pub const F: u32 = 4;
    pub const X: u32 = 5;
    pub const V: u32 = 6;
}

impl Oscillator {
    /// Exact solution over `h` with the force held constant: rotation about the equilibrium
    /// `F/k` in the phase plane.
    fn advance(&mut self, h: f64) {
        let omega = (self.k / self.m).sqrt();
        let equilibrium = self.force / self.k;
        let (s, c) = (omega * h).sin_cos();
        let dx = self.x - equilibrium;
        self.x = equilibrium + dx * c + self.v / omega * s;
        self.v = -dx * omega * s + self.v * c;
    }
}

impl FmuModel for Oscillator {
    type Config = Config;

    fn load_config(resources: &Resources) -> Result<Config, ModelError> {
        resources.require_toml("oscillator.toml")
    }

    fn info(_: &Config) -> ModelInfo {
        ModelInfo {
            model_name: "Oscillator".to_owned(),
            model_identifier: "Oscillator".to_owned(),
            description: "Mass-spring oscillator m x'' = -k x + F, force input held constant \
                          over a step and integrated exactly"
                .to_owned(),
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 0.01,
        }
    }

    fn variables(c: &Config) -> Vec<Variable> {
        vec![
            Variable::real_parameter("m", "Mass", Some("kg"), c.mass).min(f64::MIN_POSITIVE),
            Variable::real_parameter("k", "Spring stiffness", Some("N/m"), c.stiffness)
                .min(f64::MIN_POSITIVE),
            Variable::real_parameter("x0", "Initial position", Some("m"), c.x0),
            Variable::real_parameter("v0", "Initial velocity", Some("m/s"), c.v0),
            Variable::real_input("F", "External force on the mass", Some("N"), 0.0),
            Variable::real_output("x", "Position of the mass", Some("m")),
            Variable::real_output("v", "Velocity of the mass", Some("m/s")),
        ]
    }

    fn instantiate(c: &Config, _: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            m: c.mass,
            k: c.stiffness,
            x0: c.x0,
            v0: c.v0,
            force: 0.0,
            x: c.x0,
            v: c.v0,
        })
    }

    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.x = self.x0;
        self.v = self.v0;
        Ok(())
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        self.advance(h);
        Ok(StepResult::Completed)
    }

    fn get_real(&self, r: u32) -> f64 {
        match r {
            vr::M => self.m,
            vr::K => self.k,
            vr::X0 => self.x0,
            vr::V0 => self.v0,
            vr::F => self.force,
            vr::X => self.x,
            vr::V => self.v,
            _ => f64::NAN,
        }
    }

    fn set_real(&mut self, r: u32, value: f64) -> Result<(), ModelError> {
        match r {
            vr::M => self.m = value,
            vr::K => self.k = value,
            vr::X0 => (self.x0, self.x) = (value, value),
            vr::V0 => (self.v0, self.v) = (value, value),
            vr::F => self.force = value,
            _ => {}
        }
        Ok(())
    }
}

metachron_fmi::export_fmu!(Oscillator);
