//! Validation of the beam elements against textbook solutions (Section 4.5: "spring extension,
//! cantilevered beam deflection"), large rotations, and planar (Appendix A) vs 3D agreement.

use metachron_axoneme::element::LocalMatrix;
use metachron_axoneme::section::{BeamSection, ShearCorrection};
use metachron_axoneme::solver::NewtonParameters;
use metachron_axoneme::structure::{NodalLoad, Structure};
use nalgebra::{Rotation3, Vector3};

const L: f64 = 7e-6;
const EI: f64 = 1e-24;

fn microtubule() -> BeamSection {
    BeamSection::tube(25e-9, 14e-9, EI, 0.3, 0.5).unwrap()
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Planar,
    Spatial,
}

/// Cantilever along x, clamped at x = 0, `n` elements; returns the structure and tip node.
fn cantilever(
    n: usize,
    kind: Kind,
    section: &BeamSection,
    corr: ShearCorrection,
) -> (Structure, usize) {
    let mut s = Structure::new();
    for i in 0..=n {
        let x = L * i as f64 / n as f64;
        s.add_frame_node(Vector3::new(x, 0.0, 0.0), Rotation3::identity())
            .unwrap();
    }
    s.clamp(0).unwrap();
    for i in 0..n {
        match kind {
            Kind::Planar => {
                s.add_planar_beam(i, i + 1, section, corr).unwrap();
            }
            Kind::Spatial => {
                s.add_beam(i, i + 1, section, corr).unwrap();
            }
        }
    }
    if kind == Kind::Planar {
        for i in 1..=n {
            s.fix_dofs(i, [false, false, true, true, true, false])
                .unwrap();
        }
    }
    (s, n)
}

fn newton() -> NewtonParameters {
    NewtonParameters::default()
}

#[test]
fn cantilever_tip_load_matches_timoshenko_formula() {
    // A stubby, shear-flexible beam so that both terms of δ = PL³/3EI + PL/κGA matter.
    let mut sec = microtubule();
    sec.shear_rigidity = 3.0 * EI / (L * L) * 0.5; // shear term = 2/3 of bending term
    let ga = sec.shear_rigidity;
    let p = 1e-17; // small deflection: δ/L ≈ 1e-3
    let exact = p * L.powi(3) / (3.0 * EI) + p * L / ga;
    for kind in [Kind::Planar, Kind::Spatial] {
        for n in [1, 4, 20] {
            let (mut s, tip) =
                cantilever(n, kind, &sec, ShearCorrection::ResidualBendingFlexibility);
            s.set_load(tip, NodalLoad::from_force(Vector3::new(0.0, p, 0.0)))
                .unwrap();
            s.solve_static(0.0, 1, &newton()).unwrap();
            let d = s.position(tip).y;
            let err = (d - exact).abs() / exact;
            println!(
                "cantilever {:?} n={n}: δ = {d:e}, exact {exact:e}, rel err {err:e}",
                kind as u8
            );
            assert!(err < 1e-6, "n={n}: relative error {err}");
        }
    }
}

#[test]
fn paper_substitution_is_exact_for_slender_beam_and_uncorrected_element_is_too_stiff() {
    let sec = microtubule();
    let p = 1e-17;
    let n = 10;
    let exact = p * L.powi(3) / (3.0 * EI) + p * L / sec.shear_rigidity;
    let tip = |corr| {
        let (mut s, tip) = cantilever(n, Kind::Planar, &sec, corr);
        s.set_load(tip, NodalLoad::from_force(Vector3::new(0.0, p, 0.0)))
            .unwrap();
        s.solve_static(0.0, 1, &newton()).unwrap();
        s.position(tip).y
    };
    let paper = tip(ShearCorrection::PaperSubstitution);
    let locked = tip(ShearCorrection::None);
    let err = (paper - exact).abs() / exact;
    // Without correction the one-point element misses the bending flexibility L_e²/12EI per
    // element: δ = PL³/3EI (1 - 1/(4n²)) + PL/κGA.
    let bending = p * L.powi(3) / (3.0 * EI);
    let predicted = bending * (1.0 - 1.0 / (4.0 * (n * n) as f64)) + p * L / sec.shear_rigidity;
    let err_locked = (locked - predicted).abs() / predicted;
    println!(
        "paper substitution rel err {err:e}; uncorrected δ/exact = {:e}, vs 1 - 1/4n² prediction rel err {err_locked:e}",
        locked / exact
    );
    assert!(err < 1e-4);
    assert!(err_locked < 1e-4);
    assert!((exact - locked) / exact > 2e-3);
}

