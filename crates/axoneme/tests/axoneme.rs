//! Validation of the assembled 9+2 axoneme: springs, effective bending stiffness bounds and
//! limits, bending by a uniform dynein shear (sliding-filament prediction), mesh convergence.

use metachron_axoneme::axoneme::{DOUBLETS, MICROTUBULES};
use metachron_axoneme::element::Anchor;
use metachron_axoneme::{
    Axoneme, AxonemeConfig, CentrelineLoad, DyneinForcing, NewtonParameters, NodalLoad, Structure,
};
use nalgebra::Vector3;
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
    s.fix_dofs(b, [false, true, true, false, false, false])
        .unwrap();
    let f = 6e-12; // one dynein's force, Section 3.1.3
    s.set_load(b, NodalLoad::from_force(Vector3::new(f, 0.0, 0.0)))
        .unwrap();
    s.solve_static(0.0, 1, &newton()).unwrap();
    let ext = s.position(b).x - 60e-9;
    let err = (ext - f / k).abs() / (f / k);
    println!(
        "spring extension {ext:e} m, exact {:e}, rel err {err:e}",
        f / k
    );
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
        for e in [
            Vector3::new(2.0, -1.0, 0.0).normalize(),
            dir.cross(&Vector3::new(2.0, -1.0, 0.0)).normalize(),
        ] {
            let anchor = s.add_point_node(base + e * 50e-9).unwrap();
            s.clamp(anchor).unwrap();
            s.add_spring(Anchor::at(anchor), Anchor::at(node), 1e-10)
                .unwrap();
        }
    }
    s.set_load(c, NodalLoad::from_force(dir * f)).unwrap();
    s.solve_static(0.0, 1, &newton()).unwrap();
    let ext = (s.position(c) - dir * 90e-9).dot(&dir);
    let exact = f * (1.0 / k1 + 1.0 / k2);
    let err = (ext - exact).abs() / exact;
    // The supports (1e-10 N/m, 50 nm long, stretched at second order) take ~5e-10 of the load.
    println!("series springs: extension {ext:e}, exact {exact:e}, rel err {err:e}");
    assert!(err < 2e-9);
}

/// Bending-stiffness references for bending in the x-y plane:
/// `(Σ EI of the 11 microtubules, sliding-filament term Σ EA y² of rigidly linked doublets,
/// membrane + sheath tube term Σ γ w y² of their spring networks)`.
fn stiffness_terms(ax: &Axoneme) -> (f64, f64, f64) {
    let c = ax.config();
    let g = &c.geometry;
    let sum_cos2 = (0..DOUBLETS)
        .map(|m| (2.0 * PI * m as f64 / DOUBLETS as f64).cos().powi(2))
        .sum::<f64>();
    let tube = |gamma: f64, r: f64| {
        let w = 2.0 * r * (PI / DOUBLETS as f64).sin();
        gamma * w * r * r * sum_cos2
    };
    let microtubules = MICROTUBULES as f64 * c.microtubule.bending_stiffness;
    let surfaces = tube(c.surfaces.membrane, 0.5 * g.cilium_diameter)
        + tube(c.surfaces.central_sheath, 0.5 * g.central_sheath_diameter);
    let r0 = 0.5 * g.doublet_circle_diameter;
    let sliding = ax.microtubule_section().axial_rigidity * r0 * r0 * sum_cos2;
    (microtubules, sliding, surfaces)
}

/// `(ΣEI + surfaces, ΣEI + sliding + surfaces)`.
fn bounds(ax: &Axoneme) -> (f64, f64) {
    let (mt, sl, su) = stiffness_terms(ax);
    (mt + su, mt + sl + su)
}

