//! Loading FMI 2.0 co-simulation FMUs through `fmi-rs`.
//!
//! [`FmuArchive::open`] extracts the archive itself, because an FMU is untrusted input. Before
//! anything is written it reads the ZIP central directory and refuses the whole archive when
//! an entry breaks a rule:
//!
//! - more than [`MAX_ENTRIES`] entries;
//! - a name that could leave the extraction folder (absolute, a drive letter or colon, a `..`
//!   component, a NUL or control character; `\` counts as a folder separator, as on Windows);
//! - a symbolic link (unix mode `S_IFLNK`): links are never created, so none can be followed;
//! - two entries that unpack to the same path once `.` components are dropped and case is
//!   ignored (as on a case-insensitive file system), or a file where another entry needs a
//!   folder;
//! - a declared size over [`MAX_ENTRY_SIZE`] ([`MAX_MODEL_DESCRIPTION_SIZE`] for
//!   `modelDescription.xml`), declared sizes adding up to more than [`MAX_TOTAL_SIZE`], or a
//!   declared compression ratio over [`MAX_COMPRESSION_RATIO`] (entries over [`RATIO_FLOOR`]).
//!
//! The declared sizes are not trusted: while unpacking, the bytes actually written and the
//! compressed bytes actually read are counted, and an entry is stopped, before the bytes that
//! break a limit are written, when it grows past its declared size or any of these limits. A
//! refused archive leaves nothing behind: the extraction folder is removed. [`ArchiveLimits`]
//! holds the limits ([`FmuArchive::open_with`] takes others, and the folder to extract in).
//!
//! `modelDescription.xml` must then be UTF-8, well-formed XML with the root element
//! `<fmiModelDescription fmiVersion="2.0">` and a `<CoSimulation>` element (validation
//! problems of `fmi-rs` become [`FmuArchive::warnings`] unless they make the FMU unusable), and
//! the platform binary named by the co-simulation `modelIdentifier` must be there.
//! [`FmuArchive::instantiate`] binds the binary with `fmi_rs::fmi2::FMU2<CS>` (a file that is
//! not a shared library, or lacks an FMI function, is an error naming it) and returns an
//! [`FmuSlave`], the [`Slave`] the coupling algorithms drive.
//!
//! No `unsafe` is needed here: `fmi-rs` exposes the FMU state as an opaque pointer handed back
//! to the same instance; [`FmuSlave`] keeps it private, passes it only to the instance that
//! created it, and frees it before the instance is freed.

use std::cell::Cell;
use std::collections::{HashMap, HashSet, VecDeque};
use std::fmt;
use std::fs;
use std::io::{self, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::{Arc, Mutex};

use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2FMUstate, fmi2False, fmi2Status, fmi2StatusKind, fmi2True};
use fmi_rs::fmi2::{CS, FMU2, PLATFORM};
use fmi_rs::model_description::fmi2 as md;
use fmi_rs::sim::SimulationError;

use crate::slave::{
    Causality, Slave, SlaveDescription, SlaveError, StepOutcome, VariableInfo, VariableType,
};

/// The most entries an FMU archive may hold (files and folders).
pub const MAX_ENTRIES: usize = 10_000;
/// The most bytes one entry may unpack to: 256 MiB.
pub const MAX_ENTRY_SIZE: u64 = 256 << 20;
/// The most bytes all entries together may unpack to: 1 GiB.
pub const MAX_TOTAL_SIZE: u64 = 1 << 30;
/// The highest compression ratio (bytes unpacked per compressed byte) of an entry that
/// unpacks to more than [`RATIO_FLOOR`] bytes (Deflate cannot exceed about 1032; bzip2, zstd
/// and xz can, by far).
pub const MAX_COMPRESSION_RATIO: u64 = 1000;
/// Entries up to this size (1 MiB) may have any compression ratio.
pub const RATIO_FLOOR: u64 = 1 << 20;
/// The most bytes `modelDescription.xml` may have: 64 MiB.
pub const MAX_MODEL_DESCRIPTION_SIZE: u64 = 64 << 20;

/// What an FMU archive may unpack to; [`ArchiveLimits::DEFAULT`] holds the constants of this
/// module.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArchiveLimits {
    /// The most entries ([`MAX_ENTRIES`]).
    pub entries: usize,
    /// The most bytes of one entry ([`MAX_ENTRY_SIZE`]).
    pub entry_size: u64,
    /// The most bytes of all entries together ([`MAX_TOTAL_SIZE`]).
    pub total_size: u64,
    /// The highest compression ratio ([`MAX_COMPRESSION_RATIO`]).
    pub compression_ratio: u64,
    /// The size up to which an entry may have any ratio ([`RATIO_FLOOR`]).
    pub ratio_floor: u64,
    /// The most bytes of `modelDescription.xml` ([`MAX_MODEL_DESCRIPTION_SIZE`]).
    pub model_description_size: u64,
}

impl ArchiveLimits {
    /// The limits of [`FmuArchive::open`].
    pub const DEFAULT: ArchiveLimits = ArchiveLimits {
        entries: MAX_ENTRIES,
        entry_size: MAX_ENTRY_SIZE,
        total_size: MAX_TOTAL_SIZE,
        compression_ratio: MAX_COMPRESSION_RATIO,
        ratio_floor: RATIO_FLOOR,
        model_description_size: MAX_MODEL_DESCRIPTION_SIZE,
    };
}

impl Default for ArchiveLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// How a size that broke a limit was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measured {
    /// Declared by the ZIP headers (nothing was unpacked).
    Declared(u64),
    /// Counted while unpacking: the bytes unpacked when the limit was passed (the bytes past
    /// the limit were not written).
    Unpacked(u64),
}

impl fmt::Display for Measured {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Measured::Declared(n) => write!(f, "its header declares {}", bytes(n)),
            Measured::Unpacked(n) => write!(f, "{} unpacked before it was stopped", bytes(n)),
        }
    }
}

