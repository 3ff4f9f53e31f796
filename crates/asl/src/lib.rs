//! Two-layer airway-surface-liquid (ASL) solver on the background Cartesian grid of
//! *Metachronal wave formation in a model of pulmonary cilia* (Sections 3.3, 4.1, 4.2, 5).
//!
//! A Newtonian periciliary layer (unsteady Stokes, eq. 10) lies under an upper-convected Maxwell
//! mucus layer (Section 3.3.2, convective term kept). x is the depth (x = 0 the epithelium,
//! no-slip), y and z are periodic; the top of the mucus is flat and driven by a time-periodic air
//! shear stress. Finite volumes on a staggered grid, projection with a gauge variable (eq. 13),
//! Crank-Nicolson for the full viscous stress $\nabla\cdot(\mu(\nabla\vec v+\nabla\vec v^T))$
//! across the viscosity jump with the extrapolations of eq. 15, an FFT + tridiagonal fast solver
//! for the Poisson and the implicit diffusion equations (also the preconditioner of a GMRES for
//! the interface coupling of the stress), and LeVeque's wave-propagation method for the
//! viscoelastic stress.
//!
//! Modules in dependency order: [`error`] -> [`grid`] -> [`field`] -> [`operators`] ->
//! [`poisson`] -> [`krylov`] -> [`stokes`] / [`viscoelastic`] -> [`holes`] -> [`model`] -> [`time_stepping`] -> [`output`].
//!
//! ```
//! use metachron_asl::{AslParameters, GridParameters, Simulation, TopBoundary};
//! let mut params = AslParameters::paper(TopBoundary::AirShear { amplitude: [0.01, 0.0], period: 4.0 });
//! params.grid = GridParameters { pcl_cells: 4, mucus_cells: 8, ny: 8, nz: 4, ..GridParameters::default() };
//! let mut sim = Simulation::new(params).unwrap();
//! sim.step(1e-4).unwrap();
//! assert!(sim.model().velocity().y.max_abs() > 0.0);
//! ```
#![forbid(unsafe_code)]

pub mod error;
pub mod field;
pub mod grid;
pub mod holes;
pub mod krylov;
pub mod model;
pub mod operators;
pub mod output;
pub mod poisson;
pub mod stokes;
pub mod time_stepping;
pub mod viscoelastic;

pub use error::AslError;
pub use field::{Field, SymmetricTensorField, VectorField};
pub use grid::{
    CartesianGrid, Center, GridParameters, Location, StructuredGrid, XFace, YFace, ZFace,
};
pub use holes::{HoleConstraints, HoleTreatment};
pub use model::{
    AslModel, AslParameters, AslState, BottomBoundary, Component, ImposedVelocity,
    NumericalParameters, TimeScheme, TopBoundary,
};
pub use poisson::{PoissonSolver, SpectralLineSolver, XLineOperator};
pub use time_stepping::{ProjectionStepper, Simulation};
pub use viscoelastic::{Limiter, MaxwellParameters, ViscoelasticStress};
