//! The 3D large-deflection total-Lagrangian Timoshenko beam, derived consistently from the
//! planar element of Appendix A.
//!
//! Two nodes, six DOFs each (eq. 5): the position and the spatial spin of the cross-section
//! triad, updated multiplicatively (`R <- exp(Δφ) R`) so finite rotations are exact. As in
//! Appendix A the displacement interpolation is C⁰ linear and the strains are evaluated once, at
//! the midpoint, in the midpoint triad `R_m = R_i exp(ψ/2)` with `ψ = log(R_iᵀ R_j)`:
//!
//! * force strains `Γ = R_mᵀ (x_j - x_i)/L₀ - Γ₀` — components `(e, θ_N, θ_B)`: the axial
//!   strain and the two shear distortions;
//! * moment strains `K = ψ/L₀ - K₀` — twist and the two curvatures,
//!
//! with resultants `N = diag(EA, GA, GA) Γ` and `M = diag(GJ, EI, EI) K` (eq. 6). For motion in
//! the x-y plane `R_m` is the rotation by `ω`, `Γ = (e, θ, 0)` and `K = (0, 0, κ)`: the planar
//! strains of Appendix A, so both elements have the same internal force and tangent on in-plane
//! states (tested). The first variation
//! `δΓ = R_mᵀ (δx_j - δx_i + (x_j - x_i)~ δφ_m)/L₀`, `δK = J_L⁻¹(ψ) R_iᵀ (δφ_j - δφ_i)/L₀`,
//! `δφ_m = δφ_i + ½ R_i J_L(ψ/2) J_L⁻¹(ψ) R_iᵀ (δφ_j - δφ_i)` is exact, hence the internal
//! force `L₀ Bᵀ σ` is exactly the gradient of the strain energy and invariant under rigid motion.
//! The tangent (eqs. 8-9) is `K_m + K_G`: the material part `K_m = L₀ Bᵀ C B` in closed form;
//! the geometric part (the stress-fixed derivative of `L₀ Bᵀ σ`) as `K_G = J - K_m`, with `J`
//! the central-difference Jacobian of the exact internal force in element-local coordinates
//! (relative accuracy about 1e-9, so Newton stays quadratic to that level). Only its three
//! φ_i columns are differenced: the x_j columns are `K_m` plus the closed-form derivative of
//! B's `[d]ₓ` terms, the others follow from translation and rotation invariance. On in-plane states
//! both parts agree with Appendix A's `K_M` and `K_G` (tested).

use super::planar_beam::BeamRigidities;
use super::{LocalMatrix, LocalVector};
use crate::rotation::{exp, left_jacobian, left_jacobian_inv, log, skew};
use nalgebra::{Matrix3, Rotation3, SMatrix, Vector3};

type Matrix6x12 = SMatrix<f64, 6, 12>;

/// Strains, stresses and the strain-displacement matrix at the midpoint.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamState {
    /// Force strains `Γ - Γ₀` (axial, shear N, shear B), dimensionless.
    pub force_strain: Vector3<f64>,
    /// Moment strains `K - K₀` (twist, curvature N, curvature B), 1/µm.
    pub moment_strain: Vector3<f64>,
    /// Material force resultants `(V_T, V_N, V_B)` (pN).
    pub force: Vector3<f64>,
    /// Material moment resultants `(M_T, M_N, M_B)` (pN·µm).
    pub moment: Vector3<f64>,
    /// Strain-displacement matrix `B` (6 × 12).
    b: Matrix6x12,
    /// Midpoint triad `R_m`.
    rm: Matrix3<f64>,
    /// `δφ_m = (I - P) δφ_i + P δφ_j`.
    p: Matrix3<f64>,
}

/// The 3D TL Timoshenko beam element.
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    /// Node i and node j (frame nodes).
    pub nodes: [usize; 2],
    /// Reference length L₀ (µm).
    pub length: f64,
    /// Section rigidities.
    pub rigidities: BeamRigidities,
    reference_force_strain: Vector3<f64>,
    reference_moment_strain: Vector3<f64>,
}

impl Beam {
    /// Element between two frame nodes in their reference state (internal units). The node
    /// triads' first axis should be the beam axis (`T` of the Frenet triad, eq. 2).
    pub fn new(
        nodes: [usize; 2],
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        rigidities: BeamRigidities,
    ) -> Self {
        let length = (x[nodes[1]] - x[nodes[0]]).norm();
        let mut beam = Beam {
            nodes,
            length,
            rigidities,
            reference_force_strain: Vector3::zeros(),
            reference_moment_strain: Vector3::zeros(),
        };
        let (g, k) = beam.raw_strains(&x[nodes[0]], &r[nodes[0]], &x[nodes[1]], &r[nodes[1]]);
        beam.reference_force_strain = g;
        beam.reference_moment_strain = k;
        beam
    }

