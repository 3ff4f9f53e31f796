//! Checkpoint and restart: `metachron run --checkpoint-every N` writes `OUT/checkpoint.bin`
//! every `N` communication steps; `metachron resume OUT` continues from it, bit for bit.
//!
//! A checkpoint holds everything that determines the rest of the run:
//!
//! - every FMU's state, serialized by the FMU itself (`fmi2GetFMUstate`,
//!   `fmi2SerializeFMUstate`; restored after the usual initialization by
//!   `fmi2DeSerializeFMUstate` and `fmi2SetFMUstate`);
//! - the master's state: the next communication point, the exchange buffers and counters
//!   ([`SystemState`]) and the coupling algorithm's state carried between steps
//!   ([`AlgorithmState`]: the automatic scales of the coupled quantities, IQN-ILS's columns,
//!   Aitken's relaxation factor);
//! - the length of `results.csv` (rows and bytes) when it was written: a resumed run truncates
//!   the file there, so that the rows written after the checkpoint by the run that died are
//!   neither lost nor doubled;
//! - what it was made from: the SHA-256 of the scenario file and, per FMU, its GUID and the
//!   SHA-256 of the archive and of its platform binary. A checkpoint from another scenario or
//!   another FMU build is refused with what differs ([`CheckpointError::ScenarioChanged`],
//!   [`CheckpointError::FmuChanged`]).
//!
//! The file is the 16-byte [`MAGIC`], the [`Checkpoint`] in postcard format (every `f64` as
//! its bits) and the SHA-256 of the two. It is written atomically: into a temporary file in
//! the same folder, flushed to disk (`fsync`), then renamed over the previous checkpoint, so
//! a run killed at any moment leaves either the previous checkpoint or the new one.

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::coupling::{AlgorithmState, SystemState};
use crate::scenario::{DEFAULT_SCENARIO, Scenario, ScenarioError};

/// The checkpoint's file name in the output folder.
pub const FILE: &str = "checkpoint.bin";

/// The first bytes of a checkpoint file: a name and the format version.
pub const MAGIC: &[u8; 16] = b"metachron-ckpt\0\x01";

/// The file name of the embedded default scenario in [`Scenario::file`].
const EMBEDDED: &str = "<embedded default scenario>";

/// The scenario a checkpoint belongs to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioIdentity {
    /// The scenario file (absolute), or `<embedded default scenario>`.
    pub file: PathBuf,
    /// The folder relative FMU paths of the embedded default scenario are resolved against
    /// (the working directory of the run).
    pub base: PathBuf,
    /// SHA-256 of the scenario text, hexadecimal.
    pub sha256: String,
}

impl ScenarioIdentity {
    /// The identity of `scenario` as it is on disk now.
    pub fn of(scenario: &Scenario) -> Result<Self, CheckpointError> {
        if scenario.file == Path::new(EMBEDDED) {
            let base = std::env::current_dir()
                .and_then(|d| d.canonicalize())
                .map_err(|source| CheckpointError::Io {
                    path: PathBuf::from("."),
                    source,
                })?;
            return Ok(ScenarioIdentity {
                file: PathBuf::from(EMBEDDED),
                base,
                sha256: sha256_hex(DEFAULT_SCENARIO.as_bytes()),
            });
        }
        let io = |source| CheckpointError::Io {
            path: scenario.file.clone(),
            source,
        };
        let file = scenario.file.canonicalize().map_err(io)?;
        let text = std::fs::read(&file).map_err(io)?;
        Ok(ScenarioIdentity {
            base: file.parent().map(Path::to_owned).unwrap_or_default(),
            file,
            sha256: sha256_hex(&text),
        })
    }

    /// Reads the scenario again; refuses it when its text is not the one of the checkpoint
    /// `checkpoint`.
    pub fn load(&self, checkpoint: &Path) -> Result<Scenario, CheckpointError> {
        let (text, scenario) = if self.file == Path::new(EMBEDDED) {
            (
                DEFAULT_SCENARIO.to_owned(),
                Scenario::from_toml(DEFAULT_SCENARIO, &self.file, &self.base),
            )
        } else {
            let text =
                std::fs::read_to_string(&self.file).map_err(|source| CheckpointError::Io {
                    path: self.file.clone(),
                    source,
                })?;
            let base = self.file.parent().unwrap_or(Path::new("."));
            let scenario = Scenario::from_toml(&text, &self.file, base);
            (text, scenario)
        };
        let now = sha256_hex(text.as_bytes());
        if now != self.sha256 {
            return Err(CheckpointError::ScenarioChanged {
                checkpoint: checkpoint.to_owned(),
                scenario: self.file.clone(),
                written: self.sha256.clone(),
                now,
            });
        }
        Ok(scenario?)
    }
}

