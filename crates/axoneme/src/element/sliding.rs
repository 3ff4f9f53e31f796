//! Sliding (shear) link between two adjacent filaments: the nexin link's resistance to
//! longitudinal shearing (Section 3.1.2, measured as 2 pN/nm "when an axoneme is subject to
//! longitudinal shearing").
//!
//! The sliding of attachment point `p_b` on filament m+1 relative to `p_a` on filament m is the
//! projection of their separation on the common axis `t` of the two cross-sections at the
//! station, `δ = (p_b - p_a)·t - δ₀`, with `t = (t_a + t_b)/|t_a + t_b|` and `t_a` the
//! section axis `R e₁` interpolated between the element's end triads with the anchor weights
//! (the same C⁰ interpolation as the positions). The energy is `½ k δ²`. In small motion of a
//! straight pair `δ = (u_b - u_a) + (y_b - y_a) θ`, the slip relative to the rotated cross
//! section, which couples sliding to bending (rigid links give the sliding-filament
//! composite). Interpolating the section rotation, not using the element chord, keeps the
//! constraint consistent with the linear displacement field (a chord tangent locks bending when
//! several links sit in one element). The link carries no axial load of its own and is
//! invariant under rigid motion. The tangent is exact, its spin-spin part `k δ d·∇²t` in closed
//! form too.

use super::{Anchor, anchor_nodes, anchor_weights, unit_and_projector};
use crate::rotation::skew;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

/// Local force vector of the sliding link: 4 nodes × (3 translations, 3 spins).
pub type SlidingVector = SVector<f64, 24>;
/// Local tangent of the sliding link.
pub type SlidingMatrix = SMatrix<f64, 24, 24>;

/// A sliding link; the anchors' nodes are the frame nodes at the ends of the beam elements
/// carrying them.
#[derive(Debug, Clone, PartialEq)]
pub struct SlidingLink {
    /// Attachment on filament m.
    pub a: Anchor,
    /// Attachment on filament m+1.
    pub b: Anchor,
    /// Sliding stiffness (internal units, pN/µm).
    pub stiffness: f64,
    /// Reference sliding δ₀ (µm).
    pub reference: f64,
}

struct Geometry {
    d: Vector3<f64>,
    t: Vector3<f64>,
    /// ∂t/∂φ_p for the four nodes.
    dt: [Matrix3<f64>; 4],
    /// Section axes `e_p = R_p e₁` of the four nodes.
    e: [Vector3<f64>; 4],
    /// Per side (a, b): `u = Σ w e`, its unit vector and projector.
    sides: [(Vector3<f64>, Vector3<f64>, Matrix3<f64>); 2],
    /// `s = t_a + t_b` and the projector of `t = s/|s|`.
    s: Vector3<f64>,
    pg: Matrix3<f64>,
}

impl SlidingLink {
    /// The four node slots: filament m's element ends, then filament m+1's.
    pub fn nodes(&self) -> [usize; 4] {
        anchor_nodes(&self.a, &self.b)
    }

    fn weights(&self) -> [f64; 4] {
        anchor_weights(&self.a, &self.b)
    }

    fn geometry(&self, x: &[Vector3<f64>], r: &[Rotation3<f64>]) -> Geometry {
        let nodes = self.nodes();
        let w = self.weights();
        let pa = x[nodes[0]] * w[0] + x[nodes[1]] * w[1];
        let pb = x[nodes[2]] * w[2] + x[nodes[3]] * w[3];
        let e: [Vector3<f64>; 4] = std::array::from_fn(|p| r[nodes[p]] * Vector3::x());
        let ua = e[0] * w[0] + e[1] * w[1];
        let ub = e[2] * w[2] + e[3] * w[3];
        let (ta, pra) = unit_and_projector(ua);
        let (tb, prb) = unit_and_projector(ub);
        let sv = ta + tb;
        let (t, prg) = unit_and_projector(sv);
        let dt = std::array::from_fn(|p| {
            let side = if p < 2 { prg * pra } else { prg * prb };
            side * skew(&e[p]) * (-w[p])
        });
        Geometry {
            d: pb - pa,
            t,
            dt,
            e,
            sides: [(ua, ta, pra), (ub, tb, prb)],
            s: sv,
            pg: prg,
        }
    }