/// Tip position of a cantilever bent by an end moment into an arc of angle `angle`.
fn end_moment(n: usize, kind: Kind, angle: f64) -> (Vector3<f64>, f64) {
    let sec = microtubule();
    let (mut s, tip) = cantilever(n, kind, &sec, ShearCorrection::ResidualBendingFlexibility);
    let m = EI * angle / L;
    s.set_load(
        tip,
        NodalLoad {
            moment: Vector3::new(0.0, 0.0, m),
            ..NodalLoad::zero()
        },
    )
    .unwrap();
    s.solve_static(0.0, 8, &newton()).unwrap();
    let rot = metachron_axoneme::element::planar_beam::planar_angle(&s.rotation(tip));
    (s.position(tip), rot)
}

#[test]
fn end_moment_bends_beam_into_circle_of_radius_ei_over_m() {
    // Half circle: M = π EI / L, radius ρ = EI/M = L/π; tip at (0, 2ρ).
    let angle = std::f64::consts::PI;
    let rho = L / angle;
    for kind in [Kind::Planar, Kind::Spatial] {
        let mut errs = Vec::new();
        for n in [10, 20, 40] {
            let (tip, rot) = end_moment(n, kind, angle);
            // Exact discrete solution: chords of length L/n turning by π/n (N = V = 0).
            let dth = angle / n as f64;
            let chord = L / n as f64;
            let mut p = Vector3::zeros();
            for i in 0..n {
                let a = (i as f64 + 0.5) * dth;
                p += Vector3::new(a.cos(), a.sin(), 0.0) * chord;
            }
            let discrete = (tip - p).norm() / L;
            let continuum = (tip - Vector3::new(0.0, 2.0 * rho, 0.0)).norm() / L;
            // The tip rotation is π (±2π wrapping of atan2).
            let rot_err = (rot.abs() - angle).abs();
            println!(
                "half circle kind={} n={n}: |tip - discrete|/L = {discrete:e}, |tip - circle|/L = {continuum:e}, rotation err {rot_err:e}",
                kind as u8
            );
            assert!(
                discrete < 1e-9,
                "discrete solution not reproduced: {discrete}"
            );
            assert!(rot_err < 1e-9);
            errs.push(continuum);
        }
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            println!("observed order {order}");
            assert!((order - 2.0).abs() < 0.05, "order {order}");
        }
        assert!(errs[2] < 5e-4);
    }
}