/// EI_eff = P L³ / (3 δ) from a transverse tip load on the centreline giving δ/L ≈ 1e-4 for
/// the stiffness `guess`.
fn effective_bending_stiffness(config: &AxonemeConfig, guess: f64) -> f64 {
    let l = config.geometry.length;
    let p = 1e-4 * 3.0 * guess / (l * l);
    let mut ax = Axoneme::new(config).unwrap();
    let n = ax.station_count();
    let mut loads = vec![CentrelineLoad::zero(); n];
    loads[n - 1].force = Vector3::new(0.0, p, 0.0);
    ax.set_centreline_loads(&loads).unwrap();
    let t = Instant::now();
    let rep = ax.solve_static(0.0, 1, &newton()).unwrap();
    let tip = ax.centreline()[n - 1];
    let ei = p * l.powi(3) / (3.0 * tip.y);
    println!(
        "n_B {} nexin {:e} N/m γ {:e} N/m {:?}: EI_eff {ei:e}, {} Newton its, {:.2} s",
        config.elements_per_microtubule,
        config.links.nexin,
        config.surfaces.membrane,
        config.shear_correction,
        rep.iterations,
        t.elapsed().as_secs_f64()
    );
    ei
}

#[test]
fn effective_bending_stiffness_between_bounds_and_tends_to_limits() {
    use metachron_axoneme::section::ShearCorrection;
    // Physical shear rigidity (no residual-flexibility correction; its 1/(4 n_B²) bending
    // error is 6e-4 at n_B = 20), see the last part for the paper's correction.
    let mut base = AxonemeConfig::paper();
    base.shear_correction = ShearCorrection::None;
    let ax = Axoneme::new(&base).unwrap();
    let (mt, sliding, surf) = stiffness_terms(&ax);
    println!("ΣEI = {mt:e}, sliding term = {sliding:e}, surfaces = {surf:e}");
    let mut last = 0.0;
    for factor in [1e-6, 1e-2, 1.0, 1e2, 1e5] {
        let mut c = base;
        c.links.nexin *= factor;
        let guess = if factor < 1e-1 { mt } else { mt + sliding };
        let ei = effective_bending_stiffness(&c, guess);
        assert!(ei > last, "EI_eff must grow with the nexin stiffness");
        assert!(
            ei >= mt && ei <= mt + sliding + surf,
            "{ei} outside [{mt}, {}]",
            mt + sliding + surf
        );
        last = ei;
    }
    // k → 0 limit, with the (weak) membrane and sheath made negligible: ΣEI.
    let mut c = base;
    c.surfaces.membrane *= 1e-4;
    c.surfaces.central_sheath *= 1e-4;
    c.links.nexin *= 1e-6;
    let lower = effective_bending_stiffness(&c, mt) / mt;
    // k → ∞ limit (paper surfaces): ΣEI + sliding term, plus at most the surface term.
    let mut c = base;
    c.links.nexin *= 1e5;
    let ei_rigid = effective_bending_stiffness(&c, mt + sliding);
    let upper = ei_rigid / (mt + sliding);
    println!(
        "limits: EI(k→0)/ΣEI = {lower:.6}, EI(k→∞)/(ΣEI + sliding) = {upper:.6} (surface term {:.6})",
        surf / (mt + sliding)
    );
    assert!((lower - 1.0).abs() < 2e-3, "k→0 limit {lower}");
    assert!(
        ei_rigid >= mt + sliding && ei_rigid <= mt + sliding + surf,
        "k→∞ limit {upper}"
    );

    // The paper's shear correction GA <- 12EI/L² adds spurious shear compliance to the
    // composite (sliding-filament) bending mode; it vanishes as O(L_e²) under refinement.
    let mut deficits = Vec::new();
    for n in [20, 40] {
        let mut c2 = c;
        c2.elements_per_microtubule = n;
        c2.shear_correction = ShearCorrection::ResidualBendingFlexibility;
        let r = effective_bending_stiffness(&c2, mt + sliding) / (mt + sliding);
        deficits.push(1.0 - r);
    }
    let order = (deficits[0] / deficits[1]).log2();
    println!(
        "residual-flexibility correction, rigid links: deficit n_B=20 {:.4}, n_B=40 {:.4}, order {order:.2}",
        deficits[0], deficits[1]
    );
    assert!(deficits[0] > 0.0 && order > 1.5);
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

/// Tip deflection and mid-length curvature under the symmetric uniform dynein shear.
fn dynein_bending(nexin_factor: f64, f: f64) -> (f64, f64, f64) {
    let mut c = AxonemeConfig::paper();
    c.links.nexin *= nexin_factor;
    let mut ax = Axoneme::new(&c).unwrap();
    ax.set_dynein(&symmetric_uniform_shear(&ax, f)).unwrap();
    ax.solve_static(0.0, 1, &newton()).unwrap();
    let cl = ax.centreline();
    let n = cl.len() - 1;
    let h = c.geometry.length / n as f64;
    let mid = n / 2;
    let kappa = (cl[mid + 1].y - 2.0 * cl[mid].y + cl[mid - 1].y) / (h * h);
    (cl[n].y, kappa, cl[n].z)
}

#[test]
fn uniform_dynein_shear_bends_axoneme_to_sliding_filament_curvature() {
    // Sliding-filament model with rigid cross-links: the dynein shear f between doublets at
    // transverse distance Δy is a distributed couple m = f Δy on the composite beam
    // (Δy = 2 R₀ (1 - cos 40°) for the symmetric pattern), so κ(s) = m (L - s)/EI_c and the
    // tip deflects by m L³/(3 EI_c), EI_c the sliding-filament (upper) stiffness. Without
    // cross-links the motors only stretch the doublets: no bending.
    let c = AxonemeConfig::paper();
    let (_, ei_c) = bounds(&Axoneme::new(&c).unwrap());
    // (the dynein couple causes no transverse shear force, so the beams' shear correction
    // plays no role here)
    let l = c.geometry.length;
    let r0 = 0.5 * c.geometry.doublet_circle_diameter;
    let dy = 2.0 * r0 * (1.0 - (2.0 * PI / 9.0).cos());
    let f = 1e-3 * 3.0 * ei_c / (dy * l * l); // δ/L = 1e-3 in the rigid limit
    let m = f * dy;
    let defl = m * l.powi(3) / (3.0 * ei_c);
    let kappa_exact = m * (0.5 * l) / ei_c;
    let (tip, kappa, z) = dynein_bending(1e5, f);
    let e_defl = (tip.abs() - defl) / defl;
    let e_kappa = (kappa.abs() - kappa_exact) / kappa_exact;
    println!(
        "rigid links: tip δ {tip:e} vs {defl:e} (rel {e_defl:e}); κ(L/2) {kappa:e} vs {kappa_exact:e} (rel {e_kappa:e}); out of plane {z:e}"
    );
    assert!(e_defl.abs() < 0.01, "tip deflection error {e_defl}");
    assert!(e_kappa.abs() < 0.01, "curvature error {e_kappa}");
    assert!(z.abs() < 1e-9 * tip.abs());
    let (tip_paper, _, _) = dynein_bending(1.0, f);
    let (tip_free, _, _) = dynein_bending(1e-6, f);
    let (tip_weak, _, _) = dynein_bending(1e-2, f);
    println!(
        "paper nexin: tip δ {tip_paper:e} ({:.4} of rigid); nexin/100: {:.4}; free sliding: {:.4}",
        tip_paper / tip,
        tip_weak / tip,
        tip_free / tip
    );
    assert!(tip_paper.abs() < tip.abs() && tip_weak.abs() < tip_paper.abs());
    assert!(tip_free.abs() < tip_weak.abs());
}

#[test]
fn rigid_rotation_of_deformed_axoneme_leaves_its_strain_energy_unchanged() {
    // Every element (beams, link springs, sliding links, membrane) is frame invariant.
    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = 5;
    let mut ax = Axoneme::new(&c).unwrap();
    let mut d = DyneinForcing::off(ax.station_count());
    d.waves[0].amplitude.fill(2e-6);
    d.waves[3].amplitude.fill(-1e-6);
    ax.set_dynein(&d).unwrap();
    ax.solve_static(0.0, 1, &newton()).unwrap();
    let e0 = ax.structure().strain_energy();
    let q = nalgebra::Rotation3::from_scaled_axis(Vector3::new(1.1, -0.6, 2.4));
    let s = ax.structure_mut();
    for node in 0..s.node_count() {
        let (x, r) = (s.position(node), s.rotation(node));
        s.set_configuration(node, q * x + Vector3::new(3e-6, 0.0, -1e-6), q * r)
            .unwrap();
    }
    let e1 = ax.structure().strain_energy();
    println!("axoneme strain energy {e0:e} J, after a rigid rotation of 2.7 rad {e1:e} J");
    assert!(e0 > 0.0);
    assert!((e1 - e0).abs() < 1e-9 * e0);
}