    /// `∂G_p/∂φ_q` for the spin gradients `G_p = (∂t/∂φ_p)ᵀ d = w_p e_p × v_p` at fixed
    /// separation `d`, `v_p = P_side(p) P_g d` (`P = (I - t tᵀ)/|u|` the derivative of a unit
    /// vector `t = u/|u|`; `u_a = Σ w e` of each side, `s = t_a + t_b`, `t = s/|s|`). With
    /// `δe_q = -[e_q]ₓ δφ_q` and `δ(P y) = M(u, y) δu`,
    /// `M = -(1/|u|) ((t·y) P + t yᵀ P + (P y) tᵀ)`:
    /// `δv_a = M(u_a, P_g d) δu_a + P_a M(s, d) δs`, `δs = P_a δu_a + P_b δu_b`, and
    /// `∂G_p/∂φ_q = w_p [e_p]ₓ ∂v_p/∂φ_q + δ_pq w_p [v_p]ₓ [e_p]ₓ`.
    fn spin_hessian(&self, geo: &Geometry) -> [[Matrix3<f64>; 4]; 4] {
        let w = self.weights();
        let (e, d) = (&geo.e, &geo.d);
        let [(ua, ta, pa), (ub, tb, pb)] = &geo.sides;
        let (sv, tg, pg) = (&geo.s, &geo.t, &geo.pg);
        let m = |u: &Vector3<f64>, t: &Vector3<f64>, p: &Matrix3<f64>, y: &Vector3<f64>| {
            let py = p * y;
            -(p * t.dot(y) + t * (y.transpose() * p) + py * t.transpose()) / u.norm()
        };
        let yg = pg * d;
        let ms = m(sv, tg, pg, d);
        let sides = [(pa, m(ua, ta, pa, &yg)), (pb, m(ub, tb, pb, &yg))];
        let v = [pa * yg, pb * yg];
        // ∂u_side/∂φ_q
        let du: [Matrix3<f64>; 4] = std::array::from_fn(|q| skew(&e[q]) * -w[q]);
        let side = |p: usize| usize::from(p >= 2);
        // dv[i][q] = ∂v_i/∂φ_q for the two sides i
        let dv: [[Matrix3<f64>; 4]; 2] = std::array::from_fn(|i| {
            let (pi, mi) = &sides[i];
            let through_s = [*pi * ms * *pa, *pi * ms * *pb];
            std::array::from_fn(|q| {
                let mut dvq = through_s[side(q)] * du[q];
                if side(q) == i {
                    dvq += mi * du[q];
                }
                dvq
            })
        });
        std::array::from_fn(|p| {
            let ep = skew(&e[p]) * w[p];
            std::array::from_fn(|q| {
                let mut hpq = ep * dv[side(p)][q];
                if p == q {
                    hpq += skew(&v[side(p)]) * skew(&e[p]) * w[p];
                }
                hpq
            })
        })
    }

    /// Current sliding `δ` (µm).
    pub fn sliding(&self, x: &[Vector3<f64>], r: &[Rotation3<f64>]) -> f64 {
        let g = self.geometry(x, r);
        g.d.dot(&g.t) - self.reference
    }

