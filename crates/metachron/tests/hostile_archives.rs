//! The loader against hostile archives: zip bombs (entry, total and ratio limits, a header
//! that lies about a size), a flood of entries, symbolic links, duplicate entries, names that
//! leave the extraction folder, malformed or huge `modelDescription.xml`, missing or wrong
//! binaries. Each archive is built here with the `zip` crate (most from the entries of
//! `target/fmu/Oscillator.fmu`), loaded with `FmuArchive::open_with` into a folder of the
//! test's own sandbox, and must give an error naming the archive, the entry and the rule or
//! limit; the sandbox (the archive's folder and the parent of the extraction folder) must be
//! listed the same after as before.

mod common;

use std::collections::BTreeMap;
use std::io::{Cursor, Read, Write};
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::OnceLock;

use metachron::loader::{
    ArchiveLimits, FmuArchive, LoadError, MAX_COMPRESSION_RATIO, MAX_ENTRIES, MAX_ENTRY_SIZE,
    MAX_MODEL_DESCRIPTION_SIZE, MAX_TOTAL_SIZE, Measured,
};
use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

/// The files of the Oscillator FMU, by entry name.
fn oscillator() -> &'static [(String, Vec<u8>)] {
    static FILES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    FILES.get_or_init(|| {
        let file = std::fs::File::open(common::fmu("Oscillator")).expect("Oscillator.fmu");
        let mut archive = zip::ZipArchive::new(file).expect("zip");
        let mut files = Vec::new();
        for i in 0..archive.len() {
            let mut entry = archive.by_index(i).expect("entry");
            if entry.is_dir() {
                continue;
            }
            let name = entry.name().expect("name").into_owned();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).expect("read");
            files.push((name, bytes));
        }
        files
    })
}

/// The Oscillator's `modelDescription.xml`.
fn model_description() -> String {
    let (_, bytes) = oscillator()
        .iter()
        .find(|(name, _)| name == "modelDescription.xml")
        .expect("modelDescription.xml");
    String::from_utf8(bytes.clone()).expect("UTF-8")
}

/// Deflated entries.
fn deflated() -> SimpleFileOptions {
    SimpleFileOptions::default().compression_method(CompressionMethod::Deflated)
}

/// A ZIP archive in memory, entries added in order.
struct Builder(zip::ZipWriter<Cursor<Vec<u8>>>);

impl Builder {
    fn new() -> Self {
        Builder(zip::ZipWriter::new(Cursor::new(Vec::new())))
    }

    /// The Oscillator FMU with `edit` applied to each file (rename, change, or drop it).
    fn oscillator(edit: impl Fn(&str, &[u8]) -> Option<(String, Vec<u8>)>) -> Self {
        let mut builder = Builder::new();
        for (name, bytes) in oscillator() {
            if let Some((name, bytes)) = edit(name, bytes) {
                builder = builder.file(&name, &bytes);
            }
        }
        builder
    }

    fn file(self, name: &str, bytes: &[u8]) -> Self {
        self.file_with(name, bytes, deflated())
    }

    fn file_with(mut self, name: &str, bytes: &[u8], options: SimpleFileOptions) -> Self {
        self.0.start_file(name, options).expect("start");
        self.0.write_all(bytes).expect("write");
        self
    }

    /// An entry of `size` zero bytes, written in chunks.
    fn zeros(mut self, name: &str, size: u64, options: SimpleFileOptions) -> Self {
        self.0.start_file(name, options).expect("start");
        let chunk = vec![0u8; 1 << 20];
        let mut left = size;
        while left > 0 {
            let n = left.min(chunk.len() as u64) as usize;
            self.0.write_all(&chunk[..n]).expect("write");
            left -= n as u64;
        }
        self
    }

    fn symlink(mut self, name: &str, target: &str) -> Self {
        self.0
            .add_symlink(name, target, SimpleFileOptions::default())
            .expect("symlink");
        self
    }

    fn bytes(self) -> Vec<u8> {
        self.0.finish().expect("finish").into_inner()
    }
}

/// zstd-compressed entries (level 1), which pack zeros far tighter than Deflate's 1032:1.
fn zstd() -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(CompressionMethod::Zstd)
        .compression_level(Some(1))
}

/// Deterministic incompressible bytes.
fn noise(n: usize) -> Vec<u8> {
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 24) as u8
        })
        .collect()
}