/// One FMU of a checkpoint: the FMU build its state belongs to.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FmuIdentity {
    /// The instance name.
    pub instance: String,
    /// The FMU file.
    pub path: PathBuf,
    /// The GUID of its model description.
    pub guid: String,
    /// SHA-256 of the archive, hexadecimal.
    pub archive_sha256: String,
    /// SHA-256 of its platform binary, hexadecimal.
    pub binary_sha256: String,
}

impl FmuIdentity {
    /// Why `self` (of the FMU loaded now) is not `written` (of the checkpoint), if it is not.
    fn difference(&self, written: &FmuIdentity) -> Option<String> {
        if self.guid != written.guid {
            Some(format!(
                "another model: GUID {} (the checkpoint's: {})",
                self.guid, written.guid
            ))
        } else if self.binary_sha256 != written.binary_sha256 {
            Some(format!(
                "another build of the same model (GUID {}): binary SHA-256 {} (the checkpoint's: {})",
                self.guid, self.binary_sha256, written.binary_sha256
            ))
        } else if self.archive_sha256 != written.archive_sha256 {
            Some(format!(
                "the same binary in another archive (resources or model description changed): archive SHA-256 {} (the checkpoint's: {})",
                self.archive_sha256, written.archive_sha256
            ))
        } else {
            None
        }
    }
}

/// A checkpoint: see the module documentation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The scenario.
    pub scenario: ScenarioIdentity,
    /// The FMUs, in instance order.
    pub fmus: Vec<FmuIdentity>,
    /// `--checkpoint-every`: communication steps between checkpoints.
    pub every: u64,
    /// The communication point the system is at: the run continues with the step from
    /// point `point` to `point + 1`.
    pub point: u64,
    /// Its time \[s\].
    pub time: f64,
    /// Rows of `results.csv` written (header excluded).
    pub rows: u64,
    /// Bytes of `results.csv` written (header included).
    pub results_bytes: u64,
    /// The master's exchange buffers and counters.
    pub system: SystemState,
    /// The coupling algorithm's state.
    pub algorithm: AlgorithmState,
    /// Every FMU's serialized state, in instance order.
    pub slaves: Vec<Vec<u8>>,
}

impl Checkpoint {
    /// Writes the checkpoint to `path` atomically (temporary file in the same folder, fsync,
    /// rename, fsync of the folder).
    pub fn write(&self, path: &Path) -> Result<(), CheckpointError> {
        let io = |source| CheckpointError::Io {
            path: path.to_owned(),
            source,
        };
        let payload = postcard::to_allocvec(self).map_err(|e| io(io::Error::other(e)))?;
        let digest = Sha256::new()
            .chain_update(MAGIC)
            .chain_update(&payload)
            .finalize();
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let mut tmp = tempfile::Builder::new()
            .prefix(".checkpoint-")
            .suffix(".tmp")
            .tempfile_in(dir)
            .map_err(io)?;
        tmp.write_all(MAGIC).map_err(io)?;
        tmp.write_all(&payload).map_err(io)?;
        tmp.write_all(&digest).map_err(io)?;
        tmp.as_file().sync_all().map_err(io)?;
        tmp.persist(path).map_err(|e| io(e.error))?;
        // The rename is durable once the folder is.
        std::fs::File::open(dir)
            .and_then(|d| d.sync_all())
            .map_err(io)?;
        Ok(())
    }

    /// Reads and checks a checkpoint file.
    pub fn read(path: &Path) -> Result<Self, CheckpointError> {
        let bytes = std::fs::read(path).map_err(|source| {
            if source.kind() == io::ErrorKind::NotFound {
                CheckpointError::Missing {
                    path: path.to_owned(),
                }
            } else {
                CheckpointError::Io {
                    path: path.to_owned(),
                    source,
                }
            }
        })?;
        let corrupt = |message: String| CheckpointError::Corrupt {
            path: path.to_owned(),
            message,
        };
        if bytes.len() < MAGIC.len() + 32 || !bytes.starts_with(&MAGIC[..14]) {
            return Err(corrupt(
                "not a metachron checkpoint (it does not start with `metachron-ckpt`)".to_owned(),
            ));
        }
        if bytes[..MAGIC.len()] != MAGIC[..] {
            return Err(corrupt(format!(
                "format version {}, this metachron reads version {}: resume with the metachron that wrote it",
                bytes[MAGIC.len() - 1],
                MAGIC[MAGIC.len() - 1]
            )));
        }
        let (body, digest) = bytes.split_at(bytes.len() - 32);
        if Sha256::digest(body)[..] != digest[..] {
            return Err(corrupt(
                "its SHA-256 does not match its contents: the file is damaged".to_owned(),
            ));
        }
        postcard::from_bytes(&body[MAGIC.len()..])
            .map_err(|e| corrupt(format!("cannot decode it: {e}")))
    }

