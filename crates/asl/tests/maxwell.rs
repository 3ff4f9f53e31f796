//! Upper-convected Maxwell stress: start-up of uniform shear and small-amplitude oscillatory
//! shear against closed forms, and LeVeque wave-propagation advection of a smooth profile.

mod common;

use common::orders;
use metachron_asl::{
    CartesianGrid, GridParameters, Limiter, MaxwellParameters, VectorField, ViscoelasticStress,
};
use std::f64::consts::PI;

fn mucus_grid(ny: usize, length_y: f64) -> CartesianGrid {
    CartesianGrid::new(&GridParameters {
        pcl_cells: 0,
        mucus_cells: 4,
        ny,
        nz: 2,
        length_y,
        length_z: 2e-6,
        ..GridParameters::default()
    })
    .unwrap()
}

/// Simple shear $v_y = \dot\gamma x$ on the staggered grid.
fn shear(g: &CartesianGrid, rate: f64, v: &mut VectorField) {
    v.y.fill_with(|i, _, _| rate * g.x_centre(i));
}

#[test]
fn startup_of_uniform_shear_matches_closed_form() {
    let m = MaxwellParameters::default(); // lambda = 3 s, mu_p = 1e-3 Pa s (Section 3.1.6)
    let (lambda, mu_p) = (m.relaxation_time, m.polymer_viscosity);
    let rate = 1.0; // 1/s: Weissenberg number 3, strongly non-linear normal stress
    let t_end = 2.0 * lambda;
    let g = mucus_grid(2, 2e-6);
    let mut v = VectorField::zeros(&g);
    shear(&g, rate, &mut v);
    let mut shear_err = Vec::new();
    let mut n1_err = Vec::new();
    for steps in [25usize, 50, 100, 200] {
        let mut s = ViscoelasticStress::new(&g, m, Limiter::MonotonizedCentral, None).unwrap();
        let dt = t_end / steps as f64;
        for n in 0..steps {
            s.advance(&g, &v, dt, (n + 1) as f64 * dt).unwrap();
        }
        let x = (-t_end / lambda).exp();
        let txy = mu_p * rate * (1.0 - x);
        let n1 = 2.0 * mu_p * lambda * rate * rate * (1.0 - (1.0 + t_end / lambda) * x);
        let mut es: f64 = 0.0;
        let mut en: f64 = 0.0;
        for i in 0..g.nx() {
            let t = s.at(i, 1, 0);
            es = es.max((t[1] - txy).abs() / txy);
            en = en.max((t[3] - t[0] - n1).abs() / n1);
        }
        shear_err.push(es);
        n1_err.push(en);
    }
    let p = orders(&n1_err);
    println!("shear stress rel. errors {shear_err:?}; N1 rel. errors {n1_err:?}, orders {p:?}");
    // The shear stress obeys a linear relaxation that the split step integrates exactly.
    for e in &shear_err {
        assert!(*e < 1e-13, "shear stress error {e:e}");
    }
    assert!(n1_err[3] < 1e-4, "N1 error {:e}", n1_err[3]);
    for q in p {
        assert!((1.9..2.1).contains(&q), "observed order of N1 {q}");
    }
}

#[test]
fn oscillatory_shear_gives_maxwell_moduli() {
    let m = MaxwellParameters {
        relaxation_time: 0.5,
        polymer_viscosity: 1e-3,
    };
    let (lambda, mu_p) = (m.relaxation_time, m.polymer_viscosity);
    let omega = 2.0 * PI; // lambda * omega = pi: between the viscous and elastic limits
    let period = 2.0 * PI / omega;
    let gamma0 = 1e-3;
    let storage = mu_p * lambda * omega * omega / (1.0 + (lambda * omega).powi(2));
    let loss = mu_p * omega / (1.0 + (lambda * omega).powi(2));
    let g = mucus_grid(2, 2e-6);
    let mut v = VectorField::zeros(&g);
    let mut errs = Vec::new();
    for per_period in [25usize, 50, 100] {
        let mut s = ViscoelasticStress::new(&g, m, Limiter::MonotonizedCentral, None).unwrap();
        let dt = period / per_period as f64;
        let settle = 40 * per_period; // 40 periods = 80 relaxation times
        let (mut gs, mut gl) = (0.0, 0.0);
        for n in 0..settle + per_period {
            let t_mid = (n as f64 + 0.5) * dt;
            shear(&g, gamma0 * omega * (omega * t_mid).cos(), &mut v);
            let t = (n + 1) as f64 * dt;
            s.advance(&g, &v, dt, t).unwrap();
            if n >= settle {
                // strain gamma0 sin(wt): tau_xy = gamma0 (G' sin wt + G'' cos wt)
                let txy = s.at(1, 0, 0)[1];
                gs += 2.0 / (gamma0 * per_period as f64) * txy * (omega * t).sin();
                gl += 2.0 / (gamma0 * per_period as f64) * txy * (omega * t).cos();
            }
        }
        errs.push(
            ((gs - storage) / storage)
                .abs()
                .max(((gl - loss) / loss).abs()),
        );
        println!("G' {gs:e} (exact {storage:e}), G'' {gl:e} (exact {loss:e})");
    }
    let p = orders(&errs);
    println!("relative modulus errors {errs:?}, orders {p:?}");
    assert!(errs[2] < 1e-3, "modulus error {:e}", errs[2]);
    for q in p {
        assert!((1.9..2.2).contains(&q), "observed order {q}");
    }
}

