//! Finite rotations: exponential and logarithm maps of SO(3) and their left Jacobians.
//!
//! Node rotations are updated multiplicatively with spatial spin increments,
//! `R <- exp(Δφ) R`, which is what makes large rotations exact (no small-angle parametrisation).

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// Skew-symmetric matrix `a~` with `a~ b = a × b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Exponential map: rotation of angle `|v|` about `v`.
pub fn exp(v: &Vector3<f64>) -> Rotation3<f64> {
    Rotation3::from_scaled_axis(*v)
}

/// Logarithm map: rotation vector of `r` (angle in `[0, π]`).
///
/// Computed through the unit quaternion, `ψ = 2 atan2(|v|, w) v/|v|`, which is accurate to
/// round-off for small angles (the `acos` of the trace loses half the digits there and can
/// return NaN when round-off pushes the trace above 3).
pub fn log(r: &Rotation3<f64>) -> Vector3<f64> {
    let q = UnitQuaternion::from_rotation_matrix(r);
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let s = v.norm();
    if s < 1e-150 {
        return v * 2.0;
    }
    v * (2.0 * s.atan2(w) / s)
}

/// Left Jacobian `J_L(ψ)`: `exp(ψ + δψ) ≈ exp(J_L δψ) exp(ψ)`.
pub fn left_jacobian(psi: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = psi.norm_squared();
    let w = skew(psi);
    let (a, b) = if t2 < 1e-8 {
        (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    } else {
        let t = t2.sqrt();
        ((1.0 - t.cos()) / t2, (t - t.sin()) / (t2 * t))
    };
    Matrix3::identity() + w * a + w * w * b
}

/// Inverse left Jacobian `J_L(ψ)^{-1}`.
pub fn left_jacobian_inv(psi: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = psi.norm_squared();
    let w = skew(psi);
    let c = if t2 < 1e-8 {
        1.0 / 12.0 + t2 / 720.0
    } else {
        let t = t2.sqrt();
        1.0 / t2 - (1.0 + t.cos()) / (2.0 * t * t.sin())
    };
    Matrix3::identity() - w * 0.5 + w * w * c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobians_are_inverse_and_match_finite_differences() {
        let psi = Vector3::new(0.3, -0.7, 1.1);
        let j = left_jacobian(&psi);
        let ji = left_jacobian_inv(&psi);
        assert!((j * ji - Matrix3::identity()).norm() < 1e-12);
        // log is exact for tiny and near-π angles
        for v in [
            Vector3::new(1e-9, -2e-10, 3e-9),
            Vector3::new(0.0, 0.0, 3.1),
        ] {
            assert!((log(&exp(&v)) - v).norm() < 1e-15 * v.norm().max(1.0) * 10.0);
        }
        let h = 1e-6;
        for k in 0..3 {
            let mut d = Vector3::zeros();
            d[k] = h;
            let dr = exp(&(psi + d)) * exp(&psi).inverse();
            let fd = log(&dr) / h;
            assert!((fd - j.column(k)).norm() < 1e-5);
        }
    }
}
