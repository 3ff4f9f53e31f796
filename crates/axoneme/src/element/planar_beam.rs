//! The planar total-Lagrangian Timoshenko beam of Appendix A (Felippa), transcribed exactly.
//!
//! Two nodes, three DOFs each (`u, v, γ`: two translations in the x-y plane and the
//! cross-section rotation about z), C⁰ linear interpolation and one-point (midpoint) integration.
//! With `ω = γ_m + φ` the midpoint section angle (`φ` the reference chord angle, `γ_m` the mean
//! nodal section rotation), `c = cos ω`, `s = sin ω` and `Δx` the deformed chord, the strains are
//!
//! * axial `e = Δx·(c, s)/L₀ - 1 = L cos(γ - ψ)/L₀ - 1`, with `a₁ = 1 + e`,
//! * shear distortion `θ = Δx·(-s, c)/L₀ = L sin(ψ - γ)/L₀`,
//! * curvature `κ = (γ_j - γ_i)/L₀`,
//!
//! and the stress resultants `V_T = EA e`, `V_N = GA θ`, `M_B = EI κ`. The internal force is
//! `L₀ Bᵀ σ`; the tangent is `K_M + K_G` with `K_M = K_M^a + K_M^b + K_M^s` and
//! `K_G = K_GN + K_GV` as printed in Appendix A (the second row of `K_GV` is garbled in the
//! text copy of the paper; it is completed by the stated symmetry, and the whole tangent is
//! checked against finite differences of the internal force). Reference strains are
//! subtracted so a curved reference configuration is stress free.

use super::{LocalMatrix, LocalVector};
use nalgebra::{Rotation3, SMatrix, SVector, Vector3};

/// 6 × 6 matrix of the planar element.
pub type Matrix6 = SMatrix<f64, 6, 6>;
/// 6-vector of the planar element.
pub type Vector6 = SVector<f64, 6>;

/// Section rigidities of a beam, internal units (pN, pN·µm²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamRigidities {
    /// Axial rigidity EA.
    pub ea: f64,
    /// Effective shear rigidity GA about both transverse axes (after the residual bending
    /// flexibility correction).
    pub ga: f64,
    /// Torsional rigidity GJ.
    pub gj: f64,
    /// Bending rigidity EI (isotropic section).
    pub ei: f64,
}

/// Planar angle of a rotation about z.
pub fn planar_angle(r: &Rotation3<f64>) -> f64 {
    let m = r.matrix();
    m[(1, 0)].atan2(m[(0, 0)])
}

/// Strains and geometry of the planar element at the midpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarStrains {
    /// Axial strain `e` (minus reference).
    pub axial: f64,
    /// Shear distortion `θ` (minus reference).
    pub shear: f64,
    /// Curvature `κ` (minus reference), 1/µm.
    pub curvature: f64,
    /// `cos ω`.
    pub c: f64,
    /// `sin ω`.
    pub s: f64,
    /// `a₁ = 1 + e` (total).
    pub a1: f64,
    /// Total shear distortion (used in the B matrix).
    pub theta: f64,
}

/// The planar TL Timoshenko beam element of Appendix A.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarBeam {
    /// Node i and node j (frame nodes; their x, y and z-rotation DOFs are used).
    pub nodes: [usize; 2],
    /// Reference length L₀ (µm).
    pub length: f64,
    /// Section rigidities.
    pub rigidities: BeamRigidities,
    /// Reference offset `φ - (Γ_i0 + Γ_j0)/2` between chord angle and mean section angle.
    angle_offset: f64,
    /// Reference strains `(e₀, θ₀, κ₀)`.
    reference: [f64; 3],
}

