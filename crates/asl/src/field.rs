//! Fields: arrays of `f64` tagged with their staggered [`Location`].
//!
//! Storage is `[i][j][k]` with `k` (z) fastest, so an x-plane `i` is one contiguous slice, which
//! is what the FFT solver transforms and what rayon splits.

use crate::error::AslError;
use crate::grid::{Center, Location, StructuredGrid, XFace, YFace, ZFace};
use rayon::prelude::*;
use std::marker::PhantomData;

/// A scalar field at location `L`.
#[derive(Debug, Clone, PartialEq)]
pub struct Field<L: Location> {
    shape: [usize; 3],
    data: Vec<f64>,
    location: PhantomData<L>,
}

impl<L: Location> Field<L> {
    /// Zero field sized for `grid` at location `L`.
    pub fn zeros(grid: &impl StructuredGrid) -> Self {
        Self::with_shape(grid.extent::<L>())
    }

    /// Zero field of the given array shape (sub-grids such as the mucus layer).
    pub fn with_shape(shape: [usize; 3]) -> Self {
        Self {
            shape,
            data: vec![0.0; shape[0] * shape[1] * shape[2]],
            location: PhantomData,
        }
    }

    /// Field filled from `f(i, j, k)`.
    pub fn from_fn(grid: &impl StructuredGrid, f: impl Fn(usize, usize, usize) -> f64) -> Self {
        let mut field = Self::zeros(grid);
        field.fill_with(f);
        field
    }

    /// Overwrites every entry with `f(i, j, k)`.
    pub fn fill_with(&mut self, f: impl Fn(usize, usize, usize) -> f64) {
        let [_, n1, n2] = self.shape;
        for (n, v) in self.data.iter_mut().enumerate() {
            *v = f(n / (n1 * n2), (n / n2) % n1, n % n2);
        }
    }

    /// Array shape `[n_x, n_y, n_z]`.
    pub fn shape(&self) -> [usize; 3] {
        self.shape
    }
    /// Linear index of `[i, j, k]`.
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.shape[1] + j) * self.shape[2] + k
    }
    /// Entry `[i, j, k]`.
    #[inline]
    pub fn get(&self, i: usize, j: usize, k: usize) -> f64 {
        self.data[self.index(i, j, k)]
    }
    /// Sets entry `[i, j, k]`.
    #[inline]
    pub fn set(&mut self, i: usize, j: usize, k: usize, v: f64) {
        let n = self.index(i, j, k);
        self.data[n] = v;
    }
    /// All entries.
    pub fn data(&self) -> &[f64] {
        &self.data
    }
    /// All entries, mutable.
    pub fn data_mut(&mut self) -> &mut [f64] {
        &mut self.data
    }
    /// Number of entries in one x-plane.
    pub fn plane_len(&self) -> usize {
        self.shape[1] * self.shape[2]
    }
    /// The x-plane `i`.
    pub fn plane(&self, i: usize) -> &[f64] {
        let m = self.plane_len();
        &self.data[i * m..(i + 1) * m]
    }
    /// The x-plane `i`, mutable.
    pub fn plane_mut(&mut self, i: usize) -> &mut [f64] {
        let m = self.plane_len();
        &mut self.data[i * m..(i + 1) * m]
    }
    /// Sets every entry to `v`.
    pub fn fill(&mut self, v: f64) {
        self.data.par_iter_mut().for_each(|x| *x = v);
    }
    /// Copies `other` into `self` (same shape).
    pub fn copy_from(&mut self, other: &Self) {
        assert_eq!(self.shape, other.shape, "field shapes differ");
        self.data
            .par_iter_mut()
            .zip(other.data.par_iter())
            .for_each(|(a, b)| *a = *b);
    }
    /// `self = a * x + b * y` in one pass.
    pub fn set_combination(&mut self, a: f64, x: &Self, b: f64, y: &Self) {
        assert!(
            self.shape == x.shape && x.shape == y.shape,
            "field shapes differ"
        );
        self.data
            .par_iter_mut()
            .zip(x.data.par_iter().zip(y.data.par_iter()))
            .for_each(|(s, (x, y))| *s = a * x + b * y);
    }
    /// `self += alpha * other`.
    pub fn axpy(&mut self, alpha: f64, other: &Self) {
        assert_eq!(self.shape, other.shape, "field shapes differ");
        self.data
            .par_iter_mut()
            .zip(other.data.par_iter())
            .for_each(|(a, b)| *a += alpha * b);
    }
    /// Largest absolute value.
    pub fn max_abs(&self) -> f64 {
        self.data
            .par_iter()
            .map(|v| v.abs())
            .reduce(|| 0.0, f64::max)
    }
    /// Index of the largest absolute value and that value (a NaN counts as infinite).
    pub fn argmax_abs(&self) -> ([usize; 3], f64) {
        let (n, v) = self
            .data
            .par_iter()
            .enumerate()
            .map(|(n, v)| (n, if v.is_nan() { f64::INFINITY } else { v.abs() }))
            .reduce(|| (0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        (self.unravel(n), v)
    }
    /// `[i, j, k]` of linear index `n`.
    pub fn unravel(&self, n: usize) -> [usize; 3] {
        let [_, n1, n2] = self.shape;
        [n / (n1 * n2), (n / n2) % n1, n % n2]
    }
    /// First non-finite entry, if any.
    pub fn first_non_finite(&self) -> Option<[usize; 3]> {
        const CHUNK: usize = 4096;
        self.data
            .par_chunks(CHUNK)
            .enumerate()
            .find_map_first(|(c, chunk)| {
                chunk
                    .iter()
                    .position(|v| !v.is_finite())
                    .map(|p| c * CHUNK + p)
            })
            .map(|n| self.unravel(n))
    }
    /// Error if an entry is NaN or infinite.
    pub fn check_finite(&self, time: f64, variable: &'static str) -> Result<(), AslError> {
        match self.first_non_finite() {
            Some(cell) => Err(AslError::NonFinite {
                time,
                cell,
                variable,
            }),
            None => Ok(()),
        }
    }
}

/// A velocity-like vector field on the staggered (MAC) grid: each component on the faces
/// normal to its direction.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorField {
    /// x-component, on x-faces.
    pub x: Field<XFace>,
    /// y-component, on y-faces.
    pub y: Field<YFace>,
    /// z-component, on z-faces.
    pub z: Field<ZFace>,
}

