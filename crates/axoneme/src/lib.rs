//! Structural model of one 9+2 cilium axoneme (Sections 2, 3.1-3.2, 3.4, 4.4, 5 and Appendix A
//! of the paper): eleven microtubules as large-deflection total-Lagrangian Timoshenko beams,
//! cross-linked by nexin links and radial spokes (axial springs, eq. 4), tied to an elastic
//! membrane and enclosing a central sheath, driven by dynein motors (eq. 12) that
//! slide the doublets, with static Newton, implicit BDF2 and the paper's adaptive RK2(3)
//! solvers for eq. 17; the least-squares fit of the motors to the observed beat (Section 3.4).
//!
//! The crate knows nothing of FMI. Its public interface is SI; internally the solvers work in
//! micrometres, piconewtons and milliseconds (converted in [`units`] only).
//!
//! Module order is dependency order: units → rotations → elements → sections → structure →
//! solvers → spline → configuration → phase adaptation → stroke forcing → axoneme → observed
//! beat → fit.
//!
//! ```
//! use metachron_axoneme::{Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters};
//! use nalgebra::Matrix3;
//!
//! let mut config = AxonemeConfig::paper(); // Table 1, Sections 3.1 and 5
//! config.elements_per_microtubule = 4; // (20 in the paper)
//! let mut axoneme = Axoneme::new(&config)?;
//! // drag on every centreline station, treated implicitly: F = F_n - R (v - v_n)
//! let loads = vec![
//!     CentrelineLoad { resistance: Matrix3::identity() * 1e-9, ..CentrelineLoad::zero() };
//!     axoneme.station_count()
//! ];
//! axoneme.set_centreline_loads(&loads)?;
//! // eq. 12 on pair 0: p(s) = 1e-6 N/m, k = 0, ω = 2π·15 rad/s
//! let mut dynein = DyneinForcing::off(axoneme.station_count());
//! dynein.angular_frequency = 2.0 * std::f64::consts::PI * 15.0;
//! dynein.waves[0].amplitude.fill(1e-6);
//! axoneme.set_dynein(&dynein)?;
//! let mut bdf2 = Bdf2::new(NewtonParameters::default())?;
//! axoneme.step(&mut bdf2, 0.0, 1e-4)?;
//! let tip = *axoneme.centreline().last().unwrap(); // m, average of the 11 microtubules
//! let tip_velocity = *axoneme.centreline_velocity().last().unwrap(); // m/s
//! assert!(tip.x > 6.9e-6 && tip_velocity.norm().is_finite());
//! # Ok::<(), metachron_axoneme::AxonemeError>(())
//! ```
#![forbid(unsafe_code)]

// Dependency order (one module per group, so rustfmt keeps the order):
pub mod error;

pub mod units;

pub mod rotation;

pub mod element;

pub mod section;

mod block;

pub mod structure;

pub mod solver;

pub mod spline;

pub mod config;

pub mod phase;

pub mod stroke;

pub mod axoneme;

pub mod observed;

pub mod fit;

pub use axoneme::{Axoneme, AxonemeState, CentrelineLoad, slender_body_drag};
pub use config::{AxonemeConfig, DyneinForcing, DyneinWave, PairActivity, StrokeForcing};
pub use error::{AxonemeError, Result};
pub use solver::{Bdf2, Bdf2History, NewtonParameters, Rk23, Rk23Parameters, SolveReport};
pub use structure::{NodalLoad, Parent, Structure};

/// Helpers of the unit tests.
#[cfg(test)]
pub(crate) mod testing {
    /// A reproducible stream of uniform numbers in [-0.5, 0.5) (a 64-bit LCG).
    pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }
}
