//! In-process coupling of the filament structure with the RFT fluid, as an FMI master would do
//! it with the two FMUs: per communication step, Gauss-Seidel with the structure first
//! (paper Section 4.4), then the fluid evaluated at the new positions and velocities.
//!
//! Two schemes ([`CouplingScheme`]):
//! - `lagged-explicit`: the structure gets the fluid force of $t^n$ as a fixed force (the
//!   paper's splitting taken literally); stable only for tiny steps (`docs/coupling.md`).
//! - `implicit-resistance`: the structure gets `Frest` and `R` and treats the fluid force as
//!   $F^{\text{rest}} - R v^{n+1}$ inside its implicit step (`docs/interface.md`).
//!
//! Cilia do not interact, so the row is stepped in parallel with rayon.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::{FilamentConfig, finite, positive};
use crate::error::FilamentError;
use crate::filament::{Filament, FilamentState, NodeLoads, Vec3};
use crate::rft::{FluidLoads, ResistiveForceTheory, RftConfig};

/// How the fluid force crosses the interface (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CouplingScheme {
    /// Fluid force of the previous communication point, explicit (paper Section 4.4).
    LaggedExplicit,
    /// Force at rest plus resistance tensor, treated implicitly by the structure.
    ImplicitResistance,
}

/// A straight row of identical cilia along +y.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CiliaRow {
    /// Number of cilia (packaging defaults 1 and 8).
    pub count: usize,
    /// Base spacing along y \[m\]; cilium m (0-based) stands at (0, m * spacing, 0).
    pub spacing: f64,
    /// Phase lag between neighbours \[rad\]; cilium m has the eq. (12) phase m * phase_lag.
    pub phase_lag: f64,
}

/// A whole in-process beat simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeatScenario {
    /// The structure model of every cilium.
    pub filament: FilamentConfig,
    /// The fluid model.
    pub fluid: RftConfig,
    /// The row.
    pub row: CiliaRow,
    /// Coupling scheme.
    pub coupling: CouplingScheme,
    /// Communication steps per beat cycle (dt = 1 / (f * steps_per_cycle)).
    pub steps_per_cycle: usize,
    /// Number of beat cycles to simulate.
    pub cycles: usize,
}

impl BeatScenario {
    /// One airway cilium (or a row of `count` cilia 2 um apart with a phase lag of pi/4),
    /// implicit-resistance coupling, 200 steps per cycle, 5 cycles.
    pub fn airway(count: usize) -> Self {
        Self {
            filament: FilamentConfig::airway(),
            fluid: RftConfig::airway(),
            row: CiliaRow {
                count,
                spacing: 2.0e-6,
                phase_lag: std::f64::consts::FRAC_PI_4,
            },
            coupling: CouplingScheme::ImplicitResistance,
            steps_per_cycle: 200,
            cycles: 5,
        }
    }
}

/// One cilium with the fluid loads last evaluated on it.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledCilium {
    /// The structure state.
    pub state: FilamentState,
    /// The fluid output at the state's current positions and velocities.
    pub fluid: FluidLoads,
}

/// A row of cilia, each structure coupled to its own fluid evaluation.
#[derive(Debug, Clone)]
pub struct CoupledRow {
    filament: Filament,
    fluid: ResistiveForceTheory,
    scheme: CouplingScheme,
    cilia: Vec<CoupledCilium>,
}

