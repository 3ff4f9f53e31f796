//! The one place where SI values are converted to the solver's internal units.
//!
//! The assembled axoneme mixes 200 pN/nm links, microtubule moments of order pN·µm and node
//! masses near 1e-19 kg. In SI the diagonal of the tangent spans about 17 decades (N/m
//! against N·m/rad); in micrometres, piconewtons and milliseconds it spans about 5, which keeps
//! the LU factorisations and the Newton convergence tests well scaled. Every public interface
//! of the crate takes and returns SI; only the solver internals and the exact state snapshot
//! [`crate::AxonemeState`] (a conversion would not round-trip bit for bit) use these scales.

/// Internal unit of length: 1 µm, in metres.
pub const LENGTH: f64 = 1e-6;
/// Internal unit of force: 1 pN, in newtons.
pub const FORCE: f64 = 1e-12;
/// Internal unit of time: 1 ms, in seconds.
pub const TIME: f64 = 1e-3;
/// Internal unit of mass, `FORCE·TIME²/LENGTH` (1e-12 kg), in kilograms.
pub const MASS: f64 = FORCE * TIME * TIME / LENGTH;
/// Internal unit of moment, `FORCE·LENGTH` (pN·µm), in newton metres.
pub const MOMENT: f64 = FORCE * LENGTH;
/// Internal unit of translational stiffness, `FORCE/LENGTH` (pN/µm), in N/m.
pub const STIFFNESS: f64 = FORCE / LENGTH;
/// Internal unit of velocity, `LENGTH/TIME` (µm/ms = mm/s), in m/s.
pub const VELOCITY: f64 = LENGTH / TIME;
/// Internal unit of linear resistance (drag), `FORCE·TIME/LENGTH`, in N·s/m.
pub const RESISTANCE: f64 = FORCE * TIME / LENGTH;
/// Internal unit of bending stiffness, `FORCE·LENGTH²` (pN·µm²), in N·m².
pub const FLEXURAL: f64 = FORCE * LENGTH * LENGTH;
/// Internal unit of rotational inertia, `MASS·LENGTH²`, in kg·m².
pub const ROTATIONAL_INERTIA: f64 = MASS * LENGTH * LENGTH;
/// Internal unit of angular velocity (rad/ms), in rad/s.
pub const ANGULAR_VELOCITY: f64 = 1.0 / TIME;
/// Internal unit of force per length (pN/µm), in N/m.
pub const FORCE_PER_LENGTH: f64 = FORCE / LENGTH;
/// Internal unit of wavenumber (rad/µm), in rad/m.
pub const WAVENUMBER: f64 = 1.0 / LENGTH;