#[test]
fn wave_propagation_advects_a_smooth_stress_at_high_resolution() {
    // tau_yy = sin(2 pi s / L) + 2 advected once around the periodic direction s (y, then z)
    // by a uniform velocity, relaxing as exp(-t / lambda).
    let m = MaxwellParameters::default();
    let length = 64e-6;
    let speed = 1e-4;
    let t_end = length / speed;
    for along_z in [false, true] {
        let mut errors = Vec::new();
        for n in [32usize, 64, 128] {
            let g = CartesianGrid::new(&GridParameters {
                pcl_cells: 0,
                mucus_cells: 3,
                ny: if along_z { 2 } else { n },
                nz: if along_z { n } else { 2 },
                length_y: if along_z { 2e-6 } else { length },
                length_z: if along_z { length } else { 2e-6 },
                ..GridParameters::default()
            })
            .unwrap();
            let mut v = VectorField::zeros(&g);
            if along_z {
                v.z.fill(speed);
            } else {
                v.y.fill(speed);
            }
            let mut s = ViscoelasticStress::new(&g, m, Limiter::MonotonizedCentral, None).unwrap();
            let profile = |c: usize| (2.0 * PI * (c as f64 + 0.5) / n as f64).sin() + 2.0;
            s.stress_mut().components[3].fill_with(|_, j, k| profile(if along_z { k } else { j }));
            let steps = 2 * n; // Courant number 0.5
            let dt = t_end / steps as f64;
            for step in 0..steps {
                s.advance(&g, &v, dt, (step + 1) as f64 * dt).unwrap();
            }
            let decay = (-t_end / m.relaxation_time).exp();
            let err: f64 = (0..n)
                .map(|c| {
                    let got = if along_z {
                        s.at(1, 1, c)
                    } else {
                        s.at(1, c, 1)
                    }[3];
                    (got - profile(c) * decay).abs()
                })
                .sum::<f64>()
                / n as f64;
            errors.push(err);
        }
        let p = orders(&errors);
        println!("along z: {along_z}: L1 errors {errors:?}, orders {p:?}");
        assert!(errors[2] < 2e-3, "L1 error {:e}", errors[2]);
        for q in p {
            assert!(q > 1.6, "observed order {q}");
        }
    }
}