/// The offsets of the local and central headers of entry `name` in `zip`.
fn headers(zip: &[u8], name: &str) -> (usize, usize) {
    let find = |signature: u32, name_len_at: usize, name_at: usize| {
        (0..zip.len().saturating_sub(name_at))
            .find(|&at| {
                zip[at..at + 4] == signature.to_le_bytes()
                    && u16::from_le_bytes([zip[at + name_len_at], zip[at + name_len_at + 1]])
                        as usize
                        == name.len()
                    && zip.get(at + name_at..at + name_at + name.len()) == Some(name.as_bytes())
            })
            .unwrap_or_else(|| panic!("no header of `{name}`"))
    };
    (find(0x0403_4b50, 26, 30), find(0x0201_4b50, 28, 46))
}

/// Rewrites the declared compressed and/or uncompressed size of entry `name`, in its local and
/// central headers.
fn declare(zip: &mut [u8], name: &str, compressed: Option<u32>, uncompressed: Option<u32>) {
    let (local, central) = headers(zip, name);
    for (at, field) in [
        (local + 18, compressed),
        (local + 22, uncompressed),
        (central + 20, compressed),
        (central + 24, uncompressed),
    ] {
        if let Some(value) = field {
            zip[at..at + 4].copy_from_slice(&value.to_le_bytes());
        }
    }
}

/// Renames entry `from` to `to` (same length) in its local and central headers.
fn rename(zip: &mut [u8], from: &str, to: &str) {
    assert_eq!(from.len(), to.len());
    let (local, central) = headers(zip, from);
    zip[local + 30..local + 30 + to.len()].copy_from_slice(to.as_bytes());
    zip[central + 46..central + 46 + to.len()].copy_from_slice(to.as_bytes());
}

/// A folder holding the archive and, in `extract/`, the extraction folders.
struct Sandbox {
    dir: tempfile::TempDir,
}

impl Sandbox {
    fn new() -> Self {
        let dir = tempfile::tempdir().expect("tempdir");
        std::fs::create_dir(dir.path().join("extract")).expect("extract/");
        Sandbox { dir }
    }

    fn root(&self) -> &Path {
        self.dir.path()
    }

    fn extract(&self) -> PathBuf {
        self.root().join("extract")
    }

    /// Writes `bytes` as `name` in the sandbox.
    fn archive(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let path = self.root().join(name);
        std::fs::write(&path, bytes).expect("write archive");
        path
    }

    /// Every file and folder below the sandbox with its size.
    fn listing(&self) -> BTreeMap<PathBuf, u64> {
        fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, u64>) {
            for entry in std::fs::read_dir(dir).expect("read_dir") {
                let entry = entry.expect("entry");
                let path = entry.path();
                let meta = std::fs::symlink_metadata(&path).expect("metadata");
                out.insert(path.strip_prefix(root).unwrap().to_owned(), meta.len());
                if meta.is_dir() {
                    walk(root, &path, out);
                }
            }
        }
        let mut out = BTreeMap::new();
        walk(self.root(), self.root(), &mut out);
        out
    }

    /// Opens `archive` with `limits`, which must fail, leaving the sandbox as it was; the
    /// message must start with the archive's path.
    fn refuse(&self, archive: &Path, limits: &ArchiveLimits) -> LoadError {
        let before = self.listing();
        let error = FmuArchive::open_with(archive, limits, &self.extract())
            .expect_err("the archive must be refused");
        assert_eq!(self.listing(), before, "the sandbox changed: {error}");
        let message = error.to_string();
        assert!(
            message.starts_with(&format!("{}: ", archive.display())),
            "names the archive: {message}"
        );
        error
    }

    /// Opens `archive` (it must be accepted), passes it to `check`, drops it, and checks that
    /// the sandbox is as it was.
    fn accept(&self, archive: &Path, limits: &ArchiveLimits, check: impl FnOnce(Rc<FmuArchive>)) {
        let before = self.listing();
        let opened = FmuArchive::open_with(archive, limits, &self.extract()).expect("accepted");
        assert!(opened.extraction_folder().starts_with(self.extract()));
        check(Rc::new(opened));
        assert_eq!(self.listing(), before, "the sandbox changed");
    }
}

const DEFAULT: ArchiveLimits = ArchiveLimits::DEFAULT;

fn contains(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(message.contains(part), "`{part}` missing from: {message}");
    }
}

#[test]
fn the_oscillator_rebuilt_here_loads_and_runs_and_leaves_nothing() {
    let sandbox = Sandbox::new();
    let path = sandbox.archive("ok.fmu", &Builder::oscillator(keep).bytes());
    sandbox.accept(&path, &DEFAULT, |archive| {
        assert_eq!(archive.model_identifier(), "Oscillator");
        assert!(
            archive
                .binary_path()
                .starts_with(archive.extraction_folder())
        );
        archive.instantiate("osc", false).expect("instantiates");
    });
}

