//! Two-node axial spring, eq. 4, in large displacement.
//!
//! In its own axis the spring is eq. 4, `K^e = [[k, -k], [-k, k]]`. In 3D and under large
//! motion the force is `T n` with tension `T = k (ℓ - ℓ₀)` along the current unit axis `n`, and
//! the tangent adds the geometric stiffness of a string under tension:
//! `K = k n nᵀ + (T/ℓ)(I - n nᵀ)`. Both depend on lengths only, so rigid motions produce no force.

use super::{Anchor, LocalMatrix, LocalVector, anchor_nodes};
use nalgebra::{Matrix3, Vector3};

/// An axial spring between two anchors (nexin link, radial spoke, membrane link, membrane bond).
#[derive(Debug, Clone, PartialEq)]
pub struct Spring {
    /// First end.
    pub a: Anchor,
    /// Second end.
    pub b: Anchor,
    /// Stiffness (internal units, pN/µm).
    pub stiffness: f64,
    /// Rest length (internal units, µm).
    pub rest_length: f64,
}

impl Spring {
    /// The four node slots (`a.nodes`, `b.nodes`), each with 3 translational DOFs.
    pub fn nodes(&self) -> [usize; 4] {
        anchor_nodes(&self.a, &self.b)
    }

    fn weights(&self) -> [f64; 4] {
        [
            -self.a.weights[0],
            -self.a.weights[1],
            self.b.weights[0],
            self.b.weights[1],
        ]
    }

    /// End-to-end vector `x_b - x_a`.
    pub fn chord(&self, x: &[Vector3<f64>]) -> Vector3<f64> {
        let pa = x[self.a.nodes[0]] * self.a.weights[0] + x[self.a.nodes[1]] * self.a.weights[1];
        let pb = x[self.b.nodes[0]] * self.b.weights[0] + x[self.b.nodes[1]] * self.b.weights[1];
        pb - pa
    }

    /// Tension `T = k (ℓ - ℓ₀)` (internal units, pN).
    pub fn tension(&self, x: &[Vector3<f64>]) -> f64 {
        self.stiffness * (self.chord(x).norm() - self.rest_length)
    }

    /// Internal force on the 4 node slots and the tangent (12 local DOFs).
    pub fn evaluate(&self, x: &[Vector3<f64>], tangent: Option<&mut LocalMatrix>) -> LocalVector {
        let d = self.chord(x);
        let l = d.norm();
        let (n, t) = if l > 0.0 {
            (d / l, self.stiffness * (l - self.rest_length))
        } else {
            (Vector3::zeros(), 0.0)
        };
        let w = self.weights();
        let mut f = LocalVector::zeros();
        for (p, wp) in w.iter().enumerate() {
            f.fixed_rows_mut::<3>(3 * p).copy_from(&(n * (t * wp)));
        }
        if let Some(k) = tangent {
            let nn = n * n.transpose();
            let mut kdd = nn * self.stiffness;
            if l > 0.0 {
                kdd += (Matrix3::identity() - nn) * (t / l);
            }
            for (p, wp) in w.iter().enumerate() {
                for (q, wq) in w.iter().enumerate() {
                    k.fixed_view_mut::<3, 3>(3 * p, 3 * q)
                        .copy_from(&(kdd * (wp * wq)));
                }
            }
        }
        f
    }
}
