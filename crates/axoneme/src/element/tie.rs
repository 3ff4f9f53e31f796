//! Microtubule-membrane link: the membrane attached "almost rigidly to the immediate portion"
//! of the microtubule (Section 3.1.2, 200 pN/nm).
//!
//! The link end on the membrane, `q` (interpolated between membrane nodes), is tied by an
//! isotropic spring of stiffness `k` to the point the microtubule's cross-section carries at
//! the reference offset: `p + a` with `p` the microtubule anchor (interpolated between the
//! element's end nodes) and the arm `a = Σ w_i R_i d_i` interpolated between the arms `R_i d_i`
//! carried by the two end triads (`d_i`: the reference offset in node i's material frame). The
//! gap `g = q - p - a` and the energy `½ k |g|²` are invariant under rigid motion. A central
//! spring along the link resists only the change of its length: it leaves the membrane free
//! to slide along and around the axoneme, held only by its own 0.5 pN/nm network and the
//! links' geometric stiffness (negative where a link is compressed), and the doublets free to
//! spin about their own axes, held only by GJ. The tie removes those mechanisms; it resists
//! a radial stretch exactly as the spring does.
//!
//! With `D = ∂g/∂(dofs) = [-w₀ I, w₀ [a₀]ₓ, -w₁ I, w₁ [a₁]ₓ, v₀ I, v₁ I]` (`a_i = R_i d_i`, spins
//! spatial, `R ← exp(δφ) R`) the force is `k Dᵀ g` and the tangent, exact for that update,
//! `k DᵀD` plus, on each triad's own spin, `k w_i ((g·a_i) I - a_i gᵀ)`.

use super::{Anchor, anchor_nodes};
use crate::rotation::skew;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

/// Local force vector of the tie: two frame nodes (3 translations, 3 spins each), then two
/// point nodes (3 translations each).
pub type TieVector = SVector<f64, 18>;
/// Local tangent of the tie.
pub type TieMatrix = SMatrix<f64, 18, 18>;

/// A tie between a microtubule anchor (frame nodes) and a membrane anchor (point nodes).
#[derive(Debug, Clone, PartialEq)]
pub struct Tie {
    /// Attachment on the microtubule (the end nodes of its element).
    pub a: Anchor,
    /// Attachment on the membrane.
    pub b: Anchor,
    /// Stiffness (internal units, pN/µm).
    pub stiffness: f64,
    /// Reference arm of each microtubule node in its material frame (µm).
    pub arms: [Vector3<f64>; 2],
}

impl Tie {
    /// The node slots: microtubule element ends (frame), then membrane nodes (point).
    pub fn nodes(&self) -> [usize; 4] {
        anchor_nodes(&self.a, &self.b)
    }

    /// A tie stress free at `(x, r)`: the arms are the current offset `q - p` in each node's
    /// material frame.
    pub fn new(
        a: Anchor,
        b: Anchor,
        stiffness: f64,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
    ) -> Self {
        let offset = Self::point(&b, x) - Self::point(&a, x);
        let arms = std::array::from_fn(|i| r[a.nodes[i]].inverse() * offset);
        Tie {
            a,
            b,
            stiffness,
            arms,
        }
    }

    fn point(anchor: &Anchor, x: &[Vector3<f64>]) -> Vector3<f64> {
        x[anchor.nodes[0]] * anchor.weights[0] + x[anchor.nodes[1]] * anchor.weights[1]
    }

    /// Current arms `R_i d_i`.
    fn current_arms(&self, r: &[Rotation3<f64>]) -> [Vector3<f64>; 2] {
        std::array::from_fn(|i| r[self.a.nodes[i]] * self.arms[i])
    }

    /// The gap `g = q - p - a` (µm); zero in the reference state.
    pub fn gap(&self, x: &[Vector3<f64>], r: &[Rotation3<f64>]) -> Vector3<f64> {
        self.arms_and_gap(x, r).1
    }

    /// The current arms `R_i d_i` and the gap.
    fn arms_and_gap(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
    ) -> ([Vector3<f64>; 2], Vector3<f64>) {
        let arms = self.current_arms(r);
        let w = self.a.weights;
        let g = Self::point(&self.b, x) - Self::point(&self.a, x) - arms[0] * w[0] - arms[1] * w[1];
        (arms, g)
    }