fn keep(name: &str, bytes: &[u8]) -> Option<(String, Vec<u8>)> {
    Some((name.to_owned(), bytes.to_vec()))
}

#[test]
fn the_limits_are_the_documented_constants() {
    assert_eq!(MAX_ENTRIES, 10_000);
    assert_eq!(MAX_ENTRY_SIZE, 256 << 20);
    assert_eq!(MAX_TOTAL_SIZE, 1 << 30);
    assert_eq!(MAX_COMPRESSION_RATIO, 1000);
    assert_eq!(MAX_MODEL_DESCRIPTION_SIZE, 64 << 20);
    assert_eq!(ArchiveLimits::default(), DEFAULT);
}

#[test]
fn an_entry_over_the_entry_limit_is_refused_before_anything_is_written() {
    let sandbox = Sandbox::new();
    let size = MAX_ENTRY_SIZE + 1;
    // Incompressible at the ratio limit? zeros are far over it; the size is checked first.
    let zip = Builder::oscillator(keep)
        .zeros("resources/big.bin", size, zstd())
        .bytes();
    let path = sandbox.archive("big.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    assert!(
        matches!(
            error,
            LoadError::EntryTooLarge { limit: MAX_ENTRY_SIZE, measured: Measured::Declared(n), .. } if n == size
        ),
        "{error:?}"
    );
    contains(
        &error.to_string(),
        &[
            "ZIP entry `resources/big.bin` unpacks to more than 268435456 bytes (256.00 MiB), the limit for one entry (loader::MAX_ENTRY_SIZE): its header declares 268435457 bytes",
            "refusing it as a possible zip bomb",
            "ArchiveLimits",
        ],
    );
}