    /// Refuses the checkpoint when an FMU loaded now (`now`, in instance order) is not the
    /// one it was written with.
    pub fn check_fmus(&self, path: &Path, now: &[FmuIdentity]) -> Result<(), CheckpointError> {
        if now.len() != self.fmus.len() {
            return Err(CheckpointError::Mismatch {
                checkpoint: path.to_owned(),
                message: format!(
                    "it holds {} FMU instances, the scenario has {}",
                    self.fmus.len(),
                    now.len()
                ),
            });
        }
        for (now, written) in now.iter().zip(&self.fmus) {
            if let Some(difference) = now.difference(written) {
                return Err(CheckpointError::FmuChanged {
                    checkpoint: path.to_owned(),
                    instance: now.instance.clone(),
                    fmu: now.path.clone(),
                    difference,
                });
            }
        }
        Ok(())
    }
}

/// Removes the temporary files of checkpoints whose writing was interrupted (a run killed
/// between creating and renaming one) from the output folder `dir`. Best effort: what
/// cannot be removed stays.
pub fn remove_partial(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if name.starts_with(".checkpoint-") && name.ends_with(".tmp") {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// SHA-256 of a file, hexadecimal.
pub fn sha256_file(path: &Path) -> io::Result<String> {
    use std::io::Read;
    let mut hasher = Sha256::new();
    let mut file = std::fs::File::open(path)?;
    let mut buffer = vec![0; 1 << 16];
    loop {
        let n = file.read(&mut buffer)?;
        if n == 0 {
            break;
        }
        hasher.update(&buffer[..n]);
    }
    Ok(hex(&hasher.finalize()))
}

fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Why a checkpoint cannot be written or a run cannot be resumed from one.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// A file cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// There is no checkpoint.
    #[error(
        "{}: no checkpoint: the run was not started with --checkpoint-every, wrote none yet, or completed (its checkpoint is removed then)",
        path.display()
    )]
    Missing {
        /// The file looked for.
        path: PathBuf,
    },
    /// The file is not a checkpoint this metachron can read.
    #[error("{}: {message}", path.display())]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The scenario file changed since the checkpoint was written.
    #[error(
        "{}: written for scenario {} with SHA-256 {written}, but the file now has SHA-256 {now}: the scenario changed since the run started; restore it as it was to resume, or start a new run with `metachron run`",
        checkpoint.display(), scenario.display()
    )]
    ScenarioChanged {
        /// The checkpoint.
        checkpoint: PathBuf,
        /// The scenario file.
        scenario: PathBuf,
        /// Its hash when the checkpoint was written.
        written: String,
        /// Its hash now.
        now: String,
    },
    /// An FMU is not the build the checkpoint's state comes from.
    #[error(
        "{}: instance `{instance}`: {} is not the FMU the checkpoint was written with: {difference}; its state cannot be restored into it. Resume with the FMU the run started with, or start a new run with `metachron run`",
        checkpoint.display(), fmu.display()
    )]
    FmuChanged {
        /// The checkpoint.
        checkpoint: PathBuf,
        /// The instance.
        instance: String,
        /// The FMU file.
        fmu: PathBuf,
        /// What differs.
        difference: String,
    },
    /// The checkpoint does not fit the system (a defect, or a damaged file).
    #[error("{}: does not fit the system: {message}", checkpoint.display())]
    Mismatch {
        /// The checkpoint.
        checkpoint: PathBuf,
        /// What does not fit.
        message: String,
    },
    /// An FMU cannot serialize its state.
    #[error(
        "--checkpoint-every needs the FMU state serialized, but instance `{instance}` ({}) has canGetAndSetFMUstate or canSerializeFMUstate false",
        fmu.display()
    )]
    Unsupported {
        /// The instance.
        instance: String,
        /// The FMU file.
        fmu: PathBuf,
    },
    /// `results.csv` is not as the checkpoint left it.
    #[error("{}: {message}", path.display())]
    Results {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The scenario cannot be read again.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}
