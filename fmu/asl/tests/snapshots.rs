//! ParaView snapshots of the ASL fluid FMU, read back from the legacy-VTK files:
//!
//! - the cilium grid's cells next to the membrane move with the membrane (no-slip: the rigid
//!   rotation of the upright cilium about its base, a closed form);
//! - the background file's flux (its cell-centred `v_y` integrated over the patch) equals the
//!   FMU's `flux_y` to single precision (a regression guard that the file holds the solved
//!   field);
//! - the files are written every `snapshot_every` steps from step 0, a restored state writes
//!   them without changing its outputs, and a folder that cannot be made is an error naming
//!   `snapshot_folder`.

use std::path::Path;

use asl_fmu::AslFmu;
use metachron_fmi::{FmuModel, Logger, ModelError, Resources};

const NODES: u32 = 21;
const L: f64 = 7e-6;
const PATCH: f64 = 8e-6;
const RADIUS: f64 = 112.5e-9;

fn model() -> (AslFmu, u32) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let resources = Resources::new(Some(root.join("resources/single")));
    let config = AslFmu::load_config(&resources).unwrap();
    let variables = AslFmu::variables(&config).len() as u32;
    let mut m = AslFmu::instantiate(&config, &Logger::silent()).unwrap();
    m.exit_initialization(&Logger::silent()).unwrap();
    (m, variables)
}

/// The upright cilium in the middle of the patch, turning towards +y at `omega` \[rad/s\].
fn upright(m: &mut AslFmu, omega: f64) {
    let n = 3 * NODES;
    for j in 1..=NODES {
        let s = L * (j - 1) as f64 / (NODES - 1) as f64;
        for (a, value) in [(0, s), (1, PATCH / 2.0), (2, PATCH / 2.0)] {
            m.set_real(3 * (j - 1) + a, value).unwrap();
        }
        m.set_real(n + 3 * (j - 1) + 1, omega * s).unwrap();
    }
}

/// A legacy-VTK file as the writers make it: header lines, then big-endian `float` arrays.
struct Vtk {
    bytes: Vec<u8>,
    at: usize,
}

impl Vtk {
    fn open(path: &Path) -> Self {
        let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self { bytes, at: 0 }
    }

    /// The next non-empty text line.
    fn line(&mut self) -> String {
        loop {
            let end = self.bytes[self.at..]
                .iter()
                .position(|&b| b == b'\n')
                .expect("a line")
                + self.at;
            let line = String::from_utf8(self.bytes[self.at..end].to_vec()).expect("text");
            self.at = end + 1;
            if !line.is_empty() {
                return line;
            }
        }
    }

    /// The next line, which must start with `keyword`; its remaining words.
    fn expect(&mut self, keyword: &str) -> Vec<String> {
        let line = self.line();
        assert!(
            line.starts_with(keyword),
            "expected {keyword}, found {line}"
        );
        line[keyword.len()..]
            .split_whitespace()
            .map(str::to_owned)
            .collect()
    }

    fn floats(&mut self, n: usize) -> Vec<f64> {
        let values = self.bytes[self.at..self.at + 4 * n]
            .chunks_exact(4)
            .map(|b| f32::from_be_bytes([b[0], b[1], b[2], b[3]]) as f64)
            .collect();
        self.at += 4 * n;
        values
    }
}