#[test]
fn entries_over_the_total_limit_are_refused_at_the_entry_that_passes_it() {
    let sandbox = Sandbox::new();
    // Five entries whose headers declare 220 MiB each (1 MiB compressed: a ratio of 220),
    // each under the entry limit, 1100 MiB in all.
    let part: u64 = 220 << 20;
    let mut builder = Builder::oscillator(keep);
    for k in 1..=5 {
        builder = builder.file(&format!("resources/part{k}.bin"), b"part");
    }
    let mut zip = builder.bytes();
    for k in 1..=5 {
        let name = format!("resources/part{k}.bin");
        declare(&mut zip, &name, Some(1 << 20), Some(part as u32));
    }
    let path = sandbox.archive("total.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    let expected_total = oscillator()
        .iter()
        .map(|(_, b)| b.len() as u64)
        .sum::<u64>()
        + 5 * part;
    assert!(
        matches!(
            &error,
            LoadError::TotalTooLarge { entry, limit: MAX_TOTAL_SIZE, measured: Measured::Declared(n), .. }
                if entry == "resources/part5.bin" && *n == expected_total
        ),
        "{error:?}"
    );
    contains(
        &error.to_string(),
        &[
            "the archive unpacks to more than 1073741824 bytes (1.00 GiB) in all (loader::MAX_TOTAL_SIZE), passed at ZIP entry `resources/part5.bin`: its header declares",
            "refusing it as a possible zip bomb",
        ],
    );
    // Honest headers, against a total limit of 4 MiB: five entries of 1 MiB of noise.
    let mut builder = Builder::oscillator(keep);
    for k in 1..=5 {
        builder = builder.file(&format!("resources/part{k}.bin"), &noise(1 << 20));
    }
    let path = sandbox.archive("honest.fmu", &builder.bytes());
    let limits = ArchiveLimits {
        total_size: 4 << 20,
        ..DEFAULT
    };
    let base: u64 = oscillator().iter().map(|(_, b)| b.len() as u64).sum();
    let k = (1..=5u64).find(|k| base + (k << 20) > 4 << 20).unwrap();
    let error = sandbox.refuse(&path, &limits);
    assert!(
        matches!(
            &error,
            LoadError::TotalTooLarge { entry, measured: Measured::Declared(n), .. }
                if *entry == format!("resources/part{k}.bin") && *n == base + (k << 20)
        ),
        "{error:?}"
    );
    // Under a limit of exactly what it unpacks to, the same archive loads.
    let limits = ArchiveLimits {
        total_size: base + (5 << 20),
        ..DEFAULT
    };
    sandbox.accept(&path, &limits, |_| {});
}

#[test]
fn a_declared_ratio_over_the_limit_is_refused() {
    let sandbox = Sandbox::new();
    let size = 8 << 20;
    let zip = Builder::oscillator(keep)
        .zeros("resources/zeros.bin", size, zstd())
        .bytes();
    let path = sandbox.archive("ratio.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    let LoadError::RatioTooHigh {
        entry,
        limit,
        unpacked,
        packed,
        declared,
        ..
    } = &error
    else {
        panic!("{error:?}")
    };
    assert_eq!(
        (entry.as_str(), *limit, *unpacked, *declared),
        ("resources/zeros.bin", MAX_COMPRESSION_RATIO, size, true)
    );
    assert!(size > 1000 * packed, "{size} from {packed}");
    contains(
        &error.to_string(),
        &[
            "ZIP entry `resources/zeros.bin` has a compression ratio over 1000 (loader::MAX_COMPRESSION_RATIO, for entries over 1048576 bytes (1.00 MiB)): 8388608 bytes (8.00 MiB) from",
            "(declared by its header)",
        ],
    );
    // Under the floor any ratio passes: 1 MiB of zeros, the same way.
    let zip = Builder::oscillator(keep)
        .zeros("resources/zeros.bin", 1 << 20, zstd())
        .bytes();
    let path = sandbox.archive("small.fmu", &zip);
    sandbox.accept(&path, &DEFAULT, |_| {});
}

#[test]
fn a_ratio_hidden_by_a_lying_compressed_size_is_counted_while_unpacking() {
    let sandbox = Sandbox::new();
    let size: u64 = 64 << 20;
    // The zeros entry, then 2 MiB of noise; the zeros' header then claims that their data
    // runs over the noise, a declared ratio of about 32.
    let noise = noise(2 << 20);
    let mut zip = Builder::new()
        .zeros("zeros.bin", size, zstd())
        .file_with(
            "noise.bin",
            &noise,
            SimpleFileOptions::default().compression_method(CompressionMethod::Stored),
        )
        .bytes();
    declare(&mut zip, "zeros.bin", Some(noise.len() as u32), None);
    let path = sandbox.archive("hidden.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    let LoadError::RatioTooHigh {
        entry,
        unpacked,
        packed,
        declared,
        ..
    } = &error
    else {
        panic!("{error:?}")
    };
    assert_eq!((entry.as_str(), *declared), ("zeros.bin", false));
    assert!(
        *unpacked > 1000 * packed && *unpacked < size,
        "stopped at {unpacked} bytes from {packed}"
    );
    contains(&error.to_string(), &["(counted while unpacking)"]);
}

#[test]
fn an_entry_larger_than_its_header_declares_is_stopped() {
    let sandbox = Sandbox::new();
    let noise = noise(2 << 20);
    for (label, options) in [
        (
            "stored",
            SimpleFileOptions::default().compression_method(CompressionMethod::Stored),
        ),
        ("deflated", deflated()),
    ] {
        let mut zip = Builder::oscillator(keep)
            .file_with("resources/liar.bin", &noise, options)
            .bytes();
        declare(&mut zip, "resources/liar.bin", None, Some(1000));
        let path = sandbox.archive(&format!("liar-{label}.fmu"), &zip);
        let error = sandbox.refuse(&path, &DEFAULT);
        assert!(
            matches!(&error, LoadError::SizeMismatch { entry, declared: 1000, .. } if entry == "resources/liar.bin"),
            "{label}: {error:?}"
        );
        contains(
            &error.to_string(),
            &[
                "ZIP entry `resources/liar.bin` unpacks to more than the 1000 bytes its header declares",
            ],
        );
    }
}

#[test]
fn more_entries_than_the_limit_are_refused() {
    let sandbox = Sandbox::new();
    let mut builder = Builder::oscillator(keep);
    let files = oscillator().len();
    for k in 0..=(MAX_ENTRIES - files) {
        builder = builder.file_with(
            &format!("resources/{k}.txt"),
            b"",
            SimpleFileOptions::default().compression_method(CompressionMethod::Stored),
        );
    }
    let path = sandbox.archive("many.fmu", &builder.bytes());
    let error = sandbox.refuse(&path, &DEFAULT);
    assert!(
        matches!(error, LoadError::TooManyEntries { entries, limit: MAX_ENTRIES, .. } if entries == MAX_ENTRIES + 1),
        "{error:?}"
    );
    contains(
        &error.to_string(),
        &["the archive has 10001 entries, more than the limit of 10000 (loader::MAX_ENTRIES)"],
    );
    // At the limit it loads: the Oscillator's own entries with the limit set to their count.
    let path = sandbox.archive("ok.fmu", &Builder::oscillator(keep).bytes());
    let limits = ArchiveLimits {
        entries: files,
        ..DEFAULT
    };
    sandbox.accept(&path, &limits, |_| {});
    let limits = ArchiveLimits {
        entries: files - 1,
        ..DEFAULT
    };
    sandbox.refuse(&path, &limits);
}

#[test]
fn symbolic_links_are_refused() {
    let sandbox = Sandbox::new();
    let outside = sandbox.root().join("outside.txt");
    for (name, target) in [
        ("resources/link", outside.to_str().unwrap()),
        ("resources/up", "../../.."),
        (
            "binaries/linux64/Oscillator.so",
            "/usr/lib/x86_64-linux-gnu/libc.so.6",
        ),
    ] {
        let zip = Builder::oscillator(|n, b| (n != name).then(|| (n.to_owned(), b.to_vec())))
            .symlink(name, target)
            // A file through the link, if it were created and followed.
            .file(&format!("{name}/through.txt"), b"gotcha")
            .bytes();
        let path = sandbox.archive("link.fmu", &zip);
        let error = sandbox.refuse(&path, &DEFAULT);
        assert!(
            matches!(&error, LoadError::Symlink { entry, .. } if entry == name),
            "{error:?}"
        );
        contains(
            &error.to_string(),
            &[
                &format!("ZIP entry `{name}` is a symbolic link (unix mode S_IFLNK)"),
                "repack the FMU with the file itself in place of the link",
            ],
        );
        assert!(!outside.exists());
    }
}

#[test]
fn duplicate_entries_are_refused() {
    let sandbox = Sandbox::new();
    // The same name twice (the zip writer refuses it: rename a second entry in place).
    let mut zip = Builder::oscillator(keep)
        .file("resources/one.txt", b"first")
        .file("resources/two.txt", b"second")
        .bytes();
    rename(&mut zip, "resources/two.txt", "resources/one.txt");
    let path = sandbox.archive("twice.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    assert!(
        matches!(&error, LoadError::DuplicateEntry { first, entry, .. } if first == "resources/one.txt" && entry == first),
        "{error:?}"
    );
    contains(
        &error.to_string(),
        &[
            "ZIP entry `resources/one.txt` appears more than once",
            "repack the FMU with each file once",
        ],
    );
    // Names that unpack to the same file.
    for (first, second) in [
        ("resources/a.txt", "resources/./a.txt"),
        ("./resources/a.txt", "resources/a.txt"),
        ("resources/a.txt", "resources//a.txt"),
        ("resources/a.txt", "resources\\a.txt"),
        ("resources/a.txt", "Resources/A.TXT"),
        ("modelDescription.xml", "MODELDESCRIPTION.XML"),
    ] {
        let zip = Builder::oscillator(|n, b| {
            (n != first && n != second).then(|| (n.to_owned(), b.to_vec()))
        })
        .file(first, b"first")
        .file(second, b"second")
        .bytes();
        let path = sandbox.archive("same.fmu", &zip);
        let error = sandbox.refuse(&path, &DEFAULT);
        assert!(
            matches!(&error, LoadError::DuplicateEntry { first: f, entry, .. } if f == first && entry == second),
            "{first} / {second}: {error:?}"
        );
        contains(
            &error.to_string(),
            &[&format!(
                "ZIP entries `{first}` and `{second}` unpack to the same file (names are compared without `.` components and ignoring case"
            )],
        );
    }
    // A file where another entry needs a folder, both ways round.
    for (first, second, folder, file) in [
        (
            "resources/x",
            "resources/x/y.txt",
            "resources/x/y.txt",
            "resources/x",
        ),
        (
            "resources/x/y.txt",
            "Resources/X",
            "resources/x/y.txt",
            "Resources/X",
        ),
    ] {
        let zip = Builder::oscillator(keep)
            .file(first, b"1")
            .file(second, b"2")
            .bytes();
        let path = sandbox.archive("conflict.fmu", &zip);
        let error = sandbox.refuse(&path, &DEFAULT);
        assert!(
            matches!(&error, LoadError::PathConflict { entry, file: f, .. } if entry == folder && f == file),
            "{first} / {second}: {error:?}"
        );
        contains(
            &error.to_string(),
            &[&format!(
                "ZIP entry `{folder}` and the file entry `{file}` conflict"
            )],
        );
    }
}

#[test]
fn names_that_leave_the_extraction_folder_are_refused() {
    let sandbox = Sandbox::new();
    let absolute = sandbox.root().join("absolute.txt");
    let absolute = absolute.to_str().unwrap();
    let windows = format!("\\{}", &absolute[1..].replace('/', "\\"));
    for (name, rule) in [
        ("../escaped.txt", "it has a `..` component"),
        ("resources/../../escaped.txt", "it has a `..` component"),
        (
            "resources/../modelDescription.xml",
            "it has a `..` component",
        ),
        ("..\\..\\escaped.txt", "it has a `..` component"),
        ("resources\\..\\..\\escaped.txt", "it has a `..` component"),
        (absolute, "it is an absolute path"),
        (&windows, "it is an absolute path"),
        ("\\\\server\\share\\escaped.txt", "it is an absolute path"),
        (
            "C:\\escaped.txt",
            "it has a colon: a Windows drive letter or stream like `C:`",
        ),
        (
            "C:escaped.txt",
            "it has a colon: a Windows drive letter or stream like `C:`",
        ),
        (
            "resources/C:/escaped.txt",
            "it has a colon: a Windows drive letter or stream like `C:`",
        ),
        (
            "resources/a.txt:stream",
            "it has a colon: a Windows drive letter or stream like `C:`",
        ),
        (
            "resources/\u{1b}[2J.txt",
            "it contains a NUL or control character",
        ),
        ("./", "it names no file or folder"),
    ] {
        let zip = Builder::oscillator(keep).file(name, b"gotcha").bytes();
        let path = sandbox.archive("slip.fmu", &zip);
        let error = sandbox.refuse(&path, &DEFAULT);
        // Control characters are shown escaped.
        let shown = name.replace('\u{1b}', "\\u{1b}");
        assert!(
            matches!(&error, LoadError::EntryEscapes { entry, rule: r, .. } if *entry == shown && *r == rule),
            "{name}: {error:?}"
        );
        contains(
            &error.to_string(),
            &[&format!(
                "ZIP entry `{shown}` escapes the extraction folder ({rule})"
            )],
        );
    }
    // A NUL in a name (the writer refuses it: patch it in).
    let mut zip = Builder::oscillator(keep)
        .file("resources/aXb", b"gotcha")
        .bytes();
    rename(&mut zip, "resources/aXb", "resources/a\0b");
    let path = sandbox.archive("nul.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    assert!(
        matches!(&error, LoadError::EntryEscapes { entry, rule: "it contains a NUL or control character", .. } if entry == "resources/a\\u{0}b"),
        "{error:?}"
    );
    assert!(!Path::new(absolute).exists());
}

/// The Oscillator with `modelDescription.xml` replaced by `text` (removed when `None`).
fn with_model_description(text: Option<&[u8]>) -> Vec<u8> {
    Builder::oscillator(|name, bytes| match name {
        "modelDescription.xml" => text.map(|t| (name.to_owned(), t.to_vec())),
        _ => Some((name.to_owned(), bytes.to_vec())),
    })
    .bytes()
}

#[test]
fn malformed_model_descriptions_are_refused() {
    let sandbox = Sandbox::new();
    let original = model_description();
    let truncated = &original[..original.len() / 2];
    let wrong_root = original
        .replacen("<fmiModelDescription", "<modelDescription", 1)
        .replace("</fmiModelDescription>", "</modelDescription>");
    let version_3 = original.replacen("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", 1);
    let no_version = original.replacen("fmiVersion=\"2.0\"", "", 1);
    let start = original.find("<CoSimulation").expect("CoSimulation");
    let end = start + original[start..].find("/>").expect("/>") + 2;
    assert!(!original[start..end].contains('>') || original[start..end].ends_with("/>"));
    let no_cosimulation = format!("{}{}", &original[..start], &original[end..]);
    let mut latin1 = original.clone().into_bytes();
    let at = latin1.iter().position(|&b| b == b'>').unwrap() + 1;
    latin1.splice(at..at, *b"<!-- \xe9 -->");
    let laughs = original.replacen(
        "<fmiModelDescription",
        "<!DOCTYPE fmiModelDescription [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\"><!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\"><!ENTITY d \"&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;\"><!ENTITY e \"&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;\"><!ENTITY f \"&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;\"><!ENTITY g \"&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;\"><!ENTITY h \"&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;\"><!ENTITY i \"&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;\">]><fmiModelDescription description=\"&i;\"",
        1,
    );
    for (label, text, expected) in [
        (
            "not XML",
            b"this is not XML".as_slice(),
            "modelDescription.xml: not well-formed XML: ",
        ),
        ("empty", b"", "modelDescription.xml: not well-formed XML: "),
        (
            "truncated",
            truncated.as_bytes(),
            "modelDescription.xml: not well-formed XML: ",
        ),
        (
            "wrong root",
            wrong_root.as_bytes(),
            "modelDescription.xml: the root element is <modelDescription>, expected <fmiModelDescription> (FMI 2.0)",
        ),
        (
            "FMI 3.0",
            version_3.as_bytes(),
            "modelDescription.xml: fmiVersion is \"3.0\", expected \"2.0\": metachron loads FMI 2.0 FMUs only",
        ),
        (
            "no fmiVersion",
            no_version.as_bytes(),
            "modelDescription.xml: <fmiModelDescription> has no fmiVersion attribute (expected \"2.0\")",
        ),
        (
            "not UTF-8",
            latin1.as_slice(),
            &format!(
                "modelDescription.xml: not UTF-8 text (invalid byte at offset {})",
                at + 5
            ),
        ),
        (
            "billion laughs",
            laughs.as_bytes(),
            "modelDescription.xml: not well-formed XML: ",
        ),
        (
            "no CoSimulation",
            no_cosimulation.as_bytes(),
            "the FMU does not support co-simulation (no <CoSimulation> element in modelDescription.xml); metachron drives co-simulation FMUs only",
        ),
    ] {
        let path = sandbox.archive("md.fmu", &with_model_description(Some(text)));
        let error = sandbox.refuse(&path, &DEFAULT);
        contains(&error.to_string(), &[expected]);
        if label == "no CoSimulation" {
            assert!(matches!(
                error,
                LoadError::NotCoSimulation {
                    model_exchange: false,
                    ..
                }
            ));
        } else {
            assert!(
                matches!(error, LoadError::ModelDescription { .. }),
                "{label}: {error:?}"
            );
        }
        if label == "truncated" {
            // roxmltree says where it stopped.
            assert!(
                error.to_string().contains("unexpected end of stream"),
                "{error}"
            );
        }
    }
}

#[test]
fn a_missing_model_description_is_refused() {
    let sandbox = Sandbox::new();
    let path = sandbox.archive("none.fmu", &with_model_description(None));
    let error = sandbox.refuse(&path, &DEFAULT);
    contains(
        &error.to_string(),
        &[
            "modelDescription.xml: missing: every FMU has modelDescription.xml at the root of its archive; the file is not an FMU",
        ],
    );
    // Packed from the folder above: everything one level down.
    let zip =
        Builder::oscillator(|name, bytes| Some((format!("Oscillator/{name}"), bytes.to_vec())))
            .bytes();
    let path = sandbox.archive("nested.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    contains(
        &error.to_string(),
        &[
            "(there is `Oscillator/modelDescription.xml`); the file is not an FMU, or was packed from the wrong folder",
        ],
    );
}

#[test]
fn a_huge_model_description_is_refused() {
    let sandbox = Sandbox::new();
    // Padded with a comment to 100 KiB, against a limit of 64 KiB.
    let original = model_description();
    let at = original.find("?>").unwrap() + 2;
    let padded = format!(
        "{}<!--{}-->{}",
        &original[..at],
        " ".repeat(100 << 10),
        &original[at..]
    );
    let path = sandbox.archive("huge.fmu", &with_model_description(Some(padded.as_bytes())));
    let limits = ArchiveLimits {
        model_description_size: 64 << 10,
        ..DEFAULT
    };
    let error = sandbox.refuse(&path, &limits);
    assert!(
        matches!(error, LoadError::ModelDescriptionTooLarge { limit: 65536, measured: Measured::Declared(n), .. } if n == padded.len() as u64),
        "{error:?}"
    );
    contains(
        &error.to_string(),
        &[
            "modelDescription.xml is larger than 65536 bytes, its limit (loader::MAX_MODEL_DESCRIPTION_SIZE): its header declares",
        ],
    );
    // The same file loads under the default limit.
    sandbox.accept(&path, &DEFAULT, |_| {});
    // Under the default limit: a header that claims 65 MiB is refused before unpacking.
    let mut zip = with_model_description(Some(original.as_bytes()));
    declare(&mut zip, "modelDescription.xml", None, Some(65 << 20));
    let path = sandbox.archive("claims.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    assert!(
        matches!(error, LoadError::ModelDescriptionTooLarge { limit: MAX_MODEL_DESCRIPTION_SIZE, measured: Measured::Declared(n), .. } if n == 65 << 20),
        "{error:?}"
    );
}

#[test]
fn binaries_for_another_platform_only_are_refused() {
    let sandbox = Sandbox::new();
    let zip = Builder::oscillator(|name, bytes| {
        Some((
            name.replace(
                "binaries/linux64/Oscillator.so",
                "binaries/win64/Oscillator.dll",
            ),
            bytes.to_vec(),
        ))
    })
    .file("binaries/darwin64/Oscillator.dylib", b"\xcf\xfa\xed\xfe")
    .bytes();
    let path = sandbox.archive("win.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    contains(
        &error.to_string(),
        &[
            "missing binary `binaries/linux64/Oscillator.so` for modelIdentifier `Oscillator`; binaries/linux64/ holds nothing; the FMU has binaries for darwin64, win64 only: export it for linux64",
        ],
    );
    let zip = Builder::oscillator(|name, bytes| {
        (!name.starts_with("binaries/")).then(|| (name.to_owned(), bytes.to_vec()))
    })
    .file("sources/oscillator.c", b"/* sources only */")
    .bytes();
    let path = sandbox.archive("sources.fmu", &zip);
    let error = sandbox.refuse(&path, &DEFAULT);
    contains(
        &error.to_string(),
        &["the FMU has no binaries at all (a source-only FMU must be compiled first)"],
    );
}

/// The Oscillator with its binary replaced by `binary`.
fn with_binary(binary: &[u8]) -> Vec<u8> {
    Builder::oscillator(|name, bytes| match name {
        "binaries/linux64/Oscillator.so" => Some((name.to_owned(), binary.to_vec())),
        _ => Some((name.to_owned(), bytes.to_vec())),
    })
    .bytes()
}

#[test]
fn a_binary_that_is_not_a_shared_library_is_refused() {
    let sandbox = Sandbox::new();
    for garbage in [noise(4096), Vec::new(), b"\x7fELF garbage".to_vec()] {
        let path = sandbox.archive("garbage.fmu", &with_binary(&garbage));
        sandbox.accept(&path, &DEFAULT, |archive| {
            let error = archive.instantiate("osc", false).expect_err("not a library");
            assert!(matches!(error, LoadError::Binary { .. }), "{error:?}");
            contains(
                &error.to_string(),
                &[
                    &format!("{}: cannot load the binary `binaries/linux64/Oscillator.so` (instance `osc`): ", path.display()),
                    "it must be a shared library for linux64 (x86_64) whose dependencies are installed: re-export the FMU for this platform",
                ],
            );
        });
    }
}

#[test]
fn a_shared_library_without_the_fmi_functions_is_refused() {
    // A shared library that is no FMU: a proc-macro crate beside this test's executable.
    let deps = std::env::current_exe().unwrap();
    let deps = deps.parent().unwrap();
    let library = std::fs::read_dir(deps)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .find(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            name.starts_with("libthiserror_impl-") && name.ends_with(".so")
        })
        .unwrap_or_else(|| panic!("no libthiserror_impl-*.so in {}", deps.display()));
    let sandbox = Sandbox::new();
    let path = sandbox.archive("nofmi.fmu", &with_binary(&std::fs::read(&library).unwrap()));
    sandbox.accept(&path, &DEFAULT, |archive| {
        let error = archive.instantiate("osc", false).expect_err("no FMI functions");
        assert!(
            matches!(&error, LoadError::MissingFunction { function, .. } if function.starts_with("fmi2")),
            "{error:?}"
        );
        contains(
            &error.to_string(),
            &[
                "the binary `binaries/linux64/Oscillator.so` has no function `fmi2",
                "of the FMI 2.0 co-simulation interface",
                "it is not an FMI 2.0 co-simulation binary",
            ],
        );
    });
}

#[test]
fn a_model_identifier_naming_no_binary_is_refused() {
    let sandbox = Sandbox::new();
    for identifier in ["Pendulum", "../Oscillator", ""] {
        let text = model_description().replace(
            "modelIdentifier=\"Oscillator\"",
            &format!("modelIdentifier=\"{identifier}\""),
        );
        let path = sandbox.archive("id.fmu", &with_model_description(Some(text.as_bytes())));
        let error = sandbox.refuse(&path, &DEFAULT);
        contains(
            &error.to_string(),
            &[&format!(
                "missing binary `binaries/linux64/{identifier}.so` for modelIdentifier `{identifier}`; binaries/linux64/ holds Oscillator.so; the modelIdentifier of <CoSimulation> must be the binary's name without `.so`"
            )],
        );
    }
}
