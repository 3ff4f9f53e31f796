//! Grids and staggered locations.
//!
//! The background grid of the paper (Section 5) is a Cartesian box: x is the depth (x = 0 the
//! epithelium), y and z are periodic. It is split along x into the periciliary layer (PCL) and the
//! mucus layer; the fluid-fluid interface lies on an x-face. A second, curvilinear (body-fitted)
//! grid family joins through [`StructuredGrid`]: fields are sized by that trait and a
//! [`Location`] marker only, so they do not depend on the Cartesian geometry.

use crate::error::AslError;
use serde::{Deserialize, Serialize};

/// Where a value lives in a staggered cell (Oceananigans' `Center`/`Face`, as zero-sized types).
pub trait Location: Copy + Clone + Default + std::fmt::Debug + Send + Sync + 'static {
    /// `STAGGER[d]` is true when the value sits on the faces normal to direction `d` (0 = x,
    /// 1 = y, 2 = z) rather than at the cell centre.
    const STAGGER: [bool; 3];
    /// Human-readable name, used in error messages and output.
    const NAME: &'static str;
}

/// Cell centre (pressure, gauge potential, viscoelastic stress).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Center;
/// Face normal to x (x-velocity).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct XFace;
/// Face normal to y (y-velocity).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct YFace;
/// Face normal to z (z-velocity).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ZFace;

impl Location for Center {
    const STAGGER: [bool; 3] = [false, false, false];
    const NAME: &'static str = "center";
}
impl Location for XFace {
    const STAGGER: [bool; 3] = [true, false, false];
    const NAME: &'static str = "x-face";
}
impl Location for YFace {
    const STAGGER: [bool; 3] = [false, true, false];
    const NAME: &'static str = "y-face";
}
impl Location for ZFace {
    const STAGGER: [bool; 3] = [false, false, true];
    const NAME: &'static str = "z-face";
}

/// What every logically rectangular grid (Cartesian background grid, body-fitted cilium grid)
/// tells the fields built on it.
pub trait StructuredGrid {
    /// Number of cells along the three logical directions.
    fn cells(&self) -> [usize; 3];
    /// Which logical directions are periodic.
    fn periodic(&self) -> [bool; 3];
    /// Array extent of a field at location `L`: a staggered, non-periodic direction holds one
    /// more face than cells (both boundary faces are stored); a periodic one holds as many
    /// faces as cells (face `j` is the lower face of cell `j`).
    fn extent<L: Location>(&self) -> [usize; 3] {
        let n = self.cells();
        let p = self.periodic();
        std::array::from_fn(|d| {
            if L::STAGGER[d] && !p[d] {
                n[d] + 1
            } else {
                n[d]
            }
        })
    }
}

/// Sizes and thicknesses of the background grid (serde, unknown keys rejected).
///
/// All lengths in metres. [`Default`] gives the paper's configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridParameters {
    /// PCL thickness \[m\] (default: `7e-6` m, "typically 7 um", Sections 1 and 3.3.1).
    pub pcl_thickness: f64,
    /// Mucus thickness \[m\] (default: `30e-6` m, "a typical thickness of 30 um in humans",
    /// Section 1).
    pub mucus_thickness: f64,
    /// Cells across the PCL (default: `28`, Section 5).
    pub pcl_cells: usize,
    /// Cells across the mucus (default: `112`, Section 5).
    pub mucus_cells: usize,
    /// Cells along y (default: `448`, Section 5).
    pub ny: usize,
    /// Cells along z (default: `112`, Section 5).
    pub nz: usize,
    /// Periodic length along y \[m\]. Not given in the paper; the default `112e-6` m makes the
    /// cells as wide as the PCL cells are deep (448 x 0.25 um).
    pub length_y: f64,
    /// Periodic length along z \[m\]. Not given in the paper; the default `28e-6` m makes the
    /// cells as wide as the PCL cells are deep (112 x 0.25 um).
    pub length_z: f64,
}

impl Default for GridParameters {
    fn default() -> Self {
        Self {
            pcl_thickness: 7e-6,
            mucus_thickness: 30e-6,
            pcl_cells: 28,
            mucus_cells: 112,
            ny: 448,
            nz: 112,
            length_y: 112e-6,
            length_z: 28e-6,
        }
    }
}

/// The background Cartesian grid: uniform spacing within each layer along x, uniform in y and z.
///
/// Cell `i` along x spans `[x_face(i), x_face(i + 1)]`; cells `0..pcl_cells` are PCL, the rest
/// mucus, and x-face `pcl_cells` is the fluid-fluid interface.
#[derive(Debug, Clone, PartialEq)]
pub struct CartesianGrid {
    pcl_cells: usize,
    mucus_cells: usize,
    ny: usize,
    nz: usize,
    x_faces: Vec<f64>,
    x_centres: Vec<f64>,
    dx: Vec<f64>,
    dy: f64,
    dz: f64,
}

