//! The filament's part of phase adaptation that needs the structure itself: the active power
//! of the isolated cilium over its beat phase, the reference `P₀(ψ)` of the load-dependent
//! phase rule (`metachron_interface::phase::LoadAdaptation`, `docs/phase.md`).

use crate::error::FilamentError;
use crate::filament::{Filament, FilamentState, NodeLoads};
use crate::rft::{FluidLoads, ResistiveForceTheory};

/// The isolated beat is periodic when the power of two consecutive cycles differs by less
/// than this fraction of the mean power at every sample.
pub const ISOLATED_BEAT_TOLERANCE: f64 = 1e-6;

/// The most cycles the isolated beat may take from rest to become periodic.
pub const ISOLATED_BEAT_MAX_CYCLES: usize = 40;

/// The active power of the isolated cilium over one periodic cycle of its beat.
#[derive(Debug, Clone, PartialEq)]
pub struct IsolatedPower {
    /// `samples[j]` is the active power \[W\] at the beat phase `ψ = 2π j / n`.
    pub samples: Vec<f64>,
    /// Cycles run from rest until the beat was periodic.
    pub cycles: usize,
    /// The largest change of a sample over the last cycle, relative to the mean power.
    pub change: f64,
}

impl Filament {
    /// The active power over the beat phase of this cilium alone in the resistive-force
    /// fluid `fluid`, at `steps` steps per beat cycle: from rest at φ = 0, cycle after cycle
    /// until the power repeats to [`ISOLATED_BEAT_TOLERANCE`], for at most
    /// [`ISOLATED_BEAT_MAX_CYCLES`] cycles (an error if it does not settle). The coupling is
    /// the implicit interface of a master: the fluid's `Frest` and `R` of the previous step.
    pub fn isolated_power(
        &self,
        fluid: &ResistiveForceTheory,
        steps: usize,
    ) -> Result<IsolatedPower, FilamentError> {
        if steps < 3 {
            return Err(FilamentError::InvalidParameter {
                name: "steps per cycle",
                value: steps as f64,
                reason: "the isolated power needs at least 3 steps per cycle",
            });
        }
        let dt = 1.0 / (self.active().frequency * steps as f64);
        let mut state = FilamentState::new(self, [0.0; 3], 0.0, 0.0)?;
        let mut loads = FluidLoads::zeros(self.nodes());
        fluid.evaluate(0.0, state.positions(), state.velocities(), &mut loads)?;
        let mut samples = vec![0.0; steps];
        let mut change = f64::INFINITY;
        for cycle in 1..=ISOLATED_BEAT_MAX_CYCLES {
            change = 0.0;
            for j in 1..=steps {
                let l = NodeLoads {
                    force: &loads.force_at_rest,
                    resistance: Some(&loads.resistance),
                };
                self.step(&mut state, dt, &l)?;
                fluid.evaluate(
                    state.time(),
                    state.positions(),
                    state.velocities(),
                    &mut loads,
                )?;
                // the step ends at t = (cycle - 1) T + j dt: beat phase 2π j / n
                let sample = &mut samples[j % steps];
                change = f64::max(change, (state.active_power() - *sample).abs());
                *sample = state.active_power();
            }
            let mean = samples.iter().sum::<f64>() / steps as f64;
            change /= mean.abs();
            if cycle > 1 && change < ISOLATED_BEAT_TOLERANCE {
                return Ok(IsolatedPower {
                    samples,
                    cycles: cycle,
                    change,
                });
            }
        }
        Err(FilamentError::InvalidParameter {
            name: "active",
            value: change,
            reason: "the isolated beat in the resistive-force fluid did not become periodic \
                     within 40 cycles (the largest change of its power over the last cycle, \
                     relative to the mean, is the value)",
        })
    }
}