impl CoupledRow {
    /// Straight cilia at rest at t = 0, placed and phased as `row` says.
    pub fn new(
        filament: Filament,
        fluid: ResistiveForceTheory,
        row: &CiliaRow,
        scheme: CouplingScheme,
    ) -> Result<Self, FilamentError> {
        if row.count == 0 {
            return Err(FilamentError::InvalidParameter {
                name: "row.count",
                value: 0.0,
                reason: "need at least one cilium",
            });
        }
        positive("row.spacing", row.spacing)?;
        finite("row.phase_lag", row.phase_lag)?;
        let states = (0..row.count)
            .map(|m| {
                let base = [0.0, m as f64 * row.spacing, 0.0];
                FilamentState::new(&filament, base, m as f64 * row.phase_lag, 0.0)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_states(filament, fluid, scheme, states)
    }

    /// Cilia starting from the given states (evaluates the fluid on each).
    pub fn from_states(
        filament: Filament,
        fluid: ResistiveForceTheory,
        scheme: CouplingScheme,
        states: Vec<FilamentState>,
    ) -> Result<Self, FilamentError> {
        let cilia = states
            .into_iter()
            .map(|state| {
                let mut loads = FluidLoads::zeros(filament.nodes());
                fluid.evaluate(
                    state.time(),
                    state.positions(),
                    state.velocities(),
                    &mut loads,
                )?;
                Ok(CoupledCilium {
                    state,
                    fluid: loads,
                })
            })
            .collect::<Result<Vec<_>, FilamentError>>()?;
        Ok(Self {
            filament,
            fluid,
            scheme,
            cilia,
        })
    }

    /// The structure model.
    pub fn filament(&self) -> &Filament {
        &self.filament
    }
    /// The fluid model.
    pub fn fluid(&self) -> &ResistiveForceTheory {
        &self.fluid
    }
    /// The cilia.
    pub fn cilia(&self) -> &[CoupledCilium] {
        &self.cilia
    }

    /// One communication step of `dt` \[s\] for every cilium: structure step with the fluid
    /// output of the previous communication point, then the fluid at the new state. The step
    /// is all or nothing: if any cilium fails, the whole row is left as it was (the first error
    /// is returned), so a master can retry the step.
    pub fn step(&mut self, dt: f64) -> Result<(), FilamentError> {
        let (filament, fluid, scheme) = (&self.filament, &self.fluid, self.scheme);
        let one = |c: &mut CoupledCilium| -> Result<(), FilamentError> {
            let loads = match scheme {
                CouplingScheme::LaggedExplicit => NodeLoads {
                    force: &c.fluid.force,
                    resistance: None,
                },
                CouplingScheme::ImplicitResistance => NodeLoads {
                    force: &c.fluid.force_at_rest,
                    resistance: Some(&c.fluid.resistance),
                },
            };
            filament.step(&mut c.state, dt, &loads)?;
            fluid.evaluate(
                c.state.time(),
                c.state.positions(),
                c.state.velocities(),
                &mut c.fluid,
            )
        };
        let mut next = self.cilia.clone();
        if next.len() == 1 {
            one(&mut next[0])?;
        } else {
            next.par_iter_mut().try_for_each(one)?;
        }
        self.cilia = next;
        Ok(())
    }
}

/// Time series of one cilium, sampled at every communication point (t = 0 included).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CiliumRecord {
    /// Tip position \[m\].
    pub tip: Vec<Vec3>,
    /// Beat phase psi = omega t - phi \[rad\].
    pub beat_phase: Vec<f64>,
    /// Active power \[W\].
    pub active_power: Vec<f64>,
    /// Power the fluid does on the cilium, sum F . v \[W\] (negative: dissipation).
    pub fluid_power: Vec<f64>,
    /// Flux diagnostic along y \[m³/s\] (see [`ResistiveForceTheory::flux_y`]).
    pub flux_y: Vec<f64>,
    /// Largest relative deviation of the centreline length from L over the run.
    pub max_length_error: f64,
}

/// Result of [`simulate_beat`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BeatRecord {
    /// Communication times \[s\].
    pub time: Vec<f64>,
    /// One record per cilium, row order.
    pub cilia: Vec<CiliumRecord>,
    /// Node positions of cilium 0 at every communication point of the last cycle \[m\].
    pub last_cycle_shapes: Vec<Vec<Vec3>>,
}