    fn raw_strains(
        &self,
        xi: &Vector3<f64>,
        ri: &Rotation3<f64>,
        xj: &Vector3<f64>,
        rj: &Rotation3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let psi = log(&(ri.inverse() * rj));
        let rm = ri * exp(&(psi * 0.5));
        (rm.inverse() * (xj - xi) / self.length, psi / self.length)
    }

    /// Midpoint strains, resultants and `B` for nodal states `(x_i, R_i, x_j, R_j)`.
    pub fn state(
        &self,
        xi: &Vector3<f64>,
        ri: &Rotation3<f64>,
        xj: &Vector3<f64>,
        rj: &Rotation3<f64>,
    ) -> BeamState {
        let l0 = self.length;
        let psi = log(&(ri.inverse() * rj));
        let rm = ri * exp(&(psi * 0.5));
        let d = xj - xi;
        let force_strain = rm.inverse() * d / l0 - self.reference_force_strain;
        let moment_strain = psi / l0 - self.reference_moment_strain;
        let k = &self.rigidities;
        let force = Vector3::new(
            k.ea * force_strain.x,
            k.ga * force_strain.y,
            k.ga * force_strain.z,
        );
        let moment = Vector3::new(
            k.gj * moment_strain.x,
            k.ei * moment_strain.y,
            k.ei * moment_strain.z,
        );
        let jinv = left_jacobian_inv(&psi);
        let rim = ri.matrix();
        let p = rim * (left_jacobian(&(psi * 0.5)) * jinv) * 0.5 * rim.transpose();
        let rmt = rm.matrix().transpose() / l0;
        let dt = skew(&d);
        let mut b = Matrix6x12::zeros();
        b.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-rmt));
        b.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(rmt * dt * (Matrix3::identity() - p)));
        b.fixed_view_mut::<3, 3>(0, 6).copy_from(&rmt);
        b.fixed_view_mut::<3, 3>(0, 9).copy_from(&(rmt * dt * p));
        let bk = jinv * rim.transpose() / l0;
        b.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-bk));
        b.fixed_view_mut::<3, 3>(3, 9).copy_from(&bk);
        BeamState {
            force_strain,
            moment_strain,
            force,
            moment,
            b,
            rm: *rm.matrix(),
            p,
        }
    }

    fn force_from(&self, st: &BeamState) -> LocalVector {
        let mut sigma = nalgebra::SVector::<f64, 6>::zeros();
        sigma.fixed_rows_mut::<3>(0).copy_from(&st.force);
        sigma.fixed_rows_mut::<3>(3).copy_from(&st.moment);
        st.b.transpose() * sigma * self.length
    }

    /// Material stiffness `K_m = L₀ Bᵀ C B`.
    pub fn material_stiffness(&self, st: &BeamState) -> LocalMatrix {
        let k = &self.rigidities;
        let c =
            nalgebra::SVector::<f64, 6>::from_column_slice(&[k.ea, k.ga, k.ga, k.gj, k.ei, k.ei]);
        let cb = Matrix6x12::from_fn(|r, col| c[r] * st.b[(r, col)]);
        st.b.transpose() * cb * self.length
    }

    fn local_force(&self, x: &[Vector3<f64>; 2], r: &[Rotation3<f64>; 2]) -> LocalVector {
        self.force_from(&self.state(&x[0], &r[0], &x[1], &r[1]))
    }

    /// Internal force, material stiffness and geometric stiffness at nodal states
    /// `(x_i, R_i, x_j, R_j)`: returns `(f, K_m, K_G)`.
    pub fn tangent_split(
        &self,
        x: [Vector3<f64>; 2],
        r: [Rotation3<f64>; 2],
    ) -> (LocalVector, LocalMatrix, LocalMatrix) {
        let st = self.state(&x[0], &r[0], &x[1], &r[1]);
        let f = self.force_from(&st);
        let km = self.material_stiffness(&st);
        // Only the φ_i columns are differenced, in element-local coordinates (x_i at the
        // origin, no cancellation against the absolute coordinates). The force depends on
        // d = x_j - x_i alone, and only through the strains and the `[d]ₓ` of B's force rows:
        // `J_xj = K_m,xj + [0; (I - P)ᵀ [n]ₓ; 0; Pᵀ [n]ₓ]` with `n = R_m N` the spatial force,
        // and `J_xi = -J_xj`. It turns with a rigid rotation δφ of the element, so
        // `J_xj (δφ × d) + J_φi δφ + J_φj δφ = δφ × f` (block by block) gives the φ_j columns.
        let d = x[1] - x[0];
        let x = [Vector3::zeros(), d];
        let hr = 1e-6;
        let mut jac = LocalMatrix::zeros();
        for c in 0..3 {
            let mut fp = LocalVector::zeros();
            let mut fm = LocalVector::zeros();
            for (sign, out) in [(1.0, &mut fp), (-1.0, &mut fm)] {
                let mut rs = r;
                let mut w = Vector3::zeros();
                w[c] = sign * hr;
                rs[0] = exp(&w) * rs[0];
                *out = self.local_force(&x, &rs);
            }
            jac.set_column(3 + c, &((fp - fm) / (2.0 * hr)));
        }
        let sn = skew(&(st.rm * st.force));
        let mut j_xj = km.fixed_view::<12, 3>(0, 6).into_owned();
        {
            let mut rows = j_xj.fixed_view_mut::<3, 3>(3, 0);
            rows += (Matrix3::identity() - st.p).transpose() * sn;
        }
        {
            let mut rows = j_xj.fixed_view_mut::<3, 3>(9, 0);
            rows += st.p.transpose() * sn;
        }
        jac.fixed_view_mut::<12, 3>(0, 6).copy_from(&j_xj);
        let j_phi_i = jac.fixed_view::<12, 3>(0, 3).into_owned();
        jac.fixed_view_mut::<12, 3>(0, 0).copy_from(&(-j_xj));
        let mut j_phi_j = j_xj * skew(&d) - j_phi_i;
        for b in 0..4 {
            let mut blk = j_phi_j.fixed_view_mut::<3, 3>(3 * b, 0);
            blk -= skew(&f.fixed_rows::<3>(3 * b).into_owned());
        }
        jac.fixed_view_mut::<12, 3>(0, 9).copy_from(&j_phi_j);
        let kg = jac - km;
        (f, km, kg)
    }

    /// Internal force and tangent `K_m + K_G` on `[x_i(3), φ_i(3), x_j(3), φ_j(3)]`.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        tangent: Option<&mut LocalMatrix>,
    ) -> LocalVector {
        let [i, j] = self.nodes;
        match tangent {
            None => self.local_force(&[x[i], x[j]], &[r[i], r[j]]),
            Some(k) => {
                let (f, km, kg) = self.tangent_split([x[i], x[j]], [r[i], r[j]]);
                *k = km + kg;
                f
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tangent `K_m + K_G` is the Jacobian of the force for the multiplicative spin
    /// update, at a stretched, sheared, bent and twisted state, to 1e-6 of the largest entry
    /// of `K_G` (the geometric part alone is small beside `K_m`, so it is checked on its own
    /// scale).
    #[test]
    fn tangent_matches_finite_differences() {
        // internal units; rigidities of about the microtubule's, EA/L and EI/L³ far apart
        let rig = BeamRigidities {
            ea: 2e4,
            ga: 8e3,
            gj: 0.8,
            ei: 1.0,
        };
        let x0 = [Vector3::zeros(), Vector3::new(0.35, 0.0, 0.0)];
        let r0 = [Rotation3::identity(); 2];
        let beam = Beam::new([0, 1], &x0, &r0, rig);
        let x = [
            Vector3::new(0.01, -0.02, 0.005),
            Vector3::new(0.33, 0.08, -0.04),
        ];
        let r = [
            exp(&Vector3::new(0.3, -0.2, 0.25)),
            exp(&Vector3::new(-0.1, 0.4, 0.6)),
        ];
        let (_, km, kg) = beam.tangent_split(x, r);
        let k = km + kg;
        let h = 1e-7;
        let mut worst: f64 = 0.0;
        for col in 0..12 {
            let (node, c) = (col / 6, col % 6);
            let mut fd = [LocalVector::zeros(), LocalVector::zeros()];
            for (i, sign) in [1.0, -1.0].iter().enumerate() {
                let (mut xs, mut rs) = (x, r);
                if c < 3 {
                    xs[node][c] += sign * h;
                } else {
                    let mut w = Vector3::zeros();
                    w[c - 3] = sign * h;
                    rs[node] = exp(&w) * rs[node];
                }
                fd[i] = beam.local_force(&xs, &rs);
            }
            worst = worst.max(((fd[0] - fd[1]) / (2.0 * h) - k.column(col)).amax());
        }
        assert!(
            kg.amax() > 1e-3 * km.amax(),
            "the state is not stressed enough"
        );
        assert!(
            worst < 1e-6 * kg.amax(),
            "tangent error {worst:e}, K_G {:e}, K_m {:e}",
            kg.amax(),
            km.amax()
        );
    }
}
