//! Steady two-layer Couette flow with the viscosity jump of the paper (PCL 1e-3 Pa s under
//! mucus 0.1 Pa s), driven by a lid: the piecewise-linear profile is a fixed point of the scheme
//! to round-off, with the paper's unequal cell depths in the two layers.

use metachron_asl::{AslParameters, GridParameters, Simulation, TopBoundary, VectorField};

#[test]
fn piecewise_linear_profile_is_reproduced_to_round_off() {
    let u_lid = 1e-4;
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [u_lid, 0.0],
    });
    p.maxwell = None;
    p.grid = GridParameters {
        pcl_cells: 7,
        mucus_cells: 16,
        ny: 4,
        nz: 2,
        length_y: 4e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    let (h1, h2) = (p.grid.pcl_thickness, p.grid.mucus_thickness);
    let (mu1, mu2) = (p.pcl_viscosity, p.mucus_viscosity);
    let traction = u_lid / (h1 / mu1 + h2 / mu2);
    let exact = |x: f64| {
        if x <= h1 {
            traction * x / mu1
        } else {
            traction * h1 / mu1 + traction * (x - h1) / mu2
        }
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    assert!(
        (g.dx(0) - g.dx(g.nx() - 1)).abs() > 1e-8,
        "layers must have unequal spacing"
    );
    let mut v = VectorField::zeros(&g);
    v.y.fill_with(|i, _, _| exact(g.x_centre(i)));
    sim.model_mut().set_velocity(&v);
    for _ in 0..200 {
        sim.step(1e-5).unwrap();
    }
    let u = &sim.model().velocity().y;
    let mut err = 0.0f64;
    for i in 0..g.nx() {
        for x in u.plane(i) {
            err = err.max((x - exact(g.x_centre(i))).abs() / u_lid);
        }
    }
    let ux = sim.model().velocity().x.max_abs() / u_lid;
    println!("relative error {err:e}, |u_x|/U {ux:e}");
    assert!(err < 1e-12, "relative error {err:e}");
    assert!(ux < 1e-12);
    // The slope jumps by the viscosity ratio across the interface.
    let i = g.pcl_cells();
    let s1 = (u.get(i - 1, 0, 0) - u.get(i - 2, 0, 0)) / g.dx_centres(i - 1);
    let s2 = (u.get(i + 1, 0, 0) - u.get(i, 0, 0)) / g.dx_centres(i + 1);
    assert!((s1 / s2 - mu2 / mu1).abs() < 1e-9 * mu2 / mu1);
}

#[test]
fn flow_started_from_rest_reaches_the_piecewise_linear_profile() {
    let u_lid = 1e-4;
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [0.0, u_lid],
    });
    p.maxwell = None;
    p.grid = GridParameters {
        pcl_cells: 4,
        mucus_cells: 8,
        ny: 2,
        nz: 2,
        length_y: 2e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    let (h1, h2) = (p.grid.pcl_thickness, p.grid.mucus_thickness);
    let (mu1, mu2) = (p.pcl_viscosity, p.mucus_viscosity);
    let traction = u_lid / (h1 / mu1 + h2 / mu2);
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    // Slowest decay time of the PCL ~ rho h1^2 / mu1 ~ 5e-5 s; run 200 such times.
    for _ in 0..2000 {
        sim.step(5e-6).unwrap();
    }
    let u = &sim.model().velocity().z;
    let err = (0..g.nx())
        .map(|i| {
            let x = g.x_centre(i);
            let e = if x <= h1 {
                traction * x / mu1
            } else {
                traction * h1 / mu1 + traction * (x - h1) / mu2
            };
            (u.get(i, 1, 1) - e).abs()
        })
        .fold(0.0, f64::max)
        / u_lid;
    println!("relative error after 2000 steps {err:e}");
    assert!(err < 1e-10, "relative error {err:e}");
}

#[test]
fn maxwell_mucus_couette_is_a_fixed_point_with_consistent_interface_share() {
    // With the interface share theta = mu_p / (mu_s + mu_p) the split of Section 4.2 agrees with
    // the bulk steady state of the UCM mucus: tau_xy = mu_p g, N1 = 2 lambda mu_p g^2, and the
    // velocity is piecewise linear with viscosities mu_1 and mu_s + mu_p.
    let u_lid = 1e-4;
    let mut p = AslParameters::paper(TopBoundary::Lid {
        velocity: [u_lid, 0.0],
    });
    let m = p.maxwell.unwrap();
    let (lambda, mu_p) = (m.relaxation_time, m.polymer_viscosity);
    p.interface_polymer_share = mu_p / (p.mucus_viscosity + mu_p);
    p.grid = GridParameters {
        pcl_cells: 7,
        mucus_cells: 16,
        ny: 4,
        nz: 2,
        length_y: 4e-6,
        length_z: 2e-6,
        ..GridParameters::default()
    };
    let (h1, h2) = (p.grid.pcl_thickness, p.grid.mucus_thickness);
    let (mu1, mu2) = (p.pcl_viscosity, p.mucus_viscosity + mu_p);
    let traction = u_lid / (h1 / mu1 + h2 / mu2);
    let rate = traction / mu2;
    let exact = |x: f64| {
        if x <= h1 {
            traction * x / mu1
        } else {
            traction * h1 / mu1 + rate * (x - h1)
        }
    };
    let mut sim = Simulation::new(p).unwrap();
    let g = sim.model().grid().clone();
    let mut v = VectorField::zeros(&g);
    v.y.fill_with(|i, _, _| exact(g.x_centre(i)));
    sim.model_mut().set_velocity(&v);
    {
        let s = sim.model_mut().stress_mut().unwrap().stress_mut();
        s.components[1].fill(mu_p * rate);
        s.components[3].fill(2.0 * lambda * mu_p * rate * rate);
    }
    for _ in 0..100 {
        sim.step(1e-4).unwrap();
    }
    let u = &sim.model().velocity().y;
    let mut err: f64 = 0.0;
    for i in 0..g.nx() {
        for x in u.plane(i) {
            err = err.max((x - exact(g.x_centre(i))).abs() / u_lid);
        }
    }
    let s = sim.model().stress().unwrap();
    let (mut e_xy, mut e_n1): (f64, f64) = (0.0, 0.0);
    for i in g.pcl_cells()..g.nx() {
        let t = s.at(i, 1, 1);
        e_xy = e_xy.max((t[1] / (mu_p * rate) - 1.0).abs());
        e_n1 = e_n1.max(((t[3] - t[0]) / (2.0 * lambda * mu_p * rate * rate) - 1.0).abs());
    }
    println!("velocity error {err:e}, shear stress {e_xy:e}, N1 {e_n1:e}");
    assert!(err < 1e-12, "velocity error {err:e}");
    assert!(e_xy < 1e-12, "shear stress error {e_xy:e}");
    assert!(e_n1 < 1e-9, "N1 error {e_n1:e}");
}
