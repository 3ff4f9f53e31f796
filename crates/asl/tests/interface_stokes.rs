//! Steady two-layer Stokes flow *through* the PCL/mucus interface, periodic in y, with the
//! viscosity jump 1e-3 / 0.1 Pa s: the case where the transposed-gradient part of the viscous
//! stress and the gauge commutator matter ($\partial_y v_x \ne 0$ on the interface).
//!
//! Forcing $f_x = F\cos(ky)$ in both layers, no-slip wall at x = 0, flat top (no normal flow,
//! zero shear) at x = H. Stream function $\psi = \Psi(x)\sin(ky)$, $v_x = k\Psi\cos ky$,
//! $v_y = -\Psi'\sin ky$, pressure $p = \mu(\Psi''' - k^2\Psi')/k\,\cos ky$. In each layer
//! $\Psi = a\cosh\xi + b\sinh\xi + c\,\xi\cosh\xi + d\,\xi\sinh\xi + F/(\mu k^3)$, $\xi = k s$ with
//! $s$ the distance from the bottom of the layer; the eight coefficients follow from
//! $\Psi = \Psi' = 0$ at the wall, $\Psi = \Psi'' = 0$ at the top, and at the interface the
//! continuity of $\Psi$, $\Psi'$ (velocity), $\mu(\Psi'' + k^2\Psi)$ (shear traction) and
//! $2\mu k\Psi' - \mu(\Psi''' - k^2\Psi')/k$ (normal traction $\sigma_{xx} - p$), eq. 14.
//!
//! The discrete steady state is reached from rest by Crank-Nicolson steps whose sizes sweep
//! geometrically over the relaxation times of the grid (each sweep damps every mode).

mod common;

use common::orders;
use metachron_asl::{
    AslParameters, BottomBoundary, GridParameters, Simulation, TopBoundary, VectorField, XFace,
    YFace,
};

/// Closed-form solution of the module documentation.
struct InterfaceFlow {
    k: f64,
    h1: f64,
    mu: [f64; 2],
    forcing: f64,
    /// `[a, b, c, d]` of the PCL and of the mucus.
    coefficients: [[f64; 4]; 2],
}

/// Basis values `[f, f_xi, f_xixi, f_xixixi]` of the four functions at `xi` (derivatives in
/// `xi = k s`, so that the 8 x 8 system is well scaled).
fn basis(xi: f64) -> [[f64; 4]; 4] {
    let (c, s) = (xi.cosh(), xi.sinh());
    [
        [c, s, c, s],
        [s, c, s, c],
        [xi * c, c + xi * s, 2.0 * s + xi * c, 3.0 * c + xi * s],
        [xi * s, s + xi * c, 2.0 * c + xi * s, 3.0 * s + xi * c],
    ]
}

fn gauss(mut a: [[f64; 9]; 8]) -> [f64; 8] {
    for col in 0..8 {
        let piv = (col..8)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, piv);
        let pivot_row = a[col];
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / pivot_row[col];
                row.iter_mut()
                    .zip(&pivot_row)
                    .skip(col)
                    .for_each(|(x, p)| *x -= f * p);
            }
        }
    }
    std::array::from_fn(|i| a[i][8] / a[i][i])
}

impl InterfaceFlow {
    fn new(k: f64, h1: f64, h2: f64, mu: [f64; 2], forcing: f64) -> Self {
        let part = mu.map(|m| forcing / (m * k.powi(3)));
        let b0 = basis(0.0);
        let b1 = basis(k * h1);
        let b2 = basis(k * h2);
        // Unknowns 0..4: PCL, 4..8: mucus; last column the right-hand side. Conditions in
        // xi-derivatives: shear traction / k^2 = mu (Psi_xixi + Psi), normal traction / k^2 =
        // mu (3 Psi_xi - Psi_xixixi), both divided by mu_1.
        let shear = |b: &[f64; 4], m: f64| m / mu[0] * (b[2] + b[0]);
        let normal = |b: &[f64; 4], m: f64| m / mu[0] * (3.0 * b[1] - b[3]);
        let mut a = [[0.0; 9]; 8];
        for m in 0..4 {
            a[0][m] = b0[m][0]; // Psi(0) = 0
            a[1][m] = b0[m][1]; // Psi'(0) = 0
            a[2][4 + m] = b2[m][0]; // Psi(H) = 0
            a[3][4 + m] = b2[m][2]; // Psi''(H) = 0
            a[4][m] = b1[m][0]; // Psi continuous
            a[4][4 + m] = -b0[m][0];
            a[5][m] = b1[m][1]; // Psi' continuous
            a[5][4 + m] = -b0[m][1];
            a[6][m] = shear(&b1[m], mu[0]);
            a[6][4 + m] = -shear(&b0[m], mu[1]);
            a[7][m] = normal(&b1[m], mu[0]);
            a[7][4 + m] = -normal(&b0[m], mu[1]);
        }
        a[0][8] = -part[0];
        a[2][8] = -part[1];
        a[4][8] = part[1] - part[0];
        a[6][8] = (mu[1] * part[1] - mu[0] * part[0]) / mu[0];
        let x = gauss(a);
        Self {
            k,
            h1,
            mu,
            forcing,
            coefficients: [[x[0], x[1], x[2], x[3]], [x[4], x[5], x[6], x[7]]],
        }
    }