/// `n bytes`, with MiB or GiB beside when that is shorter to read.
fn bytes(n: u64) -> String {
    if n >= 1 << 30 {
        format!("{n} bytes ({:.2} GiB)", n as f64 / (1u64 << 30) as f64)
    } else if n >= 1 << 20 {
        format!("{n} bytes ({:.2} MiB)", n as f64 / (1u64 << 20) as f64)
    } else {
        format!("{n} bytes")
    }
}

/// What a refused archive breaks, and the way out, shared by the size limits.
const BOMB: &str = "refusing it as a possible zip bomb (a genuine FMU this large needs larger \
                    loader::ArchiveLimits, see FmuArchive::open_with)";

/// Why an FMU cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file cannot be read.
    #[error("{}: cannot read the FMU: {source}", path.display())]
    Io {
        /// The FMU file.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// The file is not a readable ZIP archive.
    #[error("{}: not a valid FMU (ZIP archive): {message}", path.display())]
    Zip {
        /// The FMU file.
        path: PathBuf,
        /// The ZIP reader's message.
        message: String,
    },
    /// The archive has more entries than the limit.
    #[error(
        "{}: the archive has {entries} entries, more than the limit of {limit} (loader::MAX_ENTRIES); {BOMB}",
        path.display()
    )]
    TooManyEntries {
        /// The FMU file.
        path: PathBuf,
        /// The number of entries.
        entries: usize,
        /// The limit.
        limit: usize,
    },
    /// A ZIP entry would be written outside the extraction folder.
    #[error(
        "{}: ZIP entry `{entry}` escapes the extraction folder ({rule}); refusing to extract this FMU (entry names must be relative paths below the archive root, folders separated by `/`)",
        path.display()
    )]
    EntryEscapes {
        /// The FMU file.
        path: PathBuf,
        /// The entry name, lossily decoded.
        entry: String,
        /// The rule it breaks, e.g. "it has a `..` component".
        rule: &'static str,
    },
    /// A ZIP entry is a symbolic link.
    #[error(
        "{}: ZIP entry `{entry}` is a symbolic link (unix mode S_IFLNK); metachron does not extract links, which could point outside the extraction folder: repack the FMU with the file itself in place of the link",
        path.display()
    )]
    Symlink {
        /// The FMU file.
        path: PathBuf,
        /// The entry name.
        entry: String,
    },
    /// Two entries unpack to the same path.
    #[error(
        "{}: {}; an archive whose entries overwrite each other unpacks differently on different systems: repack the FMU with each file once",
        path.display(),
        if first == entry {
            format!("ZIP entry `{entry}` appears more than once")
        } else {
            format!("ZIP entries `{first}` and `{entry}` unpack to the same file (names are compared without `.` components and ignoring case, as on a case-insensitive file system)")
        }
    )]
    DuplicateEntry {
        /// The FMU file.
        path: PathBuf,
        /// The earlier entry.
        first: String,
        /// The entry that repeats it.
        entry: String,
    },
    /// An entry needs a folder where another entry is a file.
    #[error(
        "{}: ZIP entry `{entry}` and the file entry `{file}` conflict: one needs a folder where the other is a file (names compared ignoring case); repack the FMU",
        path.display()
    )]
    PathConflict {
        /// The FMU file.
        path: PathBuf,
        /// The entry that needs a folder, or is the folder.
        entry: String,
        /// The file entry in its way.
        file: String,
    },
    /// An entry unpacks to more than the limit for one entry.
    #[error(
        "{}: ZIP entry `{entry}` unpacks to more than {}, the limit for one entry (loader::MAX_ENTRY_SIZE): {measured}; {BOMB}",
        path.display(), bytes(*limit)
    )]
    EntryTooLarge {
        /// The FMU file.
        path: PathBuf,
        /// The entry name.
        entry: String,
        /// The limit in bytes.
        limit: u64,
        /// The size that broke it.
        measured: Measured,
    },
    /// `modelDescription.xml` is larger than its limit.
    #[error(
        "{}: modelDescription.xml is larger than {}, its limit (loader::MAX_MODEL_DESCRIPTION_SIZE): {measured}; {BOMB}",
        path.display(), bytes(*limit)
    )]
    ModelDescriptionTooLarge {
        /// The FMU file.
        path: PathBuf,
        /// The limit in bytes.
        limit: u64,
        /// The size that broke it.
        measured: Measured,
    },
    /// The entries together unpack to more than the limit.
    #[error(
        "{}: the archive unpacks to more than {} in all (loader::MAX_TOTAL_SIZE), passed at ZIP entry `{entry}`: {measured} for the entries up to it; {BOMB}",
        path.display(), bytes(*limit)
    )]
    TotalTooLarge {
        /// The FMU file.
        path: PathBuf,
        /// The entry at which the total passed the limit.
        entry: String,
        /// The limit in bytes.
        limit: u64,
        /// The total that broke it.
        measured: Measured,
    },
    /// An entry is compressed more than the limit allows.
    #[error(
        "{}: ZIP entry `{entry}` has a compression ratio over {limit} (loader::MAX_COMPRESSION_RATIO, for entries over {}): {} from {} compressed ({}); {BOMB}",
        path.display(), bytes(*floor), bytes(*unpacked), bytes(*packed),
        if *declared { "declared by its header" } else { "counted while unpacking" }
    )]
    RatioTooHigh {
        /// The FMU file.
        path: PathBuf,
        /// The entry name.
        entry: String,
        /// The ratio limit.
        limit: u64,
        /// The size up to which any ratio is allowed.
        floor: u64,
        /// Bytes unpacked (or declared).
        unpacked: u64,
        /// Compressed bytes read (or declared).
        packed: u64,
        /// Whether the sizes are the declared ones.
        declared: bool,
    },
    /// An entry unpacks to more bytes than its header declares.
    #[error(
        "{}: ZIP entry `{entry}` unpacks to more than the {} its header declares; the archive is crafted or damaged (a lying header is a zip bomb's trick), refusing it: re-export or re-download the FMU",
        path.display(), bytes(*declared)
    )]
    SizeMismatch {
        /// The FMU file.
        path: PathBuf,
        /// The entry name.
        entry: String,
        /// The declared size.
        declared: u64,
    },
    /// An entry's data cannot be unpacked (bad checksum, truncated data, unsupported method).
    #[error(
        "{}: ZIP entry `{entry}` cannot be unpacked: {message}; the archive is damaged: re-export or re-download the FMU",
        path.display()
    )]
    Corrupt {
        /// The FMU file.
        path: PathBuf,
        /// The entry name.
        entry: String,
        /// The ZIP reader's message.
        message: String,
    },
    /// The extraction folder cannot be created or written.
    #[error("{}: cannot extract the FMU into {}: {source}", path.display(), target.display())]
    Extract {
        /// The FMU file.
        path: PathBuf,
        /// The folder or file that could not be written.
        target: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// `modelDescription.xml` is missing or cannot be parsed.
    #[error("{}: modelDescription.xml: {message}", path.display())]
    ModelDescription {
        /// The FMU file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// The FMU has no `<CoSimulation>` element.
    #[error(
        "{}: the FMU does not support co-simulation (no <CoSimulation> element in modelDescription.xml{}); metachron drives co-simulation FMUs only: export the model as an FMI 2.0 co-simulation FMU",
        path.display(),
        if *model_exchange { "; it is a model-exchange FMU" } else { "" }
    )]
    NotCoSimulation {
        /// The FMU file.
        path: PathBuf,
        /// Whether it has `<ModelExchange>`.
        model_exchange: bool,
    },
    /// The platform binary named by the `modelIdentifier` is missing.
    #[error(
        "{}: missing binary `{expected}` for modelIdentifier `{model_identifier}`; binaries/{PLATFORM}/ holds {}; {}",
        path.display(),
        if found.is_empty() { "nothing".to_owned() } else { found.join(", ") },
        if platforms.is_empty() {
            "the FMU has no binaries at all (a source-only FMU must be compiled first)".to_owned()
        } else if platforms.iter().any(|p| p == PLATFORM) {
            format!("the modelIdentifier of <CoSimulation> must be the binary's name without `{}`", fmi_rs::SHARED_LIBRARY_EXTENSION)
        } else {
            format!("the FMU has binaries for {} only: export it for {PLATFORM}", platforms.join(", "))
        }
    )]
    MissingBinary {
        /// The FMU file.
        path: PathBuf,
        /// The modelIdentifier of `<CoSimulation>`.
        model_identifier: String,
        /// The expected entry, e.g. `binaries/linux64/Oscillator.so`.
        expected: String,
        /// The files found in the platform folder (`binaries/<PLATFORM>/`).
        found: Vec<String>,
        /// The platform folders found under `binaries/`.
        platforms: Vec<String>,
    },
    /// The binary is not a shared library that this platform can load.
    #[error(
        "{}: cannot load the binary `{binary}` (instance `{instance}`): {message}",
        path.display()
    )]
    Binary {
        /// The FMU file.
        path: PathBuf,
        /// The binary, e.g. `binaries/linux64/Oscillator.so`.
        binary: String,
        /// The instance name.
        instance: String,
        /// The loader's message with what to do.
        message: String,
    },
    /// The binary lacks a function of the FMI 2.0 co-simulation interface.
    #[error(
        "{}: the binary `{binary}` has no function `{function}` of the FMI 2.0 co-simulation interface ({message}); it is not an FMI 2.0 co-simulation binary, or was built without exporting its fmi2 functions",
        path.display()
    )]
    MissingFunction {
        /// The FMU file.
        path: PathBuf,
        /// The binary.
        binary: String,
        /// The missing function, e.g. `fmi2DoStep`.
        function: String,
        /// The dynamic loader's message.
        message: String,
    },
    /// The binary rejected the GUID of `modelDescription.xml`.
    #[error(
        "{}: GUID mismatch: the binary rejected guid `{guid}` of modelDescription.xml (instance `{instance}`): {}",
        path.display(), messages.join(" | ")
    )]
    GuidMismatch {
        /// The FMU file.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// The GUID of the model description.
        guid: String,
        /// What the FMU logged.
        messages: Vec<String>,
    },
    /// The binary could not be loaded or instantiated.
    #[error("{}: cannot instantiate `{instance}`: {message}", path.display())]
    Instantiate {
        /// The FMU file.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// The cause, with what the FMU logged.
        message: String,
    },
}

