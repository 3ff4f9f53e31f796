//! FMUs that must be refused: an entry escaping the extraction folder, a missing binary, a
//! modelIdentifier that names no binary, a GUID the binary does not know. Each is a rewritten
//! copy of `target/fmu/Oscillator.fmu`.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::rc::Rc;

use metachron::loader::{FmuArchive, LoadError};

/// Copies the Oscillator FMU to `dir/name`, passing each entry through `edit` (which may
/// rename it, change its bytes or drop it) and appending `extra` entries.
fn rewrite(
    dir: &Path,
    name: &str,
    edit: impl Fn(&str, Vec<u8>) -> Option<(String, Vec<u8>)>,
    extra: &[(&str, &[u8])],
) -> PathBuf {
    let source = std::fs::File::open(common::fmu("Oscillator")).expect("Oscillator.fmu");
    let mut archive = zip::ZipArchive::new(source).expect("zip");
    let path = dir.join(name);
    let mut out = zip::ZipWriter::new(std::fs::File::create(&path).expect("create"));
    let options = zip::write::SimpleFileOptions::default();
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("entry");
        let entry_name = entry.name().expect("name").into_owned();
        if entry.is_dir() {
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read");
        if let Some((new_name, new_bytes)) = edit(&entry_name, bytes) {
            out.start_file(new_name, options).expect("start");
            out.write_all(&new_bytes).expect("write");
        }
    }
    for (name, bytes) in extra {
        out.start_file(*name, options).expect("start");
        out.write_all(bytes).expect("write");
    }
    out.finish().expect("finish");
    path
}

fn keep(name: &str, bytes: Vec<u8>) -> Option<(String, Vec<u8>)> {
    Some((name.to_owned(), bytes))
}

#[test]
fn the_original_loads_without_warnings() {
    let archive = FmuArchive::open(&common::fmu("Oscillator")).expect("loads");
    assert_eq!(archive.model_identifier(), "Oscillator");
    assert!(archive.warnings().is_empty(), "{:?}", archive.warnings());
    let archive = Rc::new(archive);
    archive
        .instantiate("oscillator", false)
        .expect("instantiates");
}

#[test]
fn entry_escaping_the_folder_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for evil in [
        "../escaped.txt",
        "resources/../../escaped.txt",
        "/tmp/metachron-absolute.txt",
    ] {
        let path = rewrite(dir.path(), "slip.fmu", keep, &[(evil, b"gotcha")]);
        let mut crafted = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let last = crafted.len() - 1;
        assert_eq!(
            crafted.by_index(last).unwrap().name_raw(),
            evil.as_bytes(),
            "crafted as intended"
        );
        let error = FmuArchive::open(&path).expect_err("zip slip");
        assert!(matches!(error, LoadError::EntryEscapes { .. }), "{error:?}");
        let message = error.to_string();
        assert!(
            message.contains(&format!("ZIP entry `{evil}` escapes the extraction folder")),
            "{message}"
        );
        assert!(
            message.starts_with(&path.display().to_string()),
            "names the file: {message}"
        );
    }
    assert!(!dir.path().join("escaped.txt").exists());
}

#[test]
fn missing_binary_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = rewrite(
        dir.path(),
        "nobinary.fmu",
        |name, bytes| (!name.starts_with("binaries/")).then(|| (name.to_owned(), bytes)),
        &[],
    );
    let message = FmuArchive::open(&path).expect_err("no binary").to_string();
    assert!(
        message.contains("missing binary `binaries/linux64/Oscillator.so` for modelIdentifier `Oscillator`; binaries/linux64/ holds nothing"),
        "{message}"
    );
}

#[test]
fn model_identifier_mismatch_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = rewrite(
        dir.path(),
        "renamed.fmu",
        |name, bytes| {
            if name == "modelDescription.xml" {
                let text = String::from_utf8(bytes).unwrap();
                assert!(text.contains("modelIdentifier=\"Oscillator\""));
                let text = text.replace(
                    "modelIdentifier=\"Oscillator\"",
                    "modelIdentifier=\"Pendulum\"",
                );
                Some((name.to_owned(), text.into_bytes()))
            } else {
                Some((name.to_owned(), bytes))
            }
        },
        &[],
    );
    let message = FmuArchive::open(&path).expect_err("mismatch").to_string();
    assert!(
        message.contains("missing binary `binaries/linux64/Pendulum.so` for modelIdentifier `Pendulum`; binaries/linux64/ holds Oscillator.so"),
        "{message}"
    );
}