    /// `[Psi, Psi', Psi'', Psi''']` at depth x.
    fn psi(&self, x: f64) -> [f64; 4] {
        self.psi_in(usize::from(x >= self.h1), x)
    }
    /// The same with the expression of layer `layer` (0 PCL, 1 mucus).
    fn psi_in(&self, layer: usize, x: f64) -> [f64; 4] {
        let s = if layer == 0 { x } else { x - self.h1 };
        let b = basis(self.k * s);
        let c = &self.coefficients[layer];
        let mut out: [f64; 4] = std::array::from_fn(|d| {
            self.k.powi(d as i32) * (0..4).map(|m| c[m] * b[m][d]).sum::<f64>()
        });
        out[0] += self.forcing / (self.mu[layer] * self.k.powi(3));
        out
    }
    fn vx(&self, x: f64, y: f64) -> f64 {
        self.k * self.psi(x)[0] * (self.k * y).cos()
    }
    fn vy(&self, x: f64, y: f64) -> f64 {
        -self.psi(x)[1] * (self.k * y).sin()
    }
    /// Shear traction $\sigma_{xy}$ amplitude (coefficient of $-\sin ky$) on the side `layer`.
    fn shear_traction(&self, layer: usize) -> f64 {
        let p = self.psi_in(layer, self.h1);
        self.mu[layer] * (p[2] + self.k * self.k * p[0])
    }
}

struct Run {
    error: f64,
    traction_error: f64,
    traction_mismatch: f64,
    iterations: usize,
}