/// An extracted FMU with its parsed model description.
#[derive(Debug)]
pub struct FmuArchive {
    path: PathBuf,
    dir: tempfile::TempDir,
    model_identifier: String,
    guid: String,
    description: SlaveDescription,
    can_serialize_state: bool,
    warnings: Vec<String>,
}

impl FmuArchive {
    /// Extracts and checks the FMU at `path` into a new folder of the system's temporary
    /// folder, within [`ArchiveLimits::DEFAULT`].
    pub fn open(path: &Path) -> Result<Self, LoadError> {
        Self::open_with(path, &ArchiveLimits::DEFAULT, &std::env::temp_dir())
    }

    /// Extracts and checks the FMU at `path` into a new folder `metachron-fmu-*` of `parent`,
    /// within `limits`. Nothing is written outside that folder, and on an error the folder is
    /// removed.
    pub fn open_with(
        path: &Path,
        limits: &ArchiveLimits,
        parent: &Path,
    ) -> Result<Self, LoadError> {
        let file = fs::File::open(path).map_err(|source| LoadError::Io {
            path: path.to_owned(),
            source,
        })?;
        let position = Rc::new(Cell::new(0));
        let mut archive = zip::ZipArchive::new(Counted {
            inner: io::BufReader::new(file),
            position: Rc::clone(&position),
        })
        .map_err(|e| LoadError::Zip {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        let plan = plan(path, &mut archive, limits)?;
        let dir = tempfile::Builder::new()
            .prefix("metachron-fmu-")
            .tempdir_in(parent)
            .map_err(|source| LoadError::Extract {
                path: path.to_owned(),
                target: parent.to_owned(),
                source,
            })?;
        unpack(path, &mut archive, &position, &plan, dir.path(), limits)?;

        let model = read_model_description(path, dir.path(), &plan)?;
        let warnings = {
            // `validate` checks structured names with fmi-rs's flex/bison parser, which keeps
            // its state in C globals: concurrent calls corrupt memory. One at a time.
            static VALIDATION: Mutex<()> = Mutex::new(());
            let _one_at_a_time = VALIDATION.lock().unwrap_or_else(|e| e.into_inner());
            model
                .validate()
                .into_iter()
                .map(|problem| problem.message)
                .collect()
        };
        let Some(cs) = &model.coSimulation else {
            return Err(LoadError::NotCoSimulation {
                path: path.to_owned(),
                model_exchange: model.modelExchange.is_some(),
            });
        };
        let model_identifier = cs.modelIdentifier.clone();
        let binary = format!(
            "binaries/{PLATFORM}/{model_identifier}{}",
            fmi_rs::SHARED_LIBRARY_EXTENSION
        );
        let binary_ok = !model_identifier.is_empty()
            && !model_identifier.contains(['/', '\\', '\0'])
            && model_identifier != ".."
            && model_identifier != "."
            && dir.path().join(&binary).is_file();
        if !binary_ok {
            return Err(LoadError::MissingBinary {
                path: path.to_owned(),
                model_identifier,
                expected: binary,
                found: names_in(&dir.path().join("binaries").join(PLATFORM)),
                platforms: names_in(&dir.path().join("binaries")),
            });
        }
        let description = describe(&model);
        Ok(FmuArchive {
            path: path.to_owned(),
            dir,
            model_identifier,
            guid: model.guid.clone(),
            description,
            can_serialize_state: cs.canGetAndSetFMUstate && cs.canSerializeFMUstate,
            warnings,
        })
    }

    /// The FMU file this archive was extracted from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The folder the FMU was extracted into (removed when the archive is dropped).
    pub fn extraction_folder(&self) -> &Path {
        self.dir.path()
    }

    /// The co-simulation modelIdentifier.
    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    /// The GUID of the model description.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The variable table and capabilities.
    pub fn description(&self) -> &SlaveDescription {
        &self.description
    }

    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`: the state can go into a checkpoint.
    pub fn can_serialize_state(&self) -> bool {
        self.can_serialize_state
    }

    /// The extracted platform binary (`binaries/<platform>/<modelIdentifier>.<ext>`).
    pub fn binary_path(&self) -> PathBuf {
        self.dir.path().join(self.binary_entry())
    }

    /// The archive entry of the platform binary.
    fn binary_entry(&self) -> String {
        format!(
            "binaries/{PLATFORM}/{}{}",
            self.model_identifier,
            fmi_rs::SHARED_LIBRARY_EXTENSION
        )
    }

    /// Problems `fmi-rs` found validating the model description (not fatal).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Binds the binary and instantiates it as co-simulation slave `instance`.
    /// `logging` is passed as `loggingOn`.
    pub fn instantiate(
        self: &Rc<Self>,
        instance: &str,
        logging: bool,
    ) -> Result<FmuSlave, LoadError> {
        let log = Arc::new(MessageLog::new(instance));
        let fmu = FMU2::<CS>::new(
            self.dir.path(),
            &self.model_identifier,
            instance,
            &self.guid,
            false,
            logging,
            false,
            log.clone(),
            true,
        );
        let error = match fmu {
            Ok(fmu) => {
                return Ok(FmuSlave {
                    fmu,
                    state: std::ptr::null_mut(),
                    log,
                    description: self.description.clone(),
                    can_serialize_state: self.can_serialize_state,
                    booleans: Vec::new(),
                    _archive: Rc::clone(self),
                });
            }
            Err(error) => error,
        };
        let messages = log.drain();
        match &error {
            SimulationError::Library { source, .. } => {
                let cause = error_chain(source);
                let mut message = cause.clone();
                if cause.contains("undefined symbol: _Py") || cause.contains("undefined symbol: Py")
                {
                    message.push_str(
                        "; the binary expects the Python C API in the host process (an FMU \
                         packaged by pythonfmu): run metachron with \
                         LD_PRELOAD=/path/to/libpython3.X.so of the Python that built it",
                    );
                } else {
                    message.push_str(&format!(
                        "; it must be a shared library for {PLATFORM} ({}) whose dependencies \
                         are installed: re-export the FMU for this platform",
                        std::env::consts::ARCH
                    ));
                }
                return Err(LoadError::Binary {
                    path: self.path.clone(),
                    binary: self.binary_entry(),
                    instance: instance.to_owned(),
                    message,
                });
            }
            SimulationError::Symbol { name, source } => {
                return Err(LoadError::MissingFunction {
                    path: self.path.clone(),
                    binary: self.binary_entry(),
                    function: name.clone(),
                    message: error_chain(source),
                });
            }
            _ => {}
        }
        if messages
            .iter()
            .any(|m| m.to_ascii_lowercase().contains("guid"))
        {
            return Err(LoadError::GuidMismatch {
                path: self.path.clone(),
                instance: instance.to_owned(),
                guid: self.guid.clone(),
                messages,
            });
        }
        let mut message = format!("fmi2Instantiate failed ({})", error_chain(&error));
        if !messages.is_empty() {
            message.push_str("; the FMU logged: ");
            message.push_str(&messages.join(" | "));
        }
        Err(LoadError::Instantiate {
            path: self.path.clone(),
            instance: instance.to_owned(),
            message,
        })
    }
}

/// An error with all its causes (fmi-rs reports a failed `dlopen` as the outer error and the
/// loader's own message, e.g. an undefined symbol, as its source).
fn error_chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        text.push_str(": ");
        text.push_str(&cause.to_string());
        source = cause.source();
    }
    text
}

/// The sorted names in folder `dir` (none when it does not exist).
fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// A reader that keeps its position in a shared cell, so that the compressed bytes read for an
/// entry can be counted while the ZIP reader holds it.
struct Counted<R> {
    inner: R,
    position: Rc<Cell<u64>>,
}

impl<R: Read> Read for Counted<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.position.set(self.position.get() + n as u64);
        Ok(n)
    }
}

impl<R: Seek> Seek for Counted<R> {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        let position = self.inner.seek(pos)?;
        self.position.set(position);
        Ok(position)
    }
}

type Archive = zip::ZipArchive<Counted<io::BufReader<fs::File>>>;

/// An entry that passed the checks of the central directory.
#[derive(Debug)]
struct Planned {
    index: usize,
    name: String,
    relative: PathBuf,
    is_dir: bool,
    is_model_description: bool,
}

/// Checks every entry of the central directory against the rules and the declared sizes
/// against `limits`, before anything is written.
fn plan(
    fmu: &Path,
    archive: &mut Archive,
    limits: &ArchiveLimits,
) -> Result<Vec<Planned>, LoadError> {
    let path = || fmu.to_owned();
    if archive.len() > limits.entries {
        return Err(LoadError::TooManyEntries {
            path: path(),
            entries: archive.len(),
            limit: limits.entries,
        });
    }
    if archive.has_duplicate_names() {
        // The ZIP reader keeps one entry per name; find the name in the central directory.
        let entry = repeated_name(fmu, archive, limits.entries)
            .unwrap_or_else(|| "(a name listed twice in the central directory)".to_owned());
        return Err(LoadError::DuplicateEntry {
            path: path(),
            first: entry.clone(),
            entry,
        });
    }
    // Case-folded paths: files, and folders (named or implied by a file below them).
    let mut files: HashMap<String, String> = HashMap::new();
    let mut folders: HashMap<String, String> = HashMap::new();
    let mut planned = Vec::with_capacity(archive.len());
    let mut total: u64 = 0;
    for index in 0..archive.len() {
        let entry = archive.by_index_data(index).map_err(|e| LoadError::Zip {
            path: path(),
            message: e.to_string(),
        })?;
        let raw = String::from_utf8_lossy(entry.name_raw());
        let name = shown(&raw);
        let relative = enclosed(&raw).map_err(|rule| LoadError::EntryEscapes {
            path: path(),
            entry: name.clone(),
            rule,
        })?;
        if entry.is_symlink() {
            return Err(LoadError::Symlink {
                path: path(),
                entry: name,
            });
        }
        let is_dir = entry.is_dir();
        let parts: Vec<String> = relative
            .iter()
            .map(|p| p.to_string_lossy().to_lowercase())
            .collect();
        let (last, folder_parts) = parts.split_last().expect("enclosed paths are not empty");
        let mut key = String::new();
        for part in folder_parts {
            if !key.is_empty() {
                key.push('/');
            }
            key.push_str(part);
            if let Some(file) = files.get(&key) {
                return Err(LoadError::PathConflict {
                    path: path(),
                    entry: name,
                    file: file.clone(),
                });
            }
            folders.entry(key.clone()).or_insert_with(|| name.clone());
        }
        if !key.is_empty() {
            key.push('/');
        }
        key.push_str(last);
        if let Some(file) = files.get(&key) {
            return Err(if is_dir {
                LoadError::PathConflict {
                    path: path(),
                    entry: name,
                    file: file.clone(),
                }
            } else {
                LoadError::DuplicateEntry {
                    path: path(),
                    first: file.clone(),
                    entry: name,
                }
            });
        }
        if is_dir {
            folders.entry(key).or_insert_with(|| name.clone());
            planned.push(Planned {
                index,
                name,
                relative,
                is_dir,
                is_model_description: false,
            });
            continue;
        }
        if let Some(folder) = folders.get(&key) {
            return Err(LoadError::PathConflict {
                path: path(),
                entry: folder.clone(),
                file: name,
            });
        }
        files.insert(key, name.clone());

        let is_model_description = relative == Path::new("modelDescription.xml");
        let declared = entry.size();
        too_large(
            fmu,
            &name,
            is_model_description,
            limits,
            Measured::Declared(declared),
        )?;
        total = total.saturating_add(declared);
        if total > limits.total_size {
            return Err(LoadError::TotalTooLarge {
                path: path(),
                entry: name,
                limit: limits.total_size,
                measured: Measured::Declared(total),
            });
        }
        let packed = entry.compressed_size();
        if ratio_too_high(declared, packed, limits) {
            return Err(LoadError::RatioTooHigh {
                path: path(),
                entry: name,
                limit: limits.compression_ratio,
                floor: limits.ratio_floor,
                unpacked: declared,
                packed,
                declared: true,
            });
        }
        planned.push(Planned {
            index,
            name,
            relative,
            is_dir,
            is_model_description,
        });
    }
    Ok(planned)
}

/// The error when `measured` breaks the size limit of entry `name`.
fn too_large(
    fmu: &Path,
    name: &str,
    is_model_description: bool,
    limits: &ArchiveLimits,
    measured: Measured,
) -> Result<(), LoadError> {
    let size = match measured {
        Measured::Declared(n) | Measured::Unpacked(n) => n,
    };
    if is_model_description && size > limits.model_description_size {
        return Err(LoadError::ModelDescriptionTooLarge {
            path: fmu.to_owned(),
            limit: limits.model_description_size,
            measured,
        });
    }
    if size > limits.entry_size {
        return Err(LoadError::EntryTooLarge {
            path: fmu.to_owned(),
            entry: name.to_owned(),
            limit: limits.entry_size,
            measured,
        });
    }
    Ok(())
}

/// Whether `unpacked` bytes from `packed` compressed bytes exceed the ratio limit.
fn ratio_too_high(unpacked: u64, packed: u64, limits: &ArchiveLimits) -> bool {
    unpacked > limits.ratio_floor
        && unpacked as u128 > limits.compression_ratio as u128 * packed.max(1) as u128
}

/// The first name that the central directory of `fmu` lists twice (scanning at most `limit` + 1
/// records), or `None` when the directory cannot be read that way.
fn repeated_name(fmu: &Path, archive: &Archive, limit: usize) -> Option<String> {
    const SIGNATURE: u32 = 0x0201_4b50;
    let mut file = io::BufReader::new(fs::File::open(fmu).ok()?);
    for start in [
        archive.central_directory_start(),
        archive.central_directory_start() + archive.offset(),
    ] {
        file.seek(SeekFrom::Start(start)).ok()?;
        let mut seen = HashSet::new();
        let mut header = [0u8; 46];
        for _ in 0..=limit {
            if file.read_exact(&mut header).is_err()
                || u32::from_le_bytes(header[0..4].try_into().ok()?) != SIGNATURE
            {
                break;
            }
            let field = |at: usize| u16::from_le_bytes([header[at], header[at + 1]]) as usize;
            let mut name = vec![0; field(28)];
            file.read_exact(&mut name).ok()?;
            file.seek_relative((field(30) + field(32)) as i64).ok()?;
            if !seen.insert(name.clone()) {
                return Some(shown(&String::from_utf8_lossy(&name)));
            }
        }
    }
    None
}

/// An entry name as messages show it: control characters escaped (`\u{1b}`), the rest as is.
fn shown(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// Unpacks the `plan` of `archive` into `dir`, counting the bytes written (and the compressed
/// bytes read, at `position`) against the declared sizes and `limits`.
fn unpack(
    fmu: &Path,
    archive: &mut Archive,
    position: &Cell<u64>,
    plan: &[Planned],
    dir: &Path,
    limits: &ArchiveLimits,
) -> Result<(), LoadError> {
    let path = || fmu.to_owned();
    let write_err = |target: &Path| {
        let target = target.to_owned();
        move |source| LoadError::Extract {
            path: fmu.to_owned(),
            target,
            source,
        }
    };
    let mut buffer = vec![0u8; 1 << 16];
    let mut total: u64 = 0;
    for planned in plan {
        let target = dir.join(&planned.relative);
        if planned.is_dir {
            fs::create_dir_all(&target).map_err(write_err(&target))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(write_err(parent))?;
        }
        let name = &planned.name;
        let mut entry = archive
            .by_index(planned.index)
            .map_err(|e| LoadError::Corrupt {
                path: path(),
                entry: name.clone(),
                message: e.to_string(),
            })?;
        // The reader now stands at the entry's data.
        let start = position.get();
        let declared = entry.size();
        // `create_new`: never write through anything already there.
        let mut out = fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&target)
            .map_err(write_err(&target))?;
        let mut written: u64 = 0;
        loop {
            let n = match entry.read(&mut buffer) {
                Ok(0) => break,
                Ok(n) => n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                // zip checks the declared size itself and stops with this message.
                Err(e) if e.to_string().contains("declared uncompressed size") => {
                    return Err(LoadError::SizeMismatch {
                        path: path(),
                        entry: name.clone(),
                        declared,
                    });
                }
                Err(e) => {
                    return Err(LoadError::Corrupt {
                        path: path(),
                        entry: name.clone(),
                        message: e.to_string(),
                    });
                }
            };
            written += n as u64;
            total += n as u64;
            if written > declared {
                return Err(LoadError::SizeMismatch {
                    path: path(),
                    entry: name.clone(),
                    declared,
                });
            }
            too_large(
                fmu,
                name,
                planned.is_model_description,
                limits,
                Measured::Unpacked(written),
            )?;
            if total > limits.total_size {
                return Err(LoadError::TotalTooLarge {
                    path: path(),
                    entry: name.clone(),
                    limit: limits.total_size,
                    measured: Measured::Unpacked(total),
                });
            }
            let packed = position.get() - start;
            if ratio_too_high(written, packed, limits) {
                return Err(LoadError::RatioTooHigh {
                    path: path(),
                    entry: name.clone(),
                    limit: limits.compression_ratio,
                    floor: limits.ratio_floor,
                    unpacked: written,
                    packed,
                    declared: false,
                });
            }
            out.write_all(&buffer[..n]).map_err(write_err(&target))?;
        }
        if written < declared {
            return Err(LoadError::Corrupt {
                path: path(),
                entry: name.clone(),
                message: format!(
                    "its data ends after {} of the {} its header declares",
                    bytes(written),
                    bytes(declared)
                ),
            });
        }
    }
    Ok(())
}

/// The relative path of a ZIP entry, or the rule it breaks when it could leave the extraction
/// folder. `\` separates folders as `/` does (as on Windows); `.` components are dropped.
fn enclosed(name: &str) -> Result<PathBuf, &'static str> {
    if name.chars().any(|c| c.is_control()) {
        return Err("it contains a NUL or control character");
    }
    if name.starts_with(['/', '\\']) {
        return Err("it is an absolute path");
    }
    let mut parts: Vec<&str> = Vec::new();
    for part in name.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => return Err("it has a `..` component"),
            part if part.contains(':') => {
                return Err("it has a colon: a Windows drive letter or stream like `C:`");
            }
            part => parts.push(part),
        }
    }
    if parts.is_empty() {
        return Err("it names no file or folder");
    }
    Ok(parts.iter().collect())
}

/// Reads `modelDescription.xml` of the extracted FMU in `dir`.
fn read_model_description(
    fmu: &Path,
    dir: &Path,
    plan: &[Planned],
) -> Result<md::ModelDescription, LoadError> {
    let fail = |message: String| LoadError::ModelDescription {
        path: fmu.to_owned(),
        message,
    };
    if !plan.iter().any(|p| p.is_model_description) {
        let near = plan
            .iter()
            .find(|p| {
                p.relative
                    .file_name()
                    .is_some_and(|n| n.eq_ignore_ascii_case("modelDescription.xml"))
            })
            .map(|p| format!(" (there is `{}`)", p.name))
            .unwrap_or_default();
        return Err(fail(format!(
            "missing: every FMU has modelDescription.xml at the root of its archive{near}; \
             the file is not an FMU, or was packed from the wrong folder"
        )));
    }
    let md_path = dir.join("modelDescription.xml");
    let bytes = fs::read(&md_path).map_err(|e| fail(format!("cannot read it: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "not UTF-8 text (invalid byte at offset {}); an FMI 2.0 model description is UTF-8 \
             XML",
            e.utf8_error().valid_up_to()
        ))
    })?;
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    let doc = roxmltree::Document::parse_with_options(&text, options).map_err(|e| {
        fail(format!(
            "not well-formed XML: {e}; the file is damaged or truncated: re-export the FMU"
        ))
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "fmiModelDescription" {
        return Err(fail(format!(
            "the root element is <{}>, expected <fmiModelDescription> (FMI 2.0)",
            root.tag_name().name()
        )));
    }
    match root.attribute("fmiVersion") {
        Some("2.0") => {}
        Some(version) => {
            return Err(fail(format!(
                "fmiVersion is \"{version}\", expected \"2.0\": metachron loads FMI 2.0 FMUs \
                 only; export the FMU for FMI 2.0"
            )));
        }
        None => {
            return Err(fail(
                "<fmiModelDescription> has no fmiVersion attribute (expected \"2.0\")".to_owned(),
            ));
        }
    }
    md::ModelDescription::from_node(&root).map_err(|e| fail(e.to_string()))
}

/// Converts the `fmi-rs` model description into the master's view.
fn describe(model: &md::ModelDescription) -> SlaveDescription {
    let variables: Vec<VariableInfo> = model
        .modelVariables
        .iter()
        .map(|v| VariableInfo {
            name: v.name.clone(),
            value_reference: v.valueReference,
            causality: match v.causality {
                md::Causality::Parameter => Causality::Parameter,
                md::Causality::CalculatedParameter => Causality::CalculatedParameter,
                md::Causality::Input => Causality::Input,
                md::Causality::Output => Causality::Output,
                md::Causality::Local => Causality::Local,
                md::Causality::Independent => Causality::Independent,
            },
            variable_type: match v.variableType {
                md::VariableType::Real { .. } => VariableType::Real,
                md::VariableType::Integer { .. } => VariableType::Integer,
                md::VariableType::Boolean { .. } => VariableType::Boolean,
                md::VariableType::String { .. } => VariableType::String,
                md::VariableType::Enumeration { .. } => VariableType::Enumeration,
            },
            start: v.variableType.start().clone(),
            unit: model.get_unit(v).map(str::to_owned),
        })
        .collect();
    let inputs: Vec<usize> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| i)
        .collect();
    let is_input: Vec<bool> = variables
        .iter()
        .map(|v| v.causality == Causality::Input)
        .collect();
    // ModelStructure/Outputs: 1-based indices; a missing `dependencies` attribute means
    // "depends on all knowns" (FMI 2.0, section 2.2.8), i.e. on every input.
    let feedthrough = model
        .outputs
        .iter()
        .filter_map(|unknown| {
            let output = (unknown.index as usize).checked_sub(1)?;
            let depends = match &unknown.dependencies {
                None => inputs.clone(),
                Some(deps) => deps
                    .iter()
                    .filter_map(|d| (*d as usize).checked_sub(1))
                    .filter(|&d| is_input.get(d).copied().unwrap_or(false))
                    .collect(),
            };
            Some((output, depends))
        })
        .collect();
    SlaveDescription {
        model_name: model.modelName.clone(),
        variables,
        feedthrough,
        can_get_and_set_state: model
            .coSimulation
            .as_ref()
            .is_some_and(|cs| cs.canGetAndSetFMUstate),
    }
}

/// Collects what an FMU logs: informational messages and warnings go to stderr at once; the
/// last messages are kept to explain a failing call.
#[derive(Debug)]
struct MessageLog {
    instance: String,
    recent: Mutex<VecDeque<String>>,
}

impl MessageLog {
    const KEEP: usize = 32;

    fn new(instance: &str) -> Self {
        MessageLog {
            instance: instance.to_owned(),
            recent: Mutex::new(VecDeque::new()),
        }
    }

    fn drain(&self) -> Vec<String> {
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        recent.drain(..).collect()
    }
}

impl Logger for MessageLog {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}

    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        let message = message.trim_end();
        if matches!(status, fmi2Status::Ok | fmi2Status::Warning) {
            eprintln!("[{}] {status:?} [{category}] {message}", self.instance);
        }
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        if recent.len() == Self::KEEP {
            recent.pop_front();
        }
        recent.push_back(format!("{status:?} [{category}] {message}"));
    }
}

/// An instantiated FMI 2.0 co-simulation FMU.
pub struct FmuSlave {
    fmu: Arc<FMU2<CS>>,
    /// The rollback slot: null, or a state created by `fmu` (freed in `Drop`, before `fmu`).
    state: fmi2FMUstate,
    log: Arc<MessageLog>,
    description: SlaveDescription,
    can_serialize_state: bool,
    /// `fmi2Boolean` values of the last Boolean get or set (kept for its allocation).
    booleans: Vec<i32>,
    /// Keeps the extracted binary and resources alive as long as the instance.
    _archive: Rc<FmuArchive>,
}

impl std::fmt::Debug for FmuSlave {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuSlave")
            .field("instance", &self.log.instance)
            .field("model", &self.description.model_name)
            .finish_non_exhaustive()
    }
}

impl FmuSlave {
    #[inline]
    fn check(&self, call: &'static str, status: fmi2Status) -> Result<(), SlaveError> {
        match status {
            fmi2Status::Ok | fmi2Status::Warning => Ok(()),
            status => Err(self.failure(call, status)),
        }
    }

    #[cold]
    fn failure(&self, call: &'static str, status: fmi2Status) -> SlaveError {
        SlaveError::Call {
            call,
            status: format!("{status:?}"),
            messages: self.log.drain(),
        }
    }
}

impl Slave for FmuSlave {
    fn description(&self) -> &SlaveDescription {
        &self.description
    }

    fn setup(&mut self, start_time: f64, stop_time: f64) -> Result<(), SlaveError> {
        let status = self.fmu.setupExperiment(None, start_time, Some(stop_time));
        self.check("fmi2SetupExperiment", status)?;
        let status = self.fmu.enterInitializationMode();
        self.check("fmi2EnterInitializationMode", status)
    }

    fn exit_initialization(&mut self) -> Result<(), SlaveError> {
        let status = self.fmu.exitInitializationMode();
        self.check("fmi2ExitInitializationMode", status)
    }

    #[inline]
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        let status = self.fmu.setReal(vrs, values);
        self.check("fmi2SetReal", status)
    }

    #[inline]
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        let status = self.fmu.getReal(vrs, values);
        self.check("fmi2GetReal", status)
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), SlaveError> {
        let status = self.fmu.getInteger(vrs, values);
        self.check("fmi2GetInteger", status)
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), SlaveError> {
        self.booleans.clear();
        self.booleans.resize(values.len(), fmi2False);
        let status = self.fmu.getBoolean(vrs, &mut self.booleans);
        self.check("fmi2GetBoolean", status)?;
        for (v, &b) in values.iter_mut().zip(&self.booleans) {
            *v = b != fmi2False;
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), SlaveError> {
        let status = self.fmu.setInteger(vrs, values);
        self.check("fmi2SetInteger", status)
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), SlaveError> {
        self.booleans.clear();
        self.booleans
            .extend(values.iter().map(|&b| if b { fmi2True } else { fmi2False }));
        let status = self.fmu.setBoolean(vrs, &self.booleans);
        self.check("fmi2SetBoolean", status)
    }

    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), SlaveError> {
        let status = self.fmu.setString(vrs, values);
        self.check("fmi2SetString", status)
    }

    #[inline]
    fn do_step(&mut self, t: f64, h: f64, no_rollback: bool) -> Result<StepOutcome, SlaveError> {
        let flag = if no_rollback { fmi2True } else { fmi2False };
        match self.fmu.doStep(t, h, flag) {
            fmi2Status::Ok | fmi2Status::Warning => Ok(StepOutcome::Complete),
            fmi2Status::Discard => {
                // Say why at once: the master may halve the step and succeed, or stop with an
                // error that names only the step.
                for message in self.log.drain() {
                    eprintln!(
                        "[{}] step of {h} s at t = {t} s discarded: {message}",
                        self.log.instance
                    );
                }
                let mut last = f64::NAN;
                let status = self
                    .fmu
                    .getRealStatus(&fmi2StatusKind::LastSuccessfulTime, &mut last);
                let last_successful_time =
                    matches!(status, fmi2Status::Ok | fmi2Status::Warning).then_some(last);
                // fmi2Terminated: the model asks to end the simulation (FMI 2.0, 4.2.3); an
                // FMU that does not answer does not ask.
                let mut terminated = fmi2False;
                let status = self
                    .fmu
                    .getBooleanStatus(&fmi2StatusKind::Terminated, &mut terminated);
                if matches!(status, fmi2Status::Ok | fmi2Status::Warning) && terminated != fmi2False
                {
                    return Ok(StepOutcome::Terminated {
                        last_successful_time,
                    });
                }
                Ok(StepOutcome::Discarded {
                    last_successful_time,
                })
            }
            status => Err(self.failure("fmi2DoStep", status)),
        }
    }

    fn save_state(&mut self) -> Result<(), SlaveError> {
        if !self.description.can_get_and_set_state {
            return Err(SlaveError::Unsupported(
                "fmi2GetFMUstate (canGetAndSetFMUstate is false)",
            ));
        }
        // With a non-null slot the FMU overwrites that state in place (FMI 2.0, 2.1.8).
        let status = self.fmu.getFMUstate(&mut self.state);
        self.check("fmi2GetFMUstate", status)
    }

    fn restore_state(&mut self) -> Result<(), SlaveError> {
        if self.state.is_null() {
            return Err(SlaveError::Unsupported(
                "fmi2SetFMUstate before any saved state",
            ));
        }
        let status = self.fmu.setFMUstate(self.state);
        self.check("fmi2SetFMUstate", status)
    }

    fn serialize_state(&mut self) -> Result<Vec<u8>, SlaveError> {
        if !self.can_serialize_state {
            return Err(SlaveError::Unsupported(
                "fmi2SerializeFMUstate (canSerializeFMUstate is false)",
            ));
        }
        let status = self.fmu.getFMUstate(&mut self.state);
        self.check("fmi2GetFMUstate", status)?;
        let mut size = 0;
        let status = self.fmu.serializedFMUstateSize(self.state, &mut size);
        self.check("fmi2SerializedFMUstateSize", status)?;
        let mut bytes = vec![0; size];
        let status = self.fmu.serializeFMUstate(self.state, &mut bytes);
        self.check("fmi2SerializeFMUstate", status)?;
        Ok(bytes)
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), SlaveError> {
        if !self.can_serialize_state {
            return Err(SlaveError::Unsupported(
                "fmi2DeSerializeFMUstate (canSerializeFMUstate is false)",
            ));
        }
        let status = self.fmu.deSerializeFMUstate(bytes, &mut self.state);
        self.check("fmi2DeSerializeFMUstate", status)?;
        let status = self.fmu.setFMUstate(self.state);
        self.check("fmi2SetFMUstate", status)
    }

    fn terminate(&mut self) -> Result<(), SlaveError> {
        let status = self.fmu.terminate();
        self.check("fmi2Terminate", status)
    }
}

impl Drop for FmuSlave {
    fn drop(&mut self) {
        if !self.state.is_null() {
            // The status is of no use while dropping; the instance is freed next.
            let _ = self.fmu.freeFMUstate(&mut self.state);
        }
    }
}