#[test]
fn snapshots_hold_the_solved_flow_every_n_steps() {
    let (mut m, variables) = model();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("snapshots");
    let (folder_vr, every_vr) = (variables - 2, variables - 1);
    m.set_string(folder_vr, out.to_str().unwrap()).unwrap();
    m.set_integer(every_vr, 2).unwrap();
    let omega = 1e-4 / L;
    upright(&mut m, omega);
    m.prepare_outputs().unwrap();
    let flux = m.get_real(variables - 6);
    let h = 1e-3;
    m.do_step(0.0, h, &Logger::silent()).unwrap();
    let state = postcard::to_allocvec(&m).unwrap();
    m.do_step(h, h, &Logger::silent()).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["asl_000000.vtk", "cilium1_000000.vtk", "flow_000000.png"]
    );
    for name in &names {
        let bytes = std::fs::metadata(out.join(name)).unwrap().len();
        println!("{name}: {bytes} bytes");
        assert!(bytes > 10_000, "{name}: {bytes} bytes");
    }
    if let Some(keep) = std::env::var_os("ASL_SNAPSHOT_PNG") {
        std::fs::copy(out.join("flow_000000.png"), keep).unwrap();
    }

    // The background: the flux through y = const from the file's cell-centred v_y.
    let mut bg = Vtk::open(&out.join("asl_000000.vtk"));
    assert_eq!(bg.line(), "# vtk DataFile Version 3.0");
    assert!(bg.line().contains("t = 0e0 s"));
    bg.expect("BINARY");
    bg.expect("DATASET RECTILINEAR_GRID");
    let dims: Vec<usize> = bg
        .expect("DIMENSIONS")
        .iter()
        .map(|d| d.parse().unwrap())
        .collect();
    assert_eq!(dims, [57, 33, 33]);
    bg.expect("X_COORDINATES");
    let x = bg.floats(dims[0]);
    bg.expect("Y_COORDINATES");
    let y = bg.floats(dims[1]);
    bg.expect("Z_COORDINATES");
    let z = bg.floats(dims[2]);
    let cells = (dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
    assert_eq!(bg.expect("CELL_DATA"), [cells.to_string()]);
    bg.expect("VECTORS velocity float");
    let v = bg.floats(3 * cells);
    let (dy, dz) = (y[1] - y[0], z[1] - z[0]);
    let nx = dims[0] - 1;
    let from_file: f64 = (0..cells)
        .map(|c| v[3 * c + 1] * (x[c % nx + 1] - x[c % nx]) * dy * dz)
        .sum::<f64>()
        / PATCH;
    let difference = (from_file - flux).abs() / flux.abs();
    println!("flux_y {flux:e} m3/s, from the snapshot {from_file:e} (relative {difference:.2e})");
    assert!(difference < 1e-5, "{difference:e}");

    // The cilium grid: points, and the cells next to the membrane moving with it.
    let mut cg = Vtk::open(&out.join("cilium1_000000.vtk"));
    cg.line();
    assert!(cg.line().contains("cilium 1 grid"));
    cg.expect("BINARY");
    cg.expect("DATASET STRUCTURED_GRID");
    let d: Vec<usize> = cg
        .expect("DIMENSIONS")
        .iter()
        .map(|d| d.parse().unwrap())
        .collect();
    let points = d[0] * d[1] * d[2];
    assert_eq!(cg.expect("POINTS"), [points.to_string(), "float".into()]);
    let p = cg.floats(3 * points);
    let cells = (d[0] - 1) * (d[1] - 1) * (d[2] - 1);
    assert_eq!(cg.expect("CELL_DATA"), [cells.to_string()]);
    cg.expect("VECTORS velocity float");
    let u = cg.floats(3 * cells);
    cg.expect("SCALARS pressure float 1");
    cg.expect("LOOKUP_TABLE default");
    let pressure = cg.floats(cells);
    assert!(pressure.iter().all(|p| p.is_finite()));
    // Membrane points (i = 0) of the straight part lie at the radius from the axis x.
    let point = |i: usize, j: usize, k: usize| {
        let n = 3 * (i + d[0] * (j + d[1] * k));
        [p[n], p[n + 1], p[n + 2]]
    };
    let axial = 56;
    let centre = |i: usize, j: usize, k: usize| {
        let corners = (0..8).map(|c| point(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2)));
        corners.fold([0.0; 3], |s, c| std::array::from_fn(|a| s[a] + c[a] / 8.0))
    };
    let off_axis =
        |q: [f64; 3]| ((q[1] - PATCH / 2.0).powi(2) + (q[2] - PATCH / 2.0).powi(2)).sqrt();
    let mut worst_radius: f64 = 0.0;
    let mut worst_slip: f64 = 0.0;
    let mut checked = 0;
    let nj = d[1] - 1;
    for k in 0..axial {
        // The straight part, clear of the base collar and of the tip cap.
        if !(2.5e-6..6.5e-6).contains(&point(0, 0, k)[0]) {
            continue;
        }
        for j in 0..nj {
            worst_radius = worst_radius.max((off_axis(point(0, j, k)) - RADIUS).abs() / RADIUS);
        }
        // Around the ring of cells i, the mean of v_y and of ln(r / a) at the cell centres.
        // About a slender rod moving across its axis the flow is the 2D Stokeslet and doublet
        // (u = F/(4 pi mu) [-ln r I + x x^T / r^2] + doublet); their mean around the rod is
        // linear in ln r, so the two innermost rings extrapolate to the membrane exactly in
        // that limit. The membrane moves at v_y = omega x.
        let ring = |i: usize| {
            let (mut v, mut l, mut x) = (0.0, 0.0, 0.0);
            for j in 0..nj {
                let c = centre(i, j, k);
                v += u[3 * (i + (d[0] - 1) * (j + nj * k)) + 1] / nj as f64;
                l += (off_axis(c) / RADIUS).ln() / nj as f64;
                x += c[0] / nj as f64;
            }
            (v, l, x)
        };
        let ((v0, l0, x0), (v1, l1, x1)) = (ring(0), ring(1));
        let wall = v0 - (v1 - v0) * l0 / (l1 - l0);
        let x = x0 - (x1 - x0) * l0 / (l1 - l0);
        worst_slip = worst_slip.max((wall - omega * x).abs() / (omega * x));
        checked += 1;
    }
    println!(
        "membrane radius error {worst_radius:.2e}; the ring-mean v_y extrapolated (in ln r) to \
         the membrane from the two innermost rings against the membrane's v_y = omega x: largest difference \
         {worst_slip:.3e} of the local speed ({checked} rings)"
    );
    assert!(checked > 20);
    assert!(worst_radius < 1e-5, "{worst_radius:e}");
    assert!(worst_slip < 0.02, "{worst_slip:e}");

    // A restored state writes its snapshot (step 2) without changing its outputs.
    let mut restored: AslFmu = postcard::from_bytes(&state).unwrap();
    let before: Vec<u64> = (0..variables - 2)
        .map(|v| restored.get_real(v).to_bits())
        .collect();
    restored.do_step(h, h, &Logger::silent()).unwrap();
    assert!(out.join("asl_000000.vtk").exists());
    let after: Vec<u64> = (0..variables - 2)
        .map(|v| restored.get_real(v).to_bits())
        .collect();
    assert_eq!(before, after);
    restored.do_step(2.0 * h, h, &Logger::silent()).unwrap();
    assert!(out.join("asl_000002.vtk").exists());
    assert!(out.join("cilium1_000002.vtk").exists());
}

#[test]
fn a_folder_that_cannot_be_made_is_an_error_naming_the_parameter() {
    let (mut m, variables) = model();
    let file = tempfile::NamedTempFile::new().unwrap();
    let bad = file.path().join("snapshots");
    m.set_string(variables - 2, bad.to_str().unwrap()).unwrap();
    match m.do_step(0.0, 1e-3, &Logger::silent()) {
        Err(ModelError::InvalidValue {
            variable, expected, ..
        }) => {
            println!("snapshot_folder: {expected}");
            assert_eq!(variable, "snapshot_folder");
            assert!(expected.contains("snapshots"), "{expected}");
        }
        other => panic!("expected an error naming snapshot_folder, got {other:?}"),
    }
    assert!(matches!(
        m.set_integer(variables - 1, 0),
        Err(ModelError::InvalidValue { .. })
    ));
}
