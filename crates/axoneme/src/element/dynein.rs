//! The dynein motor of eq. 12 acting between the A tubule of doublet m and the B tubule of
//! doublet m+1.
//!
//! The motors slide doublet m+1 towards the tip relative to doublet m. The force `F` of a
//! station is the force conjugate to the sliding δ of the nexin sliding link at the same
//! station ([`super::sliding`]: the separation of the attachment points projected on the
//! common axis `t` of the two cross-sections): the motor's energy is `-F δ`, so it does work
//! `F Δδ` and its generalized force is `F ∇δ`. That is the pair of forces `±F t` on the two
//! attachment points plus the couple `F t × d` (`d` the separation) carried through the
//! motor's stalk into the cross-sections, which balances the pair's moment: the motor is an
//! internal element and conserves angular momentum. Its forces therefore bend the axoneme by
//! sliding the doublets against the nexin links (the sliding-filament mechanism), not by a
//! net couple on the cross-section. The force follows the filaments (a follower load): its
//! tangent `F ∇²δ` is included.

use super::Anchor;
use super::sliding::{SlidingLink, SlidingMatrix, SlidingVector};
use nalgebra::{Rotation3, Vector3};

/// One dynein attachment station: anchors on doublets m (A tubule) and m+1 (B tubule), and the
/// element end nodes defining each filament's section.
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
    /// The sliding measure the motor works on (no stiffness, no reference).
    pub(crate) fn sliding(&self) -> SlidingLink {
        SlidingLink {
            a: self.a,
            b: self.b,
            stiffness: 0.0,
            reference: 0.0,
        }
    }

    /// The four node slots: doublet m's element ends, then doublet m+1's.
    pub fn nodes(&self) -> [usize; 4] {
        self.sliding().nodes()
    }

    /// Current sliding δ (internal units, µm, from the straight reference's separation along
    /// the axis, which is zero for attachment points at the same arc length).
    pub fn slide(&self, x: &[Vector3<f64>], r: &[Rotation3<f64>]) -> f64 {
        self.sliding().sliding(x, r)
    }

    /// Internal force (minus the applied motor force) on the 24 DOFs `[x, φ]` of the four
    /// nodes for the force magnitude `force` (internal units, pN), and its tangent.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        force: f64,
        tangent: Option<&mut SlidingMatrix>,
    ) -> SlidingVector {
        self.sliding().generalized(x, r, |_| (-force, 0.0), tangent)
    }
}

#[cfg(test)]
mod tests {
    use super::super::sliding::testing::{deformed_state, tangent_error};
    use super::*;

    fn state() -> (Vec<Vector3<f64>>, Vec<Rotation3<f64>>, DyneinPair) {
        let (x, r) = deformed_state();
        let d = DyneinPair {
            a: Anchor::between(0, 1, 0.3),
            b: Anchor::between(2, 3, 0.3),
            pair: 0,
            arc_length: 0.1,
            tributary_length: 0.0875,
        };
        (x, r, d)
    }

    #[test]
    fn tangent_matches_finite_differences() {
        let (mut x, mut r, d) = state();
        let (worst, scale) = tangent_error(&mut x, &mut r, |x, r, k| d.evaluate(x, r, 1.7, k));
        assert!(worst < 1e-6 * scale, "tangent error {worst:e} of {scale:e}");
    }

    /// Spring and motor on the same anchors evaluated at once (as the structure does) equal
    /// the sum of the two, force and tangent.
    #[test]
    fn spring_and_motor_together_equal_their_sum() {
        let (x, r, d) = state();
        let link = SlidingLink {
            stiffness: 2e3,
            reference: -0.01,
            ..d.sliding()
        };
        let (mut k1, mut k2, mut k12) = (
            SlidingMatrix::zeros(),
            SlidingMatrix::zeros(),
            SlidingMatrix::zeros(),
        );
        let f1 = link.evaluate(&x, &r, Some(&mut k1));
        let f2 = d.evaluate(&x, &r, 1.7, Some(&mut k2));
        let f12 = link.generalized(&x, &r, |delta| (2e3 * delta - 1.7, 2e3), Some(&mut k12));
        assert!((f12 - f1 - f2).amax() < 1e-12 * f1.amax());
        assert!((k12 - k1 - k2).amax() < 1e-12 * k1.amax());
    }

    /// The motor is internal: its forces sum to zero and their moments (forces about the
    /// origin plus the applied couples) cancel; it does work `F Δδ`.
    #[test]
    fn motor_conserves_momentum_and_works_on_the_sliding() {
        let (x, r, d) = state();
        let force = 1.7;
        let f = -d.evaluate(&x, &r, force, None); // applied generalized force
        let nodes = d.nodes();
        let (mut total, mut moment) = (Vector3::zeros(), Vector3::zeros());
        for (p, n) in nodes.iter().enumerate() {
            let fp: Vector3<f64> = f.fixed_rows::<3>(6 * p).into();
            let mp: Vector3<f64> = f.fixed_rows::<3>(6 * p + 3).into();
            total += fp;
            moment += x[*n].cross(&fp) + mp;
        }
        assert!(total.norm() < 1e-12 * force, "net force {total}");
        assert!(moment.norm() < 1e-12 * force, "net moment {moment}");
        // virtual work of a small motion = F dδ
        let mut x2 = x.clone();
        let dx = Vector3::new(1e-7, -2e-7, 0.5e-7);
        x2[3] += dx;
        let work = f.fixed_rows::<3>(18).dot(&dx);
        let dslide = d.slide(&x2, &r) - d.slide(&x, &r);
        assert!(
            (work - force * dslide).abs() < 1e-6 * work.abs(),
            "{work} vs {}",
            force * dslide
        );
    }
}