impl CartesianGrid {
    /// Builds the grid; rejects non-positive sizes.
    pub fn new(p: &GridParameters) -> Result<Self, AslError> {
        let bad = |name: &'static str, reason: &str| {
            Err(AslError::InvalidParameter {
                name,
                reason: reason.to_string(),
            })
        };
        if p.pcl_cells + p.mucus_cells == 0 {
            return bad("pcl_cells", "the grid needs at least one cell along x");
        }
        if p.pcl_cells > 0 && !(p.pcl_thickness > 0.0 && p.pcl_thickness.is_finite()) {
            return bad("pcl_thickness", "must be positive and finite");
        }
        if p.mucus_cells > 0 && !(p.mucus_thickness > 0.0 && p.mucus_thickness.is_finite()) {
            return bad("mucus_thickness", "must be positive and finite");
        }
        if p.ny == 0 || p.nz == 0 {
            return bad("ny", "ny and nz must be at least 1");
        }
        if !(p.length_y > 0.0 && p.length_z > 0.0) {
            return bad("length_y", "length_y and length_z must be positive");
        }
        let nx = p.pcl_cells + p.mucus_cells;
        let mut x_faces = Vec::with_capacity(nx + 1);
        x_faces.push(0.0);
        for i in 0..nx {
            let h = if i < p.pcl_cells {
                p.pcl_thickness / p.pcl_cells as f64
            } else {
                p.mucus_thickness / p.mucus_cells as f64
            };
            // Exact positions of the interface and of the top, not an accumulated sum.
            let x = if i < p.pcl_cells {
                p.pcl_thickness * (i + 1) as f64 / p.pcl_cells as f64
            } else {
                let pcl = if p.pcl_cells > 0 {
                    p.pcl_thickness
                } else {
                    0.0
                };
                pcl + p.mucus_thickness * (i + 1 - p.pcl_cells) as f64 / p.mucus_cells as f64
            };
            debug_assert!((x - x_faces[i] - h).abs() <= 1e-9 * h);
            x_faces.push(x);
        }
        let dx: Vec<f64> = (0..nx).map(|i| x_faces[i + 1] - x_faces[i]).collect();
        let x_centres = (0..nx)
            .map(|i| 0.5 * (x_faces[i] + x_faces[i + 1]))
            .collect();
        Ok(Self {
            pcl_cells: p.pcl_cells,
            mucus_cells: p.mucus_cells,
            ny: p.ny,
            nz: p.nz,
            x_faces,
            x_centres,
            dx,
            dy: p.length_y / p.ny as f64,
            dz: p.length_z / p.nz as f64,
        })
    }

    /// Cells along x (PCL + mucus).
    pub fn nx(&self) -> usize {
        self.pcl_cells + self.mucus_cells
    }
    /// Cells along y.
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// Cells along z.
    pub fn nz(&self) -> usize {
        self.nz
    }
    /// Cells across the PCL; also the index of the interface x-face.
    pub fn pcl_cells(&self) -> usize {
        self.pcl_cells
    }
    /// Cells across the mucus.
    pub fn mucus_cells(&self) -> usize {
        self.mucus_cells
    }
    /// Total number of cells.
    pub fn cell_count(&self) -> usize {
        self.nx() * self.ny * self.nz
    }
    /// Position \[m\] of x-face `i` (`0..=nx`).
    pub fn x_face(&self, i: usize) -> f64 {
        self.x_faces[i]
    }
    /// Position \[m\] of the centre of cell `i` along x.
    pub fn x_centre(&self, i: usize) -> f64 {
        self.x_centres[i]
    }
    /// Depth \[m\] of cell `i`.
    pub fn dx(&self, i: usize) -> f64 {
        self.dx[i]
    }
    /// Distance \[m\] between the centres on either side of interior x-face `i` (`1..nx`).
    pub fn dx_centres(&self, i: usize) -> f64 {
        self.x_centres[i] - self.x_centres[i - 1]
    }
    /// Cell width along y \[m\].
    pub fn dy(&self) -> f64 {
        self.dy
    }
    /// Cell width along z \[m\].
    pub fn dz(&self) -> f64 {
        self.dz
    }
    /// Total depth \[m\].
    pub fn depth(&self) -> f64 {
        self.x_faces[self.nx()]
    }
    /// Depth of the fluid-fluid interface \[m\].
    pub fn interface_depth(&self) -> f64 {
        self.x_faces[self.pcl_cells]
    }
    /// Periodic length along y \[m\].
    pub fn length_y(&self) -> f64 {
        self.dy * self.ny as f64
    }
    /// Periodic length along z \[m\].
    pub fn length_z(&self) -> f64 {
        self.dz * self.nz as f64
    }
    /// True when cell `i` (along x) is in the mucus.
    pub fn is_mucus(&self, i: usize) -> bool {
        i >= self.pcl_cells
    }

    /// Physical position \[m\] of the entry `[i, j, k]` of a field at location `L`.
    pub fn position<L: Location>(&self, i: usize, j: usize, k: usize) -> [f64; 3] {
        let x = if L::STAGGER[0] {
            self.x_faces[i]
        } else {
            self.x_centres[i]
        };
        let y = if L::STAGGER[1] {
            j as f64 * self.dy
        } else {
            (j as f64 + 0.5) * self.dy
        };
        let z = if L::STAGGER[2] {
            k as f64 * self.dz
        } else {
            (k as f64 + 0.5) * self.dz
        };
        [x, y, z]
    }

    /// The mucus sub-grid (same y, z; x from the interface to the top), on which the
    /// viscoelastic stress lives. Its cell `i` is cell `pcl_cells + i` of `self`.
    pub fn mucus_extent(&self) -> [usize; 3] {
        [self.mucus_cells, self.ny, self.nz]
    }
}

impl StructuredGrid for CartesianGrid {
    fn cells(&self) -> [usize; 3] {
        [self.nx(), self.ny, self.nz]
    }
    fn periodic(&self) -> [bool; 3] {
        [false, true, true]
    }
}