impl PlanarBeam {
    /// Element between two frame nodes in their reference state (internal units).
    pub fn new(
        nodes: [usize; 2],
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        rigidities: BeamRigidities,
    ) -> Self {
        let d = x[nodes[1]] - x[nodes[0]];
        let length = (d.x * d.x + d.y * d.y).sqrt();
        let phi = d.y.atan2(d.x);
        let gi = planar_angle(&r[nodes[0]]);
        let dg = planar_angle(&(r[nodes[0]].inverse() * r[nodes[1]]));
        let mut beam = PlanarBeam {
            nodes,
            length,
            rigidities,
            angle_offset: phi - (gi + 0.5 * dg),
            reference: [0.0; 3],
        };
        let s = beam.strains(x, r);
        beam.reference = [s.axial, s.shear, s.curvature];
        beam
    }

    /// Midpoint strains of the current configuration.
    pub fn strains(&self, x: &[Vector3<f64>], r: &[Rotation3<f64>]) -> PlanarStrains {
        let [i, j] = self.nodes;
        let gi = planar_angle(&r[i]);
        let dg = planar_angle(&(r[i].inverse() * r[j]));
        let omega = gi + 0.5 * dg + self.angle_offset;
        let (s, c) = omega.sin_cos();
        let d = x[j] - x[i];
        let l0 = self.length;
        let a1 = (d.x * c + d.y * s) / l0;
        let theta = (-d.x * s + d.y * c) / l0;
        PlanarStrains {
            axial: a1 - 1.0 - self.reference[0],
            shear: theta - self.reference[1],
            curvature: dg / l0 - self.reference[2],
            c,
            s,
            a1,
            theta,
        }
    }

    /// Stress resultants `(V_T, V_N, M_B)` at the midpoint (pN, pN, pN·µm).
    pub fn resultants(&self, st: &PlanarStrains) -> [f64; 3] {
        let k = &self.rigidities;
        [k.ea * st.axial, k.ga * st.shear, k.ei * st.curvature]
    }

    /// Internal force vector `[V_T,i V_N,i M_B,i V_T,j V_N,j M_B,j]` in global x, y, z-moment
    /// components.
    pub fn internal_force(&self, st: &PlanarStrains) -> Vector6 {
        let [nt, nn, mb] = self.resultants(st);
        let (c, s, l0) = (st.c, st.s, self.length);
        let be = Vector6::new(-c, -s, st.theta * l0 / 2.0, c, s, st.theta * l0 / 2.0);
        let bg = Vector6::new(s, -c, -st.a1 * l0 / 2.0, -s, c, -st.a1 * l0 / 2.0);
        let bk = Vector6::new(0.0, 0.0, -1.0, 0.0, 0.0, 1.0);
        be * nt + bg * nn + bk * mb
    }

    /// Material stiffness `K_M = K_M^a + K_M^b + K_M^s` of Appendix A.
    pub fn material_stiffness(&self, st: &PlanarStrains) -> Matrix6 {
        let (c, s, l0, th, a1) = (st.c, st.s, self.length, st.theta, st.a1);
        let k = &self.rigidities;
        let h = l0 / 2.0;
        let ka = Matrix6::from_row_slice(&[
            c * c,
            c * s,
            -c * th * h,
            -c * c,
            -c * s,
            -c * th * h,
            c * s,
            s * s,
            -th * h * s,
            -c * s,
            -s * s,
            -th * h * s,
            -c * th * h,
            -th * h * s,
            th * th * h * h,
            c * th * h,
            th * h * s,
            th * th * h * h,
            -c * c,
            -c * s,
            c * th * h,
            c * c,
            c * s,
            c * th * h,
            -c * s,
            -s * s,
            th * h * s,
            c * s,
            s * s,
            th * h * s,
            -c * th * h,
            -th * h * s,
            th * th * h * h,
            c * th * h,
            th * h * s,
            th * th * h * h,
        ]) * (k.ea / l0);
        let mut kb = Matrix6::zeros();
        kb[(2, 2)] = 1.0;
        kb[(5, 5)] = 1.0;
        kb[(2, 5)] = -1.0;
        kb[(5, 2)] = -1.0;
        let kb = kb * (k.ei / l0);
        let ks = Matrix6::from_row_slice(&[
            s * s,
            -c * s,
            -a1 * h * s,
            -s * s,
            c * s,
            -a1 * h * s,
            -c * s,
            c * c,
            c * a1 * h,
            c * s,
            -c * c,
            c * a1 * h,
            -a1 * h * s,
            c * a1 * h,
            a1 * a1 * h * h,
            a1 * s * h,
            -c * a1 * h,
            a1 * a1 * h * h,
            -s * s,
            c * s,
            a1 * s * h,
            s * s,
            -c * s,
            a1 * s * h,
            c * s,
            -c * c,
            -c * a1 * h,
            -c * s,
            c * c,
            -c * a1 * h,
            -a1 * h * s,
            c * a1 * h,
            a1 * a1 * h * h,
            a1 * s * h,
            -c * a1 * h,
            a1 * a1 * h * h,
        ]) * (k.ga / l0);
        ka + kb + ks
    }