    /// Internal force and tangent on the 18 local DOFs.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        tangent: Option<&mut TieMatrix>,
    ) -> TieVector {
        let k = self.stiffness;
        let (arms, g) = self.arms_and_gap(x, r);
        let (w, v) = (self.a.weights, self.b.weights);
        // D, block by block (3 × 3), in slot order
        let blocks: [Matrix3<f64>; 6] = [
            Matrix3::identity() * -w[0],
            skew(&arms[0]) * w[0],
            Matrix3::identity() * -w[1],
            skew(&arms[1]) * w[1],
            Matrix3::identity() * v[0],
            Matrix3::identity() * v[1],
        ];
        let mut f = TieVector::zeros();
        for (p, b) in blocks.iter().enumerate() {
            f.fixed_rows_mut::<3>(3 * p)
                .copy_from(&(b.transpose() * g * k));
        }
        if let Some(kk) = tangent {
            for (p, bp) in blocks.iter().enumerate() {
                let bpt = bp.transpose() * k;
                for (q, bq) in blocks.iter().enumerate() {
                    kk.fixed_view_mut::<3, 3>(3 * p, 3 * q)
                        .copy_from(&(bpt * bq));
                }
            }
            for i in 0..2 {
                let own =
                    (Matrix3::identity() * g.dot(&arms[i]) - arms[i] * g.transpose()) * (k * w[i]);
                let s = 6 * i + 3;
                let mut blk = kk.fixed_view_mut::<3, 3>(s, s);
                blk += own;
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::exp;

    fn deformed() -> (Vec<Vector3<f64>>, Vec<Rotation3<f64>>, Tie) {
        let mut x = vec![
            Vector3::new(0.0, 0.085, 0.0),
            Vector3::new(0.35, 0.085, 0.0),
            Vector3::new(0.0, 0.1125, 0.0),
            Vector3::new(0.35, 0.1125, 0.0),
        ];
        let mut r = vec![Rotation3::identity(); 4];
        let tie = Tie::new(
            Anchor::between(0, 1, 0.25),
            Anchor::between(2, 3, 0.25),
            2e5,
            &x,
            &r,
        );
        // a deformed, rotated state
        x[1] += Vector3::new(-0.01, 0.05, 0.02);
        x[2] += Vector3::new(0.004, -0.003, 0.006);
        x[3] += Vector3::new(-0.006, 0.052, 0.017);
        r[0] = exp(&Vector3::new(0.2, -0.1, 0.05));
        r[1] = exp(&Vector3::new(-0.1, 0.3, 0.15));
        (x, r, tie)
    }

    /// The analytic tangent is the Jacobian of the force for the multiplicative spin update.
    #[test]
    fn tangent_matches_finite_differences() {
        let (mut x, mut r, tie) = deformed();
        let mut k = TieMatrix::zeros();
        tie.evaluate(&x, &r, Some(&mut k));
        let h = 1e-6;
        let mut worst: f64 = 0.0;
        for col in 0..18 {
            let (node, c) = if col < 12 {
                (col / 6, col % 6)
            } else {
                (2 + (col - 12) / 3, (col - 12) % 3)
            };
            let mut fd = [TieVector::zeros(), TieVector::zeros()];
            for (i, sign) in [1.0, -1.0].iter().enumerate() {
                let (x0, r0) = (x[node], r[node]);
                if c < 3 {
                    x[node][c] += sign * h;
                } else {
                    let mut w = Vector3::zeros();
                    w[c - 3] = sign * h;
                    r[node] = exp(&w) * r0;
                }
                fd[i] = tie.evaluate(&x, &r, None);
                x[node] = x0;
                r[node] = r0;
            }
            worst = worst.max(((fd[0] - fd[1]) / (2.0 * h) - k.column(col)).amax());
        }
        assert!(
            worst < 1e-6 * k.amax(),
            "tangent error {worst:e} of {:e}",
            k.amax()
        );
    }

    /// A rigid motion (rotation about an arbitrary point and a translation) of a stress-free
    /// tie leaves it stress free; a radial stretch `e` costs `k e` like the central spring.
    #[test]
    fn rigid_motion_is_free_and_radial_stretch_matches_the_spring() {
        let x0 = vec![
            Vector3::new(0.0, 0.085, 0.0),
            Vector3::new(0.35, 0.085, 0.0),
            Vector3::new(0.0, 0.1125, 0.0),
            Vector3::new(0.35, 0.1125, 0.0),
        ];
        let r0 = vec![Rotation3::identity(); 4];
        let tie = Tie::new(
            Anchor::between(0, 1, 0.5),
            Anchor::between(2, 3, 0.5),
            2e5,
            &x0,
            &r0,
        );
        let q = exp(&Vector3::new(0.7, -1.1, 0.4));
        let c = Vector3::new(0.3, -0.2, 0.5);
        let x: Vec<Vector3<f64>> = x0.iter().map(|p| q * (p - c) + c * 2.0).collect();
        let r: Vec<Rotation3<f64>> = r0.iter().map(|ri| q * ri).collect();
        let f = tie.evaluate(&x, &r, None);
        assert!(f.amax() < 1e-9, "rigid motion force {:e}", f.amax());
        // radial stretch of the membrane end by e
        let e = 1e-3;
        let mut xs = x0.clone();
        xs[2].y += e;
        xs[3].y += e;
        let f = tie.evaluate(&xs, &r0, None);
        // force on the membrane nodes: -k e (half each), pulling back
        let pull = f[12 + 1] + f[15 + 1];
        assert!((pull - tie.stiffness * e).abs() < 1e-12 * tie.stiffness * e);
    }
}