impl VectorField {
    /// Zero vector field on `grid`.
    pub fn zeros(grid: &impl StructuredGrid) -> Self {
        Self {
            x: Field::zeros(grid),
            y: Field::zeros(grid),
            z: Field::zeros(grid),
        }
    }
    /// Copies `other` into `self`.
    pub fn copy_from(&mut self, other: &Self) {
        self.x.copy_from(&other.x);
        self.y.copy_from(&other.y);
        self.z.copy_from(&other.z);
    }
    /// Sets every entry of every component to `v`.
    pub fn fill(&mut self, v: f64) {
        self.x.fill(v);
        self.y.fill(v);
        self.z.fill(v);
    }
    /// `self = a * x + b * y` componentwise.
    pub fn set_combination(&mut self, a: f64, x: &Self, b: f64, y: &Self) {
        self.x.set_combination(a, &x.x, b, &y.x);
        self.y.set_combination(a, &x.y, b, &y.y);
        self.z.set_combination(a, &x.z, b, &y.z);
    }
    /// `self += alpha * other`.
    pub fn axpy(&mut self, alpha: f64, other: &Self) {
        self.x.axpy(alpha, &other.x);
        self.y.axpy(alpha, &other.y);
        self.z.axpy(alpha, &other.z);
    }
    /// Error naming the first non-finite entry of any component.
    pub fn check_finite(&self, time: f64, prefix: [&'static str; 3]) -> Result<(), AslError> {
        self.x.check_finite(time, prefix[0])?;
        self.y.check_finite(time, prefix[1])?;
        self.z.check_finite(time, prefix[2])
    }
}

/// Symmetric tensor components in the order used throughout the crate.
pub const TENSOR_COMPONENTS: [&str; 6] = ["xx", "xy", "xz", "yy", "yz", "zz"];

/// A symmetric tensor field at cell centres (the viscoelastic extra stress), six components
/// `xx, xy, xz, yy, yz, zz` (see [`TENSOR_COMPONENTS`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricTensorField {
    /// Components in the order of [`TENSOR_COMPONENTS`].
    pub components: [Field<Center>; 6],
}

impl SymmetricTensorField {
    /// Zero tensor field with the given array shape.
    pub fn with_shape(shape: [usize; 3]) -> Self {
        Self {
            components: std::array::from_fn(|_| Field::with_shape(shape)),
        }
    }
    /// Array shape of each component.
    pub fn shape(&self) -> [usize; 3] {
        self.components[0].shape()
    }
}
