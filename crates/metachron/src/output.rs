//! What a run writes: `results.csv` (rows flushed as the run goes) and `summary.json`.

use std::fs::{File, OpenOptions};
use std::io::{self, BufRead, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::Duration;

use serde::Serialize;

use crate::coupling::Kind;

/// Writes `time` and the recorded columns, one row per recorded communication point.
///
/// Rows are buffered and flushed at every [`flush`](CsvRecorder::flush) (the run loop flushes
/// with each progress report, about once a second) and when the run ends or fails, so a run
/// that stops keeps the rows written before.
#[derive(Debug)]
pub struct CsvRecorder {
    path: PathBuf,
    out: BufWriter<File>,
    rows: u64,
    /// Per column after `time`: how its values are written (all Real unless set).
    kinds: Vec<Kind>,
}

impl CsvRecorder {
    /// Creates `path` and writes the header `time,<columns>`.
    pub fn create(path: &Path, columns: &[String]) -> io::Result<Self> {
        let mut out = BufWriter::with_capacity(1 << 16, File::create(path)?);
        out.write_all(b"time")?;
        for c in columns {
            out.write_all(b",")?;
            out.write_all(quote(c).as_bytes())?;
        }
        out.write_all(b"\n")?;
        out.flush()?;
        Ok(CsvRecorder {
            path: path.to_owned(),
            out,
            rows: 0,
            kinds: Vec::new(),
        })
    }

    /// Reopens `path` to continue after `rows` rows: truncates it to `bytes` (the length
    /// with those rows, as [`sync`](Self::sync) said when they were written), dropping
    /// whatever was written after, and checks that what remains is the header and `rows`
    /// rows.
    pub fn resume(path: &Path, rows: u64, bytes: u64) -> io::Result<Self> {
        let mut file = OpenOptions::new().read(true).write(true).open(path)?;
        let len = file.metadata()?.len();
        if len < bytes {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "{len} bytes, fewer than the {bytes} bytes written when the checkpoint was: the file was truncated or replaced"
                ),
            ));
        }
        file.set_len(bytes)?;
        let mut lines = 0u64;
        let mut last = b'\n';
        let mut reader = io::BufReader::new(&mut file);
        loop {
            let chunk = reader.fill_buf()?;
            if chunk.is_empty() {
                break;
            }
            lines += chunk.iter().filter(|&&b| b == b'\n').count() as u64;
            last = chunk[chunk.len() - 1];
            let n = chunk.len();
            reader.consume(n);
        }
        if lines != rows + 1 || last != b'\n' {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "the first {bytes} bytes hold {lines} lines, not the header and the {rows} rows of the checkpoint: the file was changed"
                ),
            ));
        }
        file.seek(SeekFrom::End(0))?;
        Ok(CsvRecorder {
            path: path.to_owned(),
            out: BufWriter::with_capacity(1 << 16, file),
            rows,
            kinds: Vec::new(),
        })
    }

    /// Flushes the rows to disk (`fsync`, so that they survive a crash of the machine, not
    /// only of the process) and returns the length of the file in bytes.
    pub fn sync(&mut self) -> io::Result<u64> {
        self.out.flush()?;
        self.out.get_ref().sync_data()?;
        self.out.get_mut().stream_position()
    }

    /// The file written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// How the columns after `time` are written: Real values in shortest round-trip form,
    /// Integer (and Enumeration) values as integers, Boolean values as 0 or 1. Columns
    /// beyond `kinds` are Real.
    pub fn set_kinds(&mut self, kinds: Vec<Kind>) {
        self.kinds = kinds;
    }

    /// Appends a row. Real values use Rust's shortest round-trip formatting, so reading them
    /// back gives the same `f64`; Integer and Boolean values (held as whole `f64`) are
    /// written as integers.
    #[inline]
    pub fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        write!(self.out, "{time:?}")?;
        for (k, v) in values.iter().enumerate() {
            match self.kinds.get(k) {
                Some(Kind::Integer | Kind::Boolean) => write!(self.out, ",{}", *v as i64)?,
                _ => write!(self.out, ",{v:?}")?,
            }
        }
        self.out.write_all(b"\n")?;
        self.rows += 1;
        Ok(())
    }

    /// Flushes the rows written so far to the file.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