fn run(n: usize, flow: &InterfaceFlow, h: [f64; 2], ly: f64, rho: f64) -> Run {
    let mut p = AslParameters::paper(TopBoundary::AirShear {
        amplitude: [0.0, 0.0],
        period: 1.0,
    });
    p.maxwell = None;
    p.mucus_convection = false;
    p.pcl_viscosity = flow.mu[0];
    p.mucus_viscosity = flow.mu[1];
    p.density = rho;
    p.bottom = BottomBoundary::NoSlip;
    p.grid = GridParameters {
        pcl_thickness: h[0],
        mucus_thickness: h[1],
        pcl_cells: n,
        mucus_cells: n,
        ny: 2 * n,
        nz: 1,
        length_y: ly,
        length_z: ly / (2 * n) as f64,
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let mut f = VectorField::zeros(&g);
    f.x.fill_with(|i, j, k| {
        let [_, y, _] = g.position::<XFace>(i, j, k);
        flow.forcing * (flow.k * y).cos()
    });
    sim.model_mut().set_body_force_field(Some(f));
    // Relaxation times from the largest (slowest mode of the PCL) to the smallest (grid scale
    // in the mucus): sweep dt geometrically over them, three times.
    let slow = rho * h[0].max(h[1]).powi(2) / flow.mu[0];
    let fast = rho * (h[0] / n as f64).powi(2) / (8.0 * flow.mu[1]);
    let ratio: f64 = 1.5;
    let sweep = ((slow / fast).ln() / ratio.ln()).ceil() as usize;
    let mut iterations = 0;
    for _ in 0..3 {
        for s in 0..=sweep {
            sim.step(fast * ratio.powi(s as i32)).unwrap();
            iterations = iterations.max(sim.last_interface_iterations());
        }
    }
    let v = sim.model().velocity();
    let scale = (0..=g.nx())
        .map(|i| flow.vx(g.x_face(i), 0.0).abs())
        .fold(0.0, f64::max);
    let mut error: f64 = 0.0;
    for i in 1..g.nx() {
        for j in 0..g.ny() {
            let [x, y, _] = g.position::<XFace>(i, j, 0);
            error = error.max((v.x.get(i, j, 0) - flow.vx(x, y)).abs());
        }
    }
    for i in 0..g.nx() {
        for j in 0..g.ny() {
            let [x, y, _] = g.position::<YFace>(i, j, 0);
            error = error.max((v.y.get(i, j, 0) - flow.vy(x, y)).abs());
        }
    }
    // Interface shear traction on each side, from second-order one-sided differences of v_y
    // (three cells of one layer, extrapolated to the interface) plus dv_x/dy on the face;
    // amplitude of -sin(ky) taken at j = ny/4 (sin = 1).
    let (i0, j) = (g.pcl_cells(), g.ny() / 4);
    let xi = g.interface_depth();
    let one_sided = |cells: [usize; 3]| {
        // Derivative at xi of the quadratic through (x_c, v_y) of the three cells.
        let xs = cells.map(|c| g.x_centre(c));
        let vs = cells.map(|c| v.y.get(c, j, 0));
        let mut d = 0.0;
        for a in 0..3 {
            let (b, c) = ((a + 1) % 3, (a + 2) % 3);
            d += vs[a] * ((xi - xs[b]) + (xi - xs[c])) / ((xs[a] - xs[b]) * (xs[a] - xs[c]));
        }
        d
    };
    let dyvx = (v.x.get(i0, j, 0) - v.x.get(i0, j - 1, 0)) / g.dy();
    // sigma_xy at y = j dy (sin(k y) = 1 there): sigma = -A sin(ky) -> A = -sigma.
    let t_pcl = -flow.mu[0] * (one_sided([i0 - 3, i0 - 2, i0 - 1]) + dyvx);
    let t_mucus = -flow.mu[1] * (one_sided([i0, i0 + 1, i0 + 2]) + dyvx);
    let exact = flow.shear_traction(0);
    Run {
        error: error / scale,
        traction_error: (t_pcl - exact).abs().max((t_mucus - exact).abs()) / exact.abs(),
        traction_mismatch: (t_pcl - t_mucus).abs() / exact.abs(),
        iterations,
    }
}

#[test]
fn flow_through_the_interface_matches_closed_form_at_second_order() {
    let (mu1, mu2, rho) = (1e-3, 0.1, 1010.0);
    let (h1, h2, ly) = (7e-6, 7e-6, 14e-6);
    let k = 2.0 * std::f64::consts::PI / ly;
    let flow = InterfaceFlow::new(k, h1, h2, [mu1, mu2], 1e3);
    // The closed form satisfies its own interface conditions, and the shear-traction jump of
    // the viscous part alone is O(1): dv_y/dx jumps by (mu2/mu1 - 1) times dv_x/dy.
    let (a, b) = (flow.psi_in(0, h1), flow.psi_in(1, h1));
    assert!((a[0] - b[0]).abs() < 1e-9 * a[0].abs() && (a[1] - b[1]).abs() < 1e-9 * a[1].abs());
    assert!(
        (flow.shear_traction(0) - flow.shear_traction(1)).abs()
            < 1e-9 * flow.shear_traction(0).abs()
    );
    let dyvx = k * k * a[0];
    println!(
        "interface: k^2 Psi = {dyvx:e}, Psi''(PCL) = {:e}, Psi''(mucus) = {:e}",
        a[2], b[2]
    );
    let without = (mu1 * a[2] - mu2 * b[2]).abs();
    assert!(without > 0.5 * flow.shear_traction(0).abs(), "{without:e}");

    let mut errors = Vec::new();
    let mut tractions = Vec::new();
    let mut mismatches = Vec::new();
    for n in [16usize, 32, 64] {
        let r = run(n, &flow, [h1, h2], ly, rho);
        println!(
            "n {n}: max error / max |v_x| {:.3e}, traction error {:.3e}, traction mismatch {:.3e}, GMRES iterations {}",
            r.error, r.traction_error, r.traction_mismatch, r.iterations
        );
        errors.push(r.error);
        tractions.push(r.traction_error);
        mismatches.push(r.traction_mismatch);
        assert!(r.iterations <= 4, "GMRES iterations {}", r.iterations);
    }
    let p = orders(&errors);
    let pt = orders(&tractions);
    println!(
        "velocity errors {errors:?}, orders {p:?}; traction errors {tractions:?}, orders {pt:?}"
    );
    // Without the interface terms of the full stress (the previous scheme) the error is 88 %
    // and the two one-sided tractions differ by a factor of about 40, on every grid.
    assert!(errors[2] < 3e-3, "relative velocity error {:e}", errors[2]);
    assert!(
        tractions[2] < 1.2e-2,
        "relative traction error {:e}",
        tractions[2]
    );
    assert!(mismatches[2] < 2e-2, "traction jump {:e}", mismatches[2]);
    // Second order, approached from below (1.81, 1.91 measured): the PCL profile is steep
    // next to the interface.
    for q in p.iter().chain(&pt) {
        assert!(*q > 1.75 && *q < 2.3, "observed order {q}");
    }
    assert!(p[1] > 1.85 && pt[1] > 1.85, "orders {p:?}, {pt:?}");
}

/// Volume-weighted kinetic energy per unit density, $\tfrac12\sum |v|^2 \Delta V$ \[m^5/s^2\].
fn energy(sim: &Simulation) -> f64 {
    let g = sim.model().grid();
    let v = sim.model().velocity();
    let (ny, nz) = (g.ny(), g.nz());
    let area = g.dy() * g.dz();
    let mut e = 0.0;
    for i in 0..g.nx() {
        for j in 0..ny {
            for k in 0..nz {
                e += (v.y.get(i, j, k).powi(2) + v.z.get(i, j, k).powi(2)) * g.dx(i) * area;
                if i > 0 {
                    e += v.x.get(i, j, k).powi(2) * g.dx_centres(i) * area;
                }
            }
        }
    }
    0.5 * e
}

#[test]
fn energy_decays_at_the_paper_time_step_with_flow_through_the_interface() {
    // Paper viscosities and cell size (0.25 um), Newtonian mucus, closed box (no-slip wall and
    // resting lid). dt = 1e-4 s is 1.6e5 times the explicit viscous limit rho h^2 / mu_s that
    // made the explicit treatment of the interface terms blow up.
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, 0.0],
    });
    p.maxwell = None;
    p.mucus_convection = false;
    p.grid = GridParameters {
        pcl_thickness: 2e-6,
        mucus_thickness: 4e-6,
        pcl_cells: 8,
        mucus_cells: 16,
        ny: 16,
        nz: 8,
        length_y: 4e-6,
        length_z: 2e-6,
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let (depth, ly, lz) = (g.depth(), g.length_y(), g.length_z());
    let tau = 2.0 * std::f64::consts::PI;
    let mut v = VectorField::zeros(&g);
    // A 3D field crossing the interface (the first step projects it).
    v.x.fill_with(|i, j, k| {
        let [x, y, z] = g.position::<XFace>(i, j, k);
        1e-6 * (std::f64::consts::PI * x / depth).sin()
            * (tau * y / ly).cos()
            * (tau * z / lz + 0.3).cos()
    });
    v.y.fill_with(|i, j, k| {
        let [x, y, z] = g.position::<YFace>(i, j, k);
        1e-6 * (tau * x / depth).sin() * (tau * y / ly + 0.7).sin() * (tau * z / lz).cos()
    });
    sim.model_mut().set_velocity(&v);
    let dt = 1e-4;
    sim.step(dt).unwrap();
    let e1 = energy(&sim);
    let mut energies = Vec::new();
    let mut iterations = Vec::new();
    for _ in 0..30 {
        sim.step(dt).unwrap();
        iterations.push(sim.last_interface_iterations());
        energies.push(energy(&sim));
    }
    println!("energy {e1:e} then {energies:?}, GMRES iterations {iterations:?}");
    // Bounded through the start-up of the eq. 15 extrapolations (steps 2 and 4 gain 2 % and
    // 0.4 %, as with the previous scheme), then monotone. Crank-Nicolson damps the modes with
    // dt * rate >> 1 only weakly, hence the slow decay.
    let peak = energies.iter().copied().fold(0.0, f64::max);
    assert!(peak < 1.03 * e1, "energy grew: {e1:e} -> {peak:e}");
    for w in energies[4..].windows(2) {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-12),
            "energy grew: {:e} -> {:e}",
            w[0],
            w[1]
        );
    }
    assert!(
        energies[29] < 0.99 * e1,
        "energy {e1:e} -> {:e}",
        energies[29]
    );
    assert!(
        iterations.iter().all(|&n| n > 0),
        "interface coupling not exercised"
    );
}