#[test]
fn rigid_rotation_produces_no_strain_or_force() {
    let sec = microtubule();
    let (mut s, tip) = cantilever(
        5,
        Kind::Spatial,
        &sec,
        ShearCorrection::ResidualBendingFlexibility,
    );
    // Bend it first (so the test covers a deformed state), then rotate everything rigidly.
    s.set_load(tip, NodalLoad::from_force(Vector3::new(0.0, 2e-13, 1e-13)))
        .unwrap();
    s.solve_static(0.0, 5, &newton()).unwrap();
    let e0 = s.strain_energy();
    let q = Rotation3::from_scaled_axis(Vector3::new(0.4, -1.9, 2.3));
    let offset = Vector3::new(1e-6, -3e-6, 2e-6);
    let before: Vec<_> = s
        .beams()
        .iter()
        .map(|b| {
            let [i, j] = b.nodes;
            b.state(
                &(s.position(i) / 1e-6),
                &s.rotation(i),
                &(s.position(j) / 1e-6),
                &s.rotation(j),
            )
        })
        .collect();
    for node in 0..s.node_count() {
        let (x, r) = (s.position(node), s.rotation(node));
        s.set_configuration(node, q * x + offset, q * r).unwrap();
    }
    let e1 = s.strain_energy();
    println!("strain energy before {e0:e}, after rigid rotation {e1:e}");
    assert!((e1 - e0).abs() <= 1e-10 * e0);
    for (b, st0) in s.beams().iter().zip(&before) {
        let [i, j] = b.nodes;
        let st = b.state(
            &(s.position(i) / 1e-6),
            &s.rotation(i),
            &(s.position(j) / 1e-6),
            &s.rotation(j),
        );
        assert!((st.force_strain - st0.force_strain).norm() < 1e-12);
        assert!((st.moment_strain - st0.moment_strain).norm() < 1e-10);
    }
    // Undeformed beam rotated rigidly by a large angle: zero internal force.
    let (mut s, _) = cantilever(
        5,
        Kind::Spatial,
        &sec,
        ShearCorrection::ResidualBendingFlexibility,
    );
    for node in 0..s.node_count() {
        let (x, r) = (s.position(node), s.rotation(node));
        s.set_configuration(node, q * x, q * r).unwrap();
    }
    assert!(s.strain_energy().abs() < 1e-40);
    for b in s.beams() {
        let [i, j] = b.nodes;
        let st = b.state(
            &(s.position(i) / 1e-6),
            &s.rotation(i),
            &(s.position(j) / 1e-6),
            &s.rotation(j),
        );
        println!(
            "rigidly rotated: |Γ| = {:e}, |K| = {:e}",
            st.force_strain.norm(),
            st.moment_strain.norm()
        );
        assert!(st.force_strain.norm() < 1e-14 && st.moment_strain.norm() < 1e-12);
    }
}

#[test]
fn planar_and_spatial_elements_agree_in_plane() {
    // Element level: same force and tangent (in-plane block) at a stressed, rotated state.
    let sec = microtubule();
    let (mut s2, _) = cantilever(
        1,
        Kind::Planar,
        &sec,
        ShearCorrection::ResidualBendingFlexibility,
    );
    let (mut s3, _) = cantilever(
        1,
        Kind::Spatial,
        &sec,
        ShearCorrection::ResidualBendingFlexibility,
    );
    for s in [&mut s2, &mut s3] {
        s.set_configuration(
            0,
            Vector3::new(0.1e-6, -0.2e-6, 0.0),
            Rotation3::from_scaled_axis(Vector3::z() * 0.7),
        )
        .unwrap();
        s.set_configuration(
            1,
            Vector3::new(3.0e-6, 5.9e-6, 0.0),
            Rotation3::from_scaled_axis(Vector3::z() * 1.25),
        )
        .unwrap();
    }
    let p = s2.planar_beams()[0].clone();
    let b = s3.beams()[0].clone();
    let x: Vec<Vector3<f64>> = (0..2).map(|i| s3.position(i) / 1e-6).collect();
    let r: Vec<Rotation3<f64>> = (0..2).map(|i| s3.rotation(i)).collect();
    let mut k2 = LocalMatrix::zeros();
    let mut k3 = LocalMatrix::zeros();
    let f2 = p.evaluate(&x, &r, Some(&mut k2));
    let f3 = b.evaluate(&x, &r, Some(&mut k3));
    let (_, km3, kg3) = b.tangent_split([x[0], x[1]], [r[0], r[1]]);
    let st = p.strains(&x, &r);
    let slots = metachron_axoneme::element::planar_beam::PLANAR_SLOTS;
    let km2 = p.material_stiffness(&st);
    let kg2 = p.geometric_stiffness(&st);
    let scale_f = f3.amax();
    let scale_k = k3.amax();
    let mut max_df: f64 = 0.0;
    let mut max_dk: f64 = 0.0;
    let mut max_dkm: f64 = 0.0;
    let mut max_dkg: f64 = 0.0;
    for (a, &ga) in slots.iter().enumerate() {
        max_df = max_df.max((f2[ga] - f3[ga]).abs());
        for (c, &gc) in slots.iter().enumerate() {
            max_dk = max_dk.max((k2[(ga, gc)] - k3[(ga, gc)]).abs());
            max_dkm = max_dkm.max((km2[(a, c)] - km3[(ga, gc)]).abs());
            max_dkg = max_dkg.max((kg2[(a, c)] - kg3[(ga, gc)]).abs());
        }
    }
    // out-of-plane force components vanish
    for g in [2, 3, 4, 8, 9, 10] {
        assert!(f3[g].abs() < 1e-12 * scale_f);
    }
    println!(
        "planar vs 3D: force {:e}, K {:e}, K_m {:e}, K_G {:e} (relative)",
        max_df / scale_f,
        max_dk / scale_k,
        max_dkm / scale_k,
        max_dkg / kg3.amax()
    );
    assert!(max_df < 1e-12 * scale_f);
    assert!(max_dkm < 1e-12 * scale_k);
    assert!(max_dkg < 1e-6 * kg3.amax());
    assert!(max_dk < 1e-7 * scale_k);

    // Structure level: large-deflection cantilever under tip force, both elements.
    let mut tips = Vec::new();
    for kind in [Kind::Planar, Kind::Spatial] {
        let (mut s, tip) = cantilever(20, kind, &sec, ShearCorrection::ResidualBendingFlexibility);
        s.set_load(
            tip,
            NodalLoad::from_force(Vector3::new(0.0, 3.0 * EI / (L * L), 0.0)),
        )
        .unwrap();
        s.solve_static(0.0, 5, &newton()).unwrap();
        tips.push(s.position(tip));
    }
    let d = (tips[0] - tips[1]).norm() / L;
    println!(
        "large deflection tip planar {:?} vs 3D {:?}: |Δ|/L = {d:e}",
        tips[0], tips[1]
    );
    assert!(tips[1].y > 0.5 * L, "large deflection expected");
    assert!(d < 1e-10);
}

