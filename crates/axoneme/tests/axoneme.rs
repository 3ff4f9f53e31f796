//! Validation of the assembled 9+2 axoneme: springs, effective bending stiffness bounds and
//! limits, bending by a uniform dynein shear (sliding-filament prediction), mesh convergence.

use metachron_axoneme::axoneme::{DOUBLETS, MICROTUBULES};
use metachron_axoneme::element::Anchor;
use metachron_axoneme::{
    Axoneme, AxonemeConfig, CentrelineLoad, DyneinForcing, NewtonParameters, NodalLoad, Structure,
};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;
use std::time::Instant;

fn newton() -> NewtonParameters {
    NewtonParameters::default()
}

#[test]
fn spring_extension_under_axial_and_oblique_load() {
    // Eq. 4: F = k Δ. One free end pulled along the spring, then obliquely with large rotation.
    let mut s = Structure::new();
    let a = s.add_point_node(Vector3::zeros()).unwrap();
    let b = s.add_point_node(Vector3::new(60e-9, 0.0, 0.0)).unwrap();
    s.clamp(a).unwrap();
    let k = 2e-3;
    let sp = s.add_spring(Anchor::at(a), Anchor::at(b), k).unwrap();
    // the free node needs lateral support for the first (axial) case
    s.fix_dofs(b, [false, true, true, false, false, false]).unwrap();
    let f = 6e-12; // one dynein's force, Section 3.1.3
    s.set_load(b, NodalLoad::force(Vector3::new(f, 0.0, 0.0))).unwrap();
    s.solve_static(0.0, 1, &newton()).unwrap();
    let ext = s.position(b).x - 60e-9;
    let err = (ext - f / k).abs() / (f / k);
    println!("spring extension {ext:e} m, exact {:e}, rel err {err:e}", f / k);
    assert!(err < 1e-10);
    assert!((s.spring_tension(sp) - f).abs() < 1e-10 * f);

    // Two springs in series, at an oblique direction: extension F (1/k₁ + 1/k₂).
    let mut s = Structure::new();
    let dir = Vector3::new(1.0, 2.0, -2.0) / 3.0;
    let a = s.add_point_node(Vector3::zeros()).unwrap();
    let b = s.add_point_node(dir * 60e-9).unwrap();
    let c = s.add_point_node(dir * 90e-9).unwrap();
    s.clamp(a).unwrap();
    let (k1, k2) = (2e-3, 10e-3);
    s.add_spring(Anchor::at(a), Anchor::at(b), k1).unwrap();
    s.add_spring(Anchor::at(b), Anchor::at(c), k2).unwrap();
    // lateral supports: soft orthogonal springs on both nodes (no load across them)
    for (node, base) in [(b, dir * 60e-9), (c, dir * 90e-9)] {
        for e in [Vector3::new(2.0, -1.0, 0.0).normalize(), dir.cross(&Vector3::new(2.0, -1.0, 0.0)).normalize()] {
            let anchor = s.add_point_node(base + e * 50e-9).unwrap();
            s.clamp(anchor).unwrap();
            s.add_spring(Anchor::at(anchor), Anchor::at(node), 1e-6).unwrap();
        }
    }
    s.set_load(c, NodalLoad::force(dir * f)).unwrap();
    s.solve_static(0.0, 1, &newton()).unwrap();
    let ext = (s.position(c) - dir * 90e-9).dot(&dir);
    let exact = f * (1.0 / k1 + 1.0 / k2);
    let err = (ext - exact).abs() / exact;
    println!("series springs: extension {ext:e}, exact {exact:e}, rel err {err:e}");
    assert!(err < 1e-10);
}

/// Sum of microtubule EI, the membrane and sheath tube terms, and the sliding-filament term
/// `Σ EA y²` of rigidly linked doublets, for bending in the x-y plane.
fn bounds(ax: &Axoneme) -> (f64, f64) {
    let c = ax.config();
    let g = &c.geometry;
    let sum_cos2 = (0..DOUBLETS)
        .map(|m| (2.0 * PI * m as f64 / DOUBLETS as f64).cos().powi(2))
        .sum::<f64>();
    let tube = |gamma: f64, r: f64| {
        let w = 2.0 * r * (PI / DOUBLETS as f64).sin();
        gamma * w * r * r * sum_cos2
    };
    let lower = MICROTUBULES as f64 * c.microtubule.bending_stiffness
        + tube(c.surfaces.membrane, 0.5 * g.cilium_diameter)
        + tube(c.surfaces.central_sheath, 0.5 * g.central_sheath_diameter);
    let r0 = 0.5 * g.doublet_circle_diameter;
    let sliding = ax.microtubule_section().axial_rigidity * r0 * r0 * sum_cos2;
    (lower, lower + sliding)
}

