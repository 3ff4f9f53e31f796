//! Newtonian two-layer film over a no-slip wall driven by an oscillating surface shear stress
//! $s(t) = A\sin\omega t$: closed form $u = \mathrm{Im}[U(x)e^{i\omega t}]$ with
//! $U_1 = a\sinh k_1 x$, $U_2 = B\cosh k_2(x-h_1) + C\sinh k_2(x-h_1)$, $k_j^2 = i\omega\rho/\mu_j$,
//! matched by continuity of velocity and traction at the interface. The frequency makes both
//! layers far from quasi-steady (penetration depths 4 um and 40 um against 7 um + 28 um).

mod common;

use common::orders;
use metachron_asl::{AslParameters, GridParameters, Simulation, TopBoundary, VectorField};
use rustfft::num_complex::Complex64 as C;

struct Film {
    h1: f64,
    k1: C,
    k2: C,
    a: C,
    b: C,
    c: C,
}

impl Film {
    fn new(h1: f64, h2: f64, mu1: f64, mu2: f64, rho: f64, omega: f64, amp: f64) -> Self {
        let i = C::new(0.0, 1.0);
        let k1 = (i * omega * rho / mu1).sqrt();
        let k2 = (i * omega * rho / mu2).sqrt();
        let s1 = (k1 * h1).sinh();
        let c1 = (k1 * h1).cosh();
        let a = C::new(amp, 0.0)
            / (mu2 * k2 * s1 * (k2 * h2).sinh() + mu1 * k1 * c1 * (k2 * h2).cosh());
        let b = a * s1;
        let c = mu1 * k1 * a * c1 / (mu2 * k2);
        Self {
            h1,
            k1,
            k2,
            a,
            b,
            c,
        }
    }
    fn amplitude(&self, x: f64) -> C {
        if x <= self.h1 {
            self.a * (self.k1 * x).sinh()
        } else {
            let s = x - self.h1;
            self.b * (self.k2 * s).cosh() + self.c * (self.k2 * s).sinh()
        }
    }
    fn velocity(&self, x: f64, omega_t: f64) -> f64 {
        (self.amplitude(x) * C::new(0.0, omega_t).exp()).im
    }
}

#[test]
fn oscillating_shear_film_matches_closed_form_at_second_order() {
    let amp = 0.05; // Pa
    let (mu1, mu2, rho) = (1e-3, 0.1, 1010.0);
    let (h1, h2) = (7e-6, 28e-6);
    let omega = 2.0 * mu2 / (rho * 40e-6f64.powi(2));
    let period = 2.0 * std::f64::consts::PI / omega;
    let film = Film::new(h1, h2, mu1, mu2, rho, omega, amp);
    let quasi_steady = amp * (h1 / mu1 + h2 / mu2);
    let surface = film.amplitude(h1 + h2);
    println!(
        "omega {omega:e} rad/s; |U(H)| {:e} vs quasi-steady {quasi_steady:e}",
        surface.norm()
    );
    assert!((surface - quasi_steady).norm() > 0.3 * quasi_steady);

    let mut errors = Vec::new();
    for n in [4usize, 8, 16] {
        let mut p = AslParameters::paper(TopBoundary::AirShear {
            amplitude: [amp, 0.0],
            period,
        });
        p.maxwell = None;
        p.pcl_viscosity = mu1;
        p.mucus_viscosity = mu2;
        p.density = rho;
        p.grid = GridParameters {
            pcl_thickness: h1,
            mucus_thickness: h2,
            pcl_cells: 2 * n,
            mucus_cells: 8 * n,
            ny: 2,
            nz: 2,
            length_y: 2e-6,
            length_z: 2e-6,
        };
        let mut sim = Simulation::new(p).unwrap();
        let g = sim.model().grid().clone();
        let mut v = VectorField::zeros(&g);
        v.y.fill_with(|i, _, _| film.velocity(g.x_centre(i), 0.0));
        sim.model_mut().set_velocity(&v);
        let steps = 40 * n;
        let dt = period / steps as f64;
        for _ in 0..steps {
            sim.step(dt).unwrap();
        }
        let wt = omega * sim.time();
        let u = &sim.model().velocity().y;
        let err = (0..g.nx())
            .map(|i| (u.get(i, 0, 1) - film.velocity(g.x_centre(i), wt)).abs())
            .fold(0.0, f64::max)
            / surface.norm();
        errors.push(err);
    }
    let p = orders(&errors);
    println!("relative max errors {errors:?}, observed orders {p:?}");
    assert!(errors[2] < 1e-3, "relative error {:e}", errors[2]);
    for q in p {
        assert!(q > 1.85 && q < 2.3, "observed order {q}");
    }
}