    /// Geometric stiffness `K_G = K_GN + K_GV` of Appendix A, with `V_T,m`, `V_N,m` the midpoint
    /// axial and shear forces.
    pub fn geometric_stiffness(&self, st: &PlanarStrains) -> Matrix6 {
        let [nt, nn, _] = self.resultants(st);
        let (c, s, l0, th, a1) = (st.c, st.s, self.length, st.theta, st.a1);
        let h = l0 / 2.0;
        let kgn = Matrix6::from_row_slice(&[
            0.0,
            0.0,
            s,
            0.0,
            0.0,
            s,
            0.0,
            0.0,
            -c,
            0.0,
            0.0,
            -c,
            s,
            -c,
            -a1 * h,
            -s,
            c,
            -a1 * h,
            0.0,
            0.0,
            -s,
            0.0,
            0.0,
            -s,
            0.0,
            0.0,
            c,
            0.0,
            0.0,
            c,
            s,
            -c,
            -a1 * h,
            -s,
            c,
            -a1 * h,
        ]) * (nt / 2.0);
        let kgv = Matrix6::from_row_slice(&[
            0.0,
            0.0,
            c,
            0.0,
            0.0,
            c,
            0.0,
            0.0,
            s,
            0.0,
            0.0,
            s,
            c,
            s,
            -th * h,
            -c,
            -s,
            -th * h,
            0.0,
            0.0,
            -c,
            0.0,
            0.0,
            -c,
            0.0,
            0.0,
            -s,
            0.0,
            0.0,
            -s,
            c,
            s,
            -th * h,
            -c,
            -s,
            -th * h,
        ]) * (nn / 2.0);
        kgn + kgv
    }

    /// Internal force and tangent on the local DOFs `[x_i, y_i, φz_i, x_j, y_j, φz_j]` embedded
    /// in the 12-slot layout `[x_i(3), φ_i(3), x_j(3), φ_j(3)]` of the 3D beam.
    pub fn evaluate(
        &self,
        x: &[Vector3<f64>],
        r: &[Rotation3<f64>],
        tangent: Option<&mut LocalMatrix>,
    ) -> LocalVector {
        let st = self.strains(x, r);
        let f6 = self.internal_force(&st);
        let map = PLANAR_SLOTS;
        let mut f = LocalVector::zeros();
        for (a, &ga) in map.iter().enumerate() {
            f[ga] = f6[a];
        }
        if let Some(k) = tangent {
            let k6 = self.material_stiffness(&st) + self.geometric_stiffness(&st);
            for (a, &ga) in map.iter().enumerate() {
                for (b, &gb) in map.iter().enumerate() {
                    k[(ga, gb)] = k6[(a, b)];
                }
            }
        }
        f
    }
}

/// Where the planar DOFs `(u_i, v_i, γ_i, u_j, v_j, γ_j)` sit in the 12-slot 3D layout.
pub const PLANAR_SLOTS: [usize; 6] = [0, 1, 5, 6, 7, 11];
