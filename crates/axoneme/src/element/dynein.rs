//! The dynein force pair of eq. 12 acting between the A tubule of doublet m and the B tubule of
//! doublet m+1.
//!
//! The motors act along the filaments: a positive force `F` pushes doublet m+1 towards the
//! tip and doublet m towards the base, along the common unit tangent
//! `t = (t_m + t_{m+1}) / |t_m + t_{m+1}|` of the two beam elements that carry the attachment
//! points. The pair is equal and opposite (no net force) and follows the filaments (a follower
//! load), so its Jacobian, included in the tangent, is not symmetric.

use super::{Anchor, LocalMatrix, LocalVector, unit_and_projector};
use nalgebra::Vector3;

/// One dynein attachment station: anchors on doublets m (A tubule) and m+1 (B tubule), and the
/// element end nodes defining each filament's tangent.
#[derive(Debug, Clone, PartialEq)]
pub struct DyneinPair {
    /// Attachment on doublet m: the anchor's two nodes are the element's ends (base, tip side).
    pub a: Anchor,
    /// Attachment on doublet m+1, same convention.
    pub b: Anchor,
    /// Index of the doublet pair m in `0..9`.
    pub pair: usize,
    /// Arc length of the station (internal units, µm).
    pub arc_length: f64,
    /// Tributary length of the station (internal units, µm): force = p(s) cos(...) × this.
    pub tributary_length: f64,
}

impl DyneinPair {
    /// The four node slots: doublet m's element ends, then doublet m+1's.
    pub fn nodes(&self) -> [usize; 4] {
        [
            self.a.nodes[0],
            self.a.nodes[1],
            self.b.nodes[0],
            self.b.nodes[1],
        ]
    }

    /// Internal force (minus the applied dynein force) for the force magnitude `force`
    /// (internal units, pN), and its tangent.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        force: f64,
        tangent: Option<&mut LocalMatrix>,
    ) -> LocalVector {
        let [a0, a1, b0, b1] = self.nodes();
        let (ta, pa) = unit_and_projector(x[a1] - x[a0]);
        let (tb, pb) = unit_and_projector(x[b1] - x[b0]);
        let (t, pg) = unit_and_projector(ta + tb);
        // internal force = -(applied force): applied is -F t on m, +F t on m+1.
        let w = [
            self.a.weights[0],
            self.a.weights[1],
            -self.b.weights[0],
            -self.b.weights[1],
        ];
        let mut f = LocalVector::zeros();
        for (p, wp) in w.iter().enumerate() {
            f.fixed_rows_mut::<3>(3 * p).copy_from(&(t * (force * wp)));
        }
        if let Some(k) = tangent {
            // dt/dx for the four nodes.
            let dta = pg * pa;
            let dtb = pg * pb;
            let dt = [-dta, dta, -dtb, dtb];
            for (p, wp) in w.iter().enumerate() {
                for (q, dq) in dt.iter().enumerate() {
                    k.fixed_view_mut::<3, 3>(3 * p, 3 * q)
                        .copy_from(&(dq * (force * wp)));
                }
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_matches_finite_differences() {
        let mut x = vec![
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(0.35, 0.01, -0.02),
            Vector3::new(0.01, 0.058, 0.003),
            Vector3::new(0.36, 0.07, -0.01),
        ];
        let d = DyneinPair {
            a: Anchor::between(0, 1, 0.3),
            b: Anchor::between(2, 3, 0.3),
            pair: 0,
            arc_length: 0.1,
            tributary_length: 0.0875,
        };
        let mut k = LocalMatrix::zeros();
        d.evaluate(&x, 1.7, Some(&mut k));
        let h = 1e-7;
        let mut worst: f64 = 0.0;
        for col in 0..12 {
            let (node, c) = (col / 3, col % 3);
            let x0 = x[node];
            x[node][c] += h;
            let fp = d.evaluate(&x, 1.7, None);
            x[node] = x0;
            x[node][c] -= h;
            let fm = d.evaluate(&x, 1.7, None);
            x[node] = x0;
            worst = worst.max(((fp - fm) / (2.0 * h) - k.column(col)).amax());
        }
        assert!(
            worst < 1e-6 * k.amax(),
            "tangent error {worst:e} of {:e}",
            k.amax()
        );
    }
}