/// EI_eff = P L³ / (3 δ) from a small transverse tip load on the centreline.
fn effective_bending_stiffness(config: &AxonemeConfig, p: f64) -> (f64, f64, f64) {
    let mut ax = Axoneme::new(config).unwrap();
    let (lo, hi) = bounds(&ax);
    let n = ax.station_count();
    let mut loads = vec![CentrelineLoad::zero(); n];
    loads[n - 1].force = Vector3::new(0.0, p, 0.0);
    ax.set_centreline_loads(&loads).unwrap();
    let t = Instant::now();
    let rep = ax.solve_static(0.0, 1, &newton()).unwrap();
    let tip = ax.centreline()[n - 1];
    let l = config.geometry.length;
    let ei = p * l.powi(3) / (3.0 * tip.y);
    println!(
        "nexin {:e} N/m: EI_eff {ei:e} (bounds {lo:e} .. {hi:e}), {} Newton its, {:.2} s",
        config.links.nexin,
        rep.iterations,
        t.elapsed().as_secs_f64()
    );
    (ei, lo, hi)
}

#[test]
fn effective_bending_stiffness_between_bounds_and_tends_to_limits() {
    let paper = AxonemeConfig::paper();
    let mut results = Vec::new();
    for factor in [1e-6, 1e-2, 1.0, 1e2, 1e5] {
        let mut c = paper;
        c.links.nexin *= factor;
        // load so that δ/L ≈ 1e-4 whatever the stiffness
        let (ei_guess, p) = {
            let ax = Axoneme::new(&c).unwrap();
            let (lo, hi) = bounds(&ax);
            let guess = if factor < 1e-1 { lo } else { hi };
            (guess, 1e-4 * 3.0 * guess / c.geometry.length.powi(2))
        };
        let _ = ei_guess;
        results.push(effective_bending_stiffness(&c, p));
    }
    for w in results.windows(2) {
        assert!(w[1].0 > w[0].0, "EI_eff must grow with nexin stiffness");
    }
    for (ei, lo, hi) in &results {
        assert!(*ei >= lo * (1.0 - 1e-3) && *ei <= *hi, "{ei} outside [{lo}, {hi}]");
    }
    let (ei0, lo, _) = results[0];
    let (ei_inf, _, hi) = results[results.len() - 1];
    let (ei_paper, _, _) = results[2];
    println!("limits: EI(k→0)/lower = {:.5}, EI(k→∞)/upper = {:.5}; paper nexin: EI/upper = {:.4}", ei0 / lo, ei_inf / hi, ei_paper / hi);
    assert!((ei0 / lo - 1.0).abs() < 0.02, "k→0 limit: {}", ei0 / lo);
    assert!((ei_inf / hi - 1.0).abs() < 0.02, "k→∞ limit: {}", ei_inf / hi);
}

/// Dynein forcing: uniform force per length `f` on pair 0 (doublet 0 → 1) and `-f` on pair 8
/// (doublet 8 → 0): doublet 0 is pushed baseward by 2f, doublets 1 and 8 tipward by f; the
/// couple bends the axoneme in the x-y plane.
fn symmetric_uniform_shear(ax: &Axoneme, f: f64) -> DyneinForcing {
    let mut d = DyneinForcing::off(ax.station_count());
    d.waves[0].amplitude.fill(f);
    d.waves[8].amplitude.fill(-f);
    d
}

#[test]
fn uniform_dynein_shear_bends_axoneme_to_sliding_filament_curvature() {
    // Free sliding (nexin → 0): the dynein couple M(s) = Δy f (L - s), Δy = 2 R₀ (1 - cos 40°),
    // is carried by bending of all tubes: κ(s) = M(s)/EI, tip deflection Δy f L³ / 3EI and tip
    // rotation Δy f L² / 2EI.
    let mut c = AxonemeConfig::paper();
    c.links.nexin *= 1e-6;
    let mut ax = Axoneme::new(&c).unwrap();
    let (ei, _) = bounds(&ax);
    let l = c.geometry.length;
    let r0 = 0.5 * c.geometry.doublet_circle_diameter;
    let dy = 2.0 * r0 * (1.0 - (2.0 * PI / 9.0).cos());
    let f = 1e-3 * 3.0 * ei / (dy * l.powi(3)) * l; // δ/L = 1e-3
    ax.set_dynein(&symmetric_uniform_shear(&ax, f)).unwrap();
    ax.solve_static(0.0, 1, &newton()).unwrap();
    let cl = ax.centreline();
    let n = cl.len() - 1;
    let tip = cl[n];
    let defl = dy * f * l.powi(3) / (3.0 * ei);
    let slope = dy * f * l * l / (2.0 * ei);
    let tip_slope = (cl[n] - cl[n - 1]).y / (cl[n] - cl[n - 1]).x;
    // curvature at mid-length from the centreline (second difference) vs M(L/2)/EI
    let h = l / n as f64;
    let mid = n / 2;
    let kappa = (cl[mid + 1].y - 2.0 * cl[mid].y + cl[mid - 1].y) / (h * h);
    let kappa_exact = dy * f * (l - 0.5 * l) / ei;
    let e_defl = (tip.y.abs() - defl) / defl;
    let e_kappa = (kappa.abs() - kappa_exact) / kappa_exact;
    println!("uniform dynein: tip δ {:e} vs {defl:e} (rel {e_defl:e}); κ(L/2) {kappa:e} vs {kappa_exact:e} (rel {e_kappa:e}); tip chord slope {tip_slope:e} vs {slope:e}; out of plane {:e}", tip.y, tip.z);
    assert!(e_defl.abs() < 0.01);
    assert!(e_kappa.abs() < 0.01);
    assert!(tip.z.abs() < 1e-9 * tip.y.abs());
}
