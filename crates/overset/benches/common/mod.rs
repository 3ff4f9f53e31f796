//! The cases of `benches/overset.rs` and `examples/profile_solve.rs`: the packaging of the
//! single-cilium `Asl.fmu` (`fmu/asl/resources/single/config.toml`: a 14 um deep liquid with a
//! free surface, background cells of 0.25 um, cilium grids 8 x 12 x 56 with the wall fit,
//! trilinear interpolation, Schwarz tolerance 1e-6, cilium-grid GMRES to 1e-8), with upright
//! cilia of 7 um (21 nodes) turning about their bases towards +y (tip speed 100 um/s, the
//! upright instant of the stroke; the case of `tests/straight_cilium.rs`).
//!
//! - 1 cilium: an 8 x 8 um patch (y, z), background 56 x 32 x 32, the base at its centre;
//! - 8 cilia: an 8 x 16 um patch, background 56 x 32 x 64, bases on a 2 x 4 lattice 4 um
//!   apart along y and z (at y = 2, 6 um and z = 2, 6, 10, 14 um): the cilium grids, 2.4 um
//!   across, do not overlap, and each cilium has the 16 um^2 of the patch per cilium.
#![allow(dead_code)] // each target uses part of it

use metachron_asl::{AslParameters, GridParameters, Simulation, TimeScheme, TopBoundary};
use metachron_overset::{
    CentrelineInput, CiliumGrid, CiliumGridParameters, Interpolation, OverlapRule, OversetSettings,
    QuasiSteadyOverset,
};

/// Cilium length \[m\] (paper Table 1).
pub const LENGTH: f64 = 7e-6;
/// Cilium radius \[m\] (paper Table 1).
pub const RADIUS: f64 = 112.5e-9;
/// Interface nodes per cilium (N_s = 20).
pub const NODES: usize = 21;
/// Depth of the liquid \[m\].
pub const DEPTH: f64 = 14e-6;
/// Angular velocity of the turn \[rad/s\]: the tip moves at 100 um/s.
pub const OMEGA: f64 = 1e-4 / LENGTH;
/// Beat frequency \[Hz\] and communication steps per beat cycle of the cost figures.
pub const BEAT_FREQUENCY: f64 = 15.0;
pub const STEPS_PER_CYCLE: usize = 200;
/// The communication step \[s\].
pub const STEP: f64 = 1.0 / (BEAT_FREQUENCY * STEPS_PER_CYCLE as f64);

/// One case: the packaging's solver on its patch and the cilia's bases.
pub struct Case {
    pub label: String,
    pub solver: QuasiSteadyOverset,
    /// The background's parameters (to make a bare background for the step benchmark).
    pub background: AslParameters,
    pub params: CiliumGridParameters,
    pub hole_radius: f64,
    /// Bases `[y, z]` \[m\].
    pub bases: Vec<[f64; 2]>,
}

/// The background of a patch `8 um x length_z` (0.25 um cells).
pub fn background(length_z: f64) -> AslParameters {
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    p.grid = GridParameters {
        pcl_thickness: DEPTH,
        mucus_thickness: 0.0,
        pcl_cells: 56,
        mucus_cells: 0,
        ny: 32,
        nz: (length_z / 0.25e-6).round() as usize,
        length_y: 8e-6,
        length_z,
    };
    p.pcl_viscosity = 1e-3;
    p.maxwell = None;
    p.numerics.time_scheme = TimeScheme::Bdf2;
    p.numerics.cfl_limit = 1e12;
    p
}

/// The case of `count` cilia (1 or 8).
pub fn case(count: usize) -> Case {
    let (length_z, bases): (f64, Vec<[f64; 2]>) = match count {
        1 => (8e-6, vec![[4e-6, 4e-6]]),
        8 => (
            16e-6,
            [2e-6, 6e-6]
                .iter()
                .flat_map(|&y| [2e-6, 6e-6, 10e-6, 14e-6].map(|z| [y, z]))
                .collect(),
        ),
        _ => panic!("the cases are 1 and 8 cilia"),
    };
    let background = background(length_z);
    let sim = Simulation::new(background.clone()).expect("valid background");
    let rule = OverlapRule::new(sim.model().grid(), RADIUS, Interpolation::Trilinear);
    let mut params = CiliumGridParameters::sized([8, 12, 56], RADIUS, rule.outer_radius);
    params.base_collar = 2e-6;
    params.clip_at_wall = true;
    let settings = OversetSettings {
        interpolation: Interpolation::Trilinear,
        schwarz_tolerance: 1e-6,
        max_schwarz_iterations: 120,
        stokes_tolerance: 1e-8,
        ..OversetSettings::default()
    };
    let solver =
        QuasiSteadyOverset::new(sim, params, rule.hole_radius, settings).expect("valid solver");
    Case {
        label: format!("{count} cili{}", if count == 1 { "um" } else { "a" }),
        solver,
        background,
        params,
        hole_radius: rule.hole_radius,
        bases,
    }
}

/// Node positions and velocities \[m, m/s\] of one cilium, base to tip.
pub type Nodes = (Vec<[f64; 3]>, Vec<[f64; 3]>);

/// Node positions and velocities of every cilium at step `step` of the turn (turned from
/// upright by `OMEGA * STEP * step` towards +y).
pub fn cilia(bases: &[[f64; 2]], step: usize) -> Vec<Nodes> {
    let angle = OMEGA * STEP * step as f64;
    let (sin, cos) = angle.sin_cos();
    bases
        .iter()
        .map(|&[y, z]| {
            let s = |j: usize| LENGTH * j as f64 / (NODES - 1) as f64;
            (
                (0..NODES)
                    .map(|j| [s(j) * cos, y + s(j) * sin, z])
                    .collect(),
                (0..NODES)
                    .map(|j| [-OMEGA * s(j) * sin, OMEGA * s(j) * cos, 0.0])
                    .collect(),
            )
        })
        .collect()
}

/// The solver's inputs for `cilia`.
pub fn inputs(cilia: &[Nodes]) -> Vec<CentrelineInput<'_>> {
    cilia
        .iter()
        .map(|(r, v)| CentrelineInput {
            positions: r,
            velocities: v,
            normals: None,
            reference_normal: [0.0, 0.0, 1.0],
        })
        .collect()
}

/// The cilium grids of `inputs`, one by one.
pub fn grids(params: CiliumGridParameters, inputs: &[CentrelineInput<'_>]) -> Vec<CiliumGrid> {
    inputs
        .iter()
        .enumerate()
        .map(|(c, input)| CiliumGrid::new(params, c, input, 0.0).expect("valid grid"))
        .collect()
}
