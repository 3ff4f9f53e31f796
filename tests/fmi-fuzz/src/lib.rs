//! A seeded, deterministic fuzzer of FMI 2.0 co-simulation call sequences against every FMU
//! that metachron exports (`docs/fmus.md`, "The call fuzzer").
//!
//! Each FMU's shared library is loaded the way a host loads it (`dlopen` through
//! libloading), its model description read from the checked-in copy in
//! `modelDescription/`, and its 34 `fmi2*` functions called in random order with random
//! arguments; a reference model of the FMI 2.0 state machine ([`fuzz`]) predicts every
//! answer.
#![allow(unsafe_code)]

pub mod description;
pub mod fuzz;
pub mod host;

pub use fuzz::{Report, TARGETS, Target, run};