#[test]
fn guid_mismatch_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fake = "{00000000-0000-0000-0000-000000000000}";
    let path = rewrite(
        dir.path(),
        "guid.fmu",
        |name, bytes| {
            if name == "modelDescription.xml" {
                let text = String::from_utf8(bytes).unwrap();
                let start = text.find("guid=\"").unwrap() + 6;
                let end = start + text[start..].find('"').unwrap();
                let text = format!("{}{fake}{}", &text[..start], &text[end..]);
                Some((name.to_owned(), text.into_bytes()))
            } else {
                Some((name.to_owned(), bytes))
            }
        },
        &[],
    );
    let archive = Rc::new(FmuArchive::open(&path).expect("the archive itself is fine"));
    assert_eq!(archive.guid(), fake);
    let error = archive
        .instantiate("oscillator", false)
        .expect_err("GUID mismatch");
    assert!(matches!(error, LoadError::GuidMismatch { .. }), "{error:?}");
    let message = error.to_string();
    assert!(
        message.contains(&format!("GUID mismatch: the binary rejected guid `{fake}` of modelDescription.xml (instance `oscillator`)")),
        "{message}"
    );
}

#[test]
fn validation_problems_are_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let path = rewrite(
        dir.path(),
        "badname.fmu",
        |name, bytes| {
            if name == "modelDescription.xml" {
                let text = String::from_utf8(bytes)
                    .unwrap()
                    .replace("name=\"x0\"", "name=\"x0[\"");
                Some((name.to_owned(), text.into_bytes()))
            } else {
                Some((name.to_owned(), bytes))
            }
        },
        &[],
    );
    let archive = Rc::new(FmuArchive::open(&path).expect("loads despite the problem"));
    assert!(
        archive
            .warnings()
            .iter()
            .any(|w| w.contains("x0[") && w.contains("structured naming convention")),
        "{:?}",
        archive.warnings()
    );
    archive
        .instantiate("oscillator", false)
        .expect("still usable");
}

/// Rollback through the loader's FMU-state slot: save at t, step on, restore, step again:
/// bit-identical outputs; and saving again reuses the slot.
#[test]
fn state_round_trip_through_the_loader() {
    use metachron::slave::Slave;
    let archive = Rc::new(FmuArchive::open(&common::fmu("Oscillator")).unwrap());
    let mut osc = archive.instantiate("oscillator", false).unwrap();
    let d = osc.description().clone();
    let vr = |name: &str| d.variable(name).unwrap().1.value_reference;
    let (f, x, v) = (vr("F"), vr("x"), vr("v"));
    osc.setup(0.0, 10.0).unwrap();
    osc.exit_initialization().unwrap();
    osc.set_real(&[f], &[0.3]).unwrap();
    osc.do_step(0.0, 0.1, false).unwrap();
    osc.save_state().unwrap();
    let mut first = [0.0; 2];
    for k in 0..3 {
        osc.do_step(0.1 + 0.1 * k as f64, 0.1, false).unwrap();
    }
    osc.get_real(&[x, v], &mut first).unwrap();
    for _ in 0..2 {
        osc.restore_state().unwrap();
        for k in 0..3 {
            osc.do_step(0.1 + 0.1 * k as f64, 0.1, false).unwrap();
        }
        let mut again = [0.0; 2];
        osc.get_real(&[x, v], &mut again).unwrap();
        assert_eq!(first.map(f64::to_bits), again.map(f64::to_bits));
        // Back to t = 0.1 and save there again, overwriting the slot in place.
        osc.restore_state().unwrap();
        osc.save_state().unwrap();
    }
    osc.terminate().unwrap();
}