#[test]
fn wave_propagation_along_the_depth_follows_the_characteristics() {
    // Variable speed u_x = U sin(pi x / H) (zero on both x-boundaries): characteristics
    // tan(pi x / 2H) = tan(pi x0 / 2H) exp(pi U t / H). tau_yz is carried along them and relaxes
    // (with L = diag(du/dx, 0, 0) the upper-convected terms of tau_yz vanish); its amplitude stays
    // small against the modulus G so that the conformation remains positive definite.
    let m = MaxwellParameters::default();
    let h = 30e-6;
    let u = 1e-4;
    let t_end = 0.2;
    let amplitude = 0.1 * m.modulus();
    let profile = |x: f64| amplitude * (-((x - 0.3 * h) / (0.12 * h)).powi(2)).exp();
    let mut errors = Vec::new();
    for n in [32usize, 64, 128] {
        let g = CartesianGrid::new(&GridParameters {
            pcl_cells: 0,
            mucus_cells: n,
            mucus_thickness: h,
            ny: 2,
            nz: 2,
            length_y: 2e-6,
            length_z: 2e-6,
            ..GridParameters::default()
        })
        .unwrap();
        let mut v = VectorField::zeros(&g);
        v.x.fill_with(|i, _, _| u * (PI * g.x_face(i) / h).sin());
        let mut s = ViscoelasticStress::new(&g, m, Limiter::MonotonizedCentral, None).unwrap();
        s.stress_mut().components[4].fill_with(|i, _, _| profile(g.x_centre(i)));
        let steps = 4 * n;
        let dt = t_end / steps as f64;
        let courant = u * dt / g.dx(0);
        assert!(courant < 0.5);
        for step in 0..steps {
            s.advance(&g, &v, dt, (step + 1) as f64 * dt).unwrap();
        }
        let decay = (-t_end / m.relaxation_time).exp();
        let growth = (PI * u * t_end / h).exp();
        let err: f64 = (0..n)
            .map(|i| {
                let x = g.x_centre(i);
                let x0 = 2.0 * h / PI * ((PI * x / (2.0 * h)).tan() / growth).atan();
                (s.at(i, 1, 1)[4] - profile(x0) * decay).abs() * g.dx(i) / (h * amplitude)
            })
            .sum();
        errors.push(err);
    }
    let p = orders(&errors);
    println!("L1 errors {errors:?}, orders {p:?}");
    assert!(errors[2] < 2e-3, "L1 error {:e}", errors[2]);
    for q in p {
        assert!(q > 1.6, "observed order {q}");
    }
}

#[test]
fn stress_divergence_converges_at_second_order() {
    // Smooth stress on a mucus-only grid against its analytic divergence on the faces (centred
    // differences over two cells: relative error (k h)^2 / 6).
    let (ly, lz, a) = (20e-6, 10e-6, 3.0);
    let (ky, kz) = (2.0 * PI / ly, 2.0 * PI / lz);
    let mut errors = Vec::new();
    for n in [16usize, 32, 64] {
        let g = CartesianGrid::new(&GridParameters {
            pcl_cells: 0,
            mucus_cells: 4,
            ny: n,
            nz: n,
            length_y: ly,
            length_z: lz,
            ..GridParameters::default()
        })
        .unwrap();
        let mut s =
            ViscoelasticStress::new(&g, MaxwellParameters::default(), Limiter::default(), None)
                .unwrap();
        let t = s.stress_mut();
        let at = |i, j, k| g.position::<metachron_asl::Center>(i, j, k);
        t.components[0].fill_with(|i, j, k| a * at(i, j, k)[0]);
        t.components[1].fill_with(|i, j, k| (ky * at(i, j, k)[1]).sin());
        t.components[2].fill_with(|i, j, k| (kz * at(i, j, k)[2]).sin());
        t.components[3].fill_with(|i, j, k| (ky * at(i, j, k)[1]).cos());
        t.components[4].fill_with(|i, j, k| {
            let [_, y, z] = at(i, j, k);
            (ky * y).sin() * (kz * z).sin()
        });
        t.components[5].fill_with(|i, j, k| (kz * at(i, j, k)[2]).cos());
        let mut div = VectorField::zeros(&g);
        s.add_divergence(&g, 1.0, true, &mut div);
        let scale = ky + kz;
        let mut err: f64 = 0.0;
        for j in 0..n {
            for k in 0..n {
                for f in 1..g.nx() {
                    let [_, y, z] = g.position::<metachron_asl::XFace>(f, j, k);
                    let exact = a + ky * (ky * y).cos() + kz * (kz * z).cos();
                    err = err.max((div.x.get(f, j, k) - exact).abs() / scale);
                }
                for i in 0..g.nx() {
                    let [_, y, z] = g.position::<metachron_asl::YFace>(i, j, k);
                    let exact = -ky * (ky * y).sin() + kz * (ky * y).sin() * (kz * z).cos();
                    err = err.max((div.y.get(i, j, k) - exact).abs() / scale);
                    let [_, y, z] = g.position::<metachron_asl::ZFace>(i, j, k);
                    let exact = ky * (ky * y).cos() * (kz * z).sin() - kz * (kz * z).sin();
                    err = err.max((div.z.get(i, j, k) - exact).abs() / scale);
                }
            }
        }
        errors.push(err);
    }
    let p = orders(&errors);
    println!("relative max errors {errors:?}, orders {p:?}");
    assert!(errors[2] < 2.5e-3, "error {:e}", errors[2]);
    for q in p {
        assert!((1.9..2.2).contains(&q), "observed order {q}");
    }
}