    /// Internal force and tangent on the 24 local DOFs `[x, φ]` of the four nodes.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        tangent: Option<&mut SlidingMatrix>,
    ) -> SlidingVector {
        let k = self.stiffness;
        self.generalized(x, r, |delta| (k * delta, k), tangent)
    }

    /// Internal force `σ ∇δ` and tangent `κ ∇δ ∇δᵀ + σ ∇²δ` of an element whose energy
    /// depends on the sliding δ alone, with `(σ, κ) = law(δ - δ₀)` its first and second
    /// derivatives: the spring (`σ = kδ`, `κ = k`), the dynein motor of prescribed force `F`
    /// (`E = -F δ`: `σ = -F`, `κ = 0`; its pair of forces `±F t` and the couple that balances
    /// their moment conserve angular momentum), or both at one station (`σ = kδ - F`).
    pub fn generalized(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        law: impl Fn(f64) -> (f64, f64),
        tangent: Option<&mut SlidingMatrix>,
    ) -> SlidingVector {
        let geo = self.geometry(x, r);
        let (sigma, kappa) = law(geo.d.dot(&geo.t) - self.reference);
        let w = self.weights();
        let s = [-w[0], -w[1], w[2], w[3]];
        // gradient of δ: translations s_p t, spins (∂t/∂φ_p)ᵀ d
        let mut g = SlidingVector::zeros();
        for (p, sp) in s.iter().enumerate() {
            g.fixed_rows_mut::<3>(6 * p).copy_from(&(geo.t * *sp));
            g.fixed_rows_mut::<3>(6 * p + 3)
                .copy_from(&(geo.dt[p].transpose() * geo.d));
        }
        if let Some(kk) = tangent {
            *kk = g * g.transpose() * kappa;
            // first-order geometric part: ∂(s_p t)/∂φ_q and its transpose
            for (p, sp) in s.iter().enumerate() {
                for q in 0..4 {
                    let blk = geo.dt[q] * (sp * sigma);
                    let mut v = kk.fixed_view_mut::<3, 3>(6 * p, 6 * q + 3);
                    v += blk;
                    let mut vt = kk.fixed_view_mut::<3, 3>(6 * q + 3, 6 * p);
                    vt += blk.transpose();
                }
            }
            // spin-spin block σ ∂G_p/∂φ_q of the spin gradient G_p = w_p e_p × v_p, with
            // v_p = P_side P_g d, in closed form (see `spin_hessian`)
            let h = self.spin_hessian(&geo);
            for (p, row) in h.iter().enumerate() {
                for (q, hpq) in row.iter().enumerate() {
                    let mut v = kk.fixed_view_mut::<3, 3>(6 * p + 3, 6 * q + 3);
                    v += hpq * sigma;
                }
            }
        }
        g * sigma
    }
}

/// Shared by the tests of the sliding link and of the dynein motor.
#[cfg(test)]
pub(crate) mod testing {
    use super::*;
    use crate::rotation::exp;

    /// Four frame nodes of two deformed, rotated filament elements (internal units).
    pub(crate) fn deformed_state() -> (Vec<Vector3<f64>>, Vec<Rotation3<f64>>) {
        let x = vec![
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(0.35, 0.01, -0.02),
            Vector3::new(0.01, 0.058, 0.003),
            Vector3::new(0.36, 0.07, -0.01),
        ];
        let r = [0.1, -0.2, 0.15, 0.3]
            .iter()
            .map(|a| exp(&Vector3::new(0.5 * a, -a, 0.7 * a)))
            .collect();
        (x, r)
    }

    /// Largest difference between the analytic tangent of `eval` at `(x, r)` and central
    /// differences of its force over the 24 DOFs (spins as spatial rotation vectors), and the
    /// largest tangent entry.
    pub(crate) fn tangent_error(
        x: &mut [Vector3<f64>],
        r: &mut [Rotation3<f64>],
        eval: impl Fn(&[Vector3<f64>], &[Rotation3<f64>], Option<&mut SlidingMatrix>) -> SlidingVector,
    ) -> (f64, f64) {
        let mut k = SlidingMatrix::zeros();
        eval(x, r, Some(&mut k));
        let h = 1e-6;
        let mut worst: f64 = 0.0;
        for col in 0..24 {
            let (node, c) = (col / 6, col % 6);
            let mut fd = [SlidingVector::zeros(), SlidingVector::zeros()];
            for (i, sign) in [1.0, -1.0].iter().enumerate() {
                let (x0, r0) = (x[node], r[node]);
                if c < 3 {
                    x[node][c] += sign * h;
                } else {
                    let mut w = Vector3::zeros();
                    w[c - 3] = sign * h;
                    r[node] = exp(&w) * r0;
                }
                fd[i] = eval(x, r, None);
                x[node] = x0;
                r[node] = r0;
            }
            worst = worst.max(((fd[0] - fd[1]) / (2.0 * h) - k.column(col)).amax());
        }
        (worst, k.amax())
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{deformed_state, tangent_error};
    use super::*;

    /// Analytic tangent against central differences of the force, at a deformed state.
    #[test]
    fn tangent_matches_finite_differences() {
        let (mut x, mut r) = deformed_state();
        let link = SlidingLink {
            a: Anchor::between(0, 1, 0.3),
            b: Anchor::between(2, 3, 0.3),
            stiffness: 2e3,
            reference: -0.01,
        };
        let (worst, scale) = tangent_error(&mut x, &mut r, |x, r, k| link.evaluate(x, r, k));
        assert!(worst < 1e-6 * scale, "tangent error {worst:e} of {scale:e}");
    }
}