/// Runs a beat scenario in process and records tip, phase, power, flux and length.
pub fn simulate_beat(scenario: &BeatScenario) -> Result<BeatRecord, FilamentError> {
    let filament = Filament::new(scenario.filament.clone())?;
    let fluid = ResistiveForceTheory::new(scenario.fluid.clone())?;
    if scenario.steps_per_cycle == 0 || scenario.cycles == 0 {
        return Err(FilamentError::InvalidParameter {
            name: "steps_per_cycle",
            value: scenario.steps_per_cycle.min(scenario.cycles) as f64,
            reason: "steps_per_cycle and cycles must be >= 1",
        });
    }
    positive(
        "filament.active.frequency",
        scenario.filament.active.frequency,
    )?;
    let length = scenario.filament.filament.length;
    let dt = 1.0 / (scenario.filament.active.frequency * scenario.steps_per_cycle as f64);
    let mut row = CoupledRow::new(filament, fluid, &scenario.row, scenario.coupling)?;
    let steps = scenario.steps_per_cycle * scenario.cycles;
    let mut record = BeatRecord {
        time: Vec::with_capacity(steps + 1),
        cilia: vec![CiliumRecord::default(); row.cilia.len()],
        last_cycle_shapes: Vec::new(),
    };
    let sample = |row: &CoupledRow, record: &mut BeatRecord, n: usize| {
        record.time.push(n as f64 * dt);
        for (c, rec) in row.cilia.iter().zip(record.cilia.iter_mut()) {
            let s = &c.state;
            rec.tip
                .push(*s.positions().last().expect("at least 3 nodes"));
            rec.beat_phase.push(row.filament.beat_phase(s));
            rec.active_power.push(s.active_power());
            rec.fluid_power.push(
                c.fluid
                    .force
                    .iter()
                    .zip(s.velocities())
                    .map(|(f, v)| f[0] * v[0] + f[1] * v[1] + f[2] * v[2])
                    .sum(),
            );
            rec.flux_y
                .push(row.fluid.flux_y(s.positions(), &c.fluid.force));
            let err = (Filament::centreline_length(s) - length).abs() / length;
            rec.max_length_error = rec.max_length_error.max(err);
        }
        if n + scenario.steps_per_cycle >= steps {
            record
                .last_cycle_shapes
                .push(row.cilia[0].state.positions().to_vec());
        }
    };
    sample(&row, &mut record, 0);
    for n in 1..=steps {
        row.step(dt)?;
        sample(&row, &mut record, n);
    }
    Ok(record)
}

/// Outcome of [`probe_stability`] at one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StabilityVerdict {
    /// All steps completed and the bending energy did not grow.
    Stable {
        /// Final over initial bending energy.
        energy_ratio: f64,
    },
    /// The bending energy grew over the probe.
    Growing {
        /// Final over initial bending energy.
        energy_ratio: f64,
    },
    /// A step failed (Newton divergence, blow-up); the scheme is unstable at this step.
    Failed(FilamentError),
}

impl StabilityVerdict {
    /// True for [`StabilityVerdict::Stable`].
    pub fn is_stable(&self) -> bool {
        matches!(self, Self::Stable { .. })
    }
}

/// Stability probe of a coupling scheme at the communication step `dt` \[s\]: an unforced
/// cilium released from a small bend that contains every mode up to the shortest (a smooth
/// bend plus a zig-zag of 1e-3 rad) relaxes in the fluid for `steps` steps. Physically its
/// bending energy only decays, so growth (or a failed step) means the scheme is unstable.
pub fn probe_stability(
    filament: &FilamentConfig,
    fluid: &RftConfig,
    scheme: CouplingScheme,
    dt: f64,
    steps: usize,
) -> Result<StabilityVerdict, FilamentError> {
    let mut cfg = filament.clone();
    cfg.active.amplitude.iter_mut().for_each(|m| *m = 0.0);
    cfg.active.mean.iter_mut().for_each(|m| *m = 0.0);
    let model = Filament::new(cfg)?;
    let fluid = ResistiveForceTheory::new(fluid.clone())?;
    let n = model.segments();
    let angles = (0..n)
        .map(|j| {
            let u = (j as f64 + 0.5) / n as f64;
            0.01 * u + if j % 2 == 0 { 1e-3 } else { -1e-3 }
        })
        .collect();
    let state = FilamentState::from_angles(&model, [0.0; 3], 0.0, 0.0, angles)?;
    let e0 = model.bending_energy(&state);
    let mut row = CoupledRow::from_states(model, fluid, scheme, vec![state])?;
    for _ in 0..steps {
        if let Err(e) = row.step(dt) {
            return Ok(StabilityVerdict::Failed(e));
        }
    }
    let energy_ratio = row.filament.bending_energy(&row.cilia[0].state) / e0;
    Ok(if energy_ratio <= 1.0 {
        StabilityVerdict::Stable { energy_ratio }
    } else {
        StabilityVerdict::Growing { energy_ratio }
    })
}