#[test]
fn planar_tangent_of_appendix_a_is_the_jacobian_of_its_force() {
    let sec = microtubule();
    let (mut s, _) = cantilever(
        1,
        Kind::Planar,
        &sec,
        ShearCorrection::ResidualBendingFlexibility,
    );
    s.set_configuration(
        1,
        Vector3::new(5.0e-6, 4.1e-6, 0.0),
        Rotation3::from_scaled_axis(Vector3::z() * 0.9),
    )
    .unwrap();
    let p = s.planar_beams()[0].clone();
    let x: Vec<Vector3<f64>> = (0..2).map(|i| s.position(i) / 1e-6).collect();
    let r: Vec<Rotation3<f64>> = (0..2).map(|i| s.rotation(i)).collect();
    let mut k = LocalMatrix::zeros();
    p.evaluate(&x, &r, Some(&mut k));
    let slots = metachron_axoneme::element::planar_beam::PLANAR_SLOTS;
    let mut worst: f64 = 0.0;
    for (c, &gc) in slots.iter().enumerate() {
        let h = 1e-7;
        let mut fp = [x[0], x[1]];
        let mut fr = [r[0], r[1]];
        let mut mp = fp;
        let mut mr = fr;
        let node = c / 3;
        if c % 3 < 2 {
            fp[node][c % 3] += h;
            mp[node][c % 3] -= h;
        } else {
            fr[node] = Rotation3::from_scaled_axis(Vector3::z() * h) * fr[node];
            mr[node] = Rotation3::from_scaled_axis(Vector3::z() * -h) * mr[node];
        }
        let d = (p.evaluate(&fp, &fr, None) - p.evaluate(&mp, &mr, None)) / (2.0 * h);
        for &ga in &slots {
            worst = worst.max((d[ga] - k[(ga, gc)]).abs());
        }
    }
    println!(
        "Appendix A tangent vs finite differences: {:e} (relative)",
        worst / k.amax()
    );
    assert!(worst < 1e-6 * k.amax());
}
