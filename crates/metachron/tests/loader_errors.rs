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