/// A CSV field, quoted when it holds a comma or a quote (structured names like `r[1,2]`).
fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}

/// The column names of a `results.csv` that [`CsvRecorder`] wrote, read from its header
/// alone (the rows of a large array run to 10^8 bytes).
pub fn read_header(path: &Path) -> io::Result<Vec<String>> {
    let mut reader = io::BufReader::new(File::open(path)?);
    let (mut names, mut field) = (Vec::new(), String::new());
    let (mut quoted, mut line) = (false, String::new());
    loop {
        line.clear();
        if reader.read_line(&mut line)? == 0 {
            return Err(io::Error::new(
                io::ErrorKind::UnexpectedEof,
                "the header ends inside a quoted name",
            ));
        }
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    chars.next();
                    field.push('"');
                }
                ('"', _) => quoted = !quoted,
                (',', false) => names.push(std::mem::take(&mut field)),
                ('\n', false) => {
                    names.push(field);
                    return Ok(names);
                }
                (c, _) => field.push(c),
            }
        }
    }
}

/// Wall time of one instance.
#[derive(Debug, Clone, Serialize)]
pub struct InstanceTime {
    /// Instance name.
    pub instance: String,
    /// Seconds spent inside its calls during the step loop.
    pub seconds: f64,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Coupling algorithm.
    pub algorithm: String,
    /// Whether the run ended normally: at the stop time, or earlier where an FMU ended the
    /// simulation (`ended_by`).
    pub completed: bool,
    /// Why it stopped early, if it did.
    pub error: Option<String>,
    /// Start time \[s\].
    pub start_time: f64,
    /// Stop time \[s\].
    pub stop_time: f64,
    /// Time reached \[s\].
    pub end_time: f64,
    /// The FMU that ended the simulation before the stop time, if one did.
    pub ended_by: Option<EndedBy>,
    /// Communication step \[s\].
    pub step: f64,
    /// Accepted steps (pieces of halved steps included).
    pub steps: u64,
    /// Rejected (discarded and retried) steps.
    pub rejected_steps: u64,
    /// Passes over the slaves (iterations of strong coupling included).
    pub iterations: u64,
    /// Rows in `results.csv` (header excluded).
    pub rows: u64,
    /// Seconds for extraction, loading and instantiation.
    pub setup_seconds: f64,
    /// Seconds of the step loop (of the resumed part, for a resumed run).
    pub loop_seconds: f64,
    /// Seconds of the step loop spent in the master (outside FMU calls), writing rows included.
    pub master_seconds: f64,
    /// Master seconds per accepted step (of the resumed part, for a resumed run).
    pub master_seconds_per_step: f64,
    /// Seconds of the step loop inside each instance's calls.
    pub instances: Vec<InstanceTime>,
    /// Warnings (model description validation, algebraic loops).
    pub warnings: Vec<String>,
}

/// An FMU that ended the simulation: its `fmi2DoStep` answered `fmi2Discard` with
/// `fmi2Terminated` true (FMI 2.0, 4.2.3), as the Stair model of the Modelica Reference FMUs
/// does when its counter reaches 10.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EndedBy {
    /// The instance.
    pub instance: String,
    /// Where the run ended \[s\]: the end of the step if the FMU's `fmi2LastSuccessfulTime`
    /// is that (the step is kept), otherwise the start of the step.
    pub time: f64,
}

impl Summary {
    /// Writes the summary as pretty JSON.
    pub fn write(&self, path: &Path) -> io::Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(io::Error::other)?;
        std::fs::write(path, text + "\n")
    }
}

/// Seconds of a duration, as `f64`.
pub fn seconds(d: Duration) -> f64 {
    d.as_secs_f64()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_reads_back_as_written() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("results.csv");
        let columns: Vec<String> = [
            "a.x",
            "cilia.cilium[1].r[1,1]",
            "odd \"name\", with\nnewline",
            "",
        ]
        .map(str::to_owned)
        .to_vec();
        let mut recorder = CsvRecorder::create(&path, &columns).unwrap();
        recorder.row(0.0, &[1.0, 2.0, 3.0, 4.0]).unwrap();
        recorder.flush().unwrap();
        let mut expected = vec!["time".to_owned()];
        expected.extend(columns);
        assert_eq!(read_header(&path).unwrap(), expected);
    }
}
