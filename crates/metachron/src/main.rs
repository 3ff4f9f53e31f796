//! The `metachron` command line.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use metachron::{RunOptions, Scenario, resume_dir, run_to_dir};

/// FMI 2.0 co-simulation master of metachron.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Runs a scenario; writes DIR/results.csv, DIR/summary.json and DIR/system.ssp.
    Run {
        /// The scenario file (TOML, see docs/scenario.md). Without it, the embedded default
        /// scenario runs (FMU paths relative to the working directory).
        scenario: Option<PathBuf>,
        /// The output folder.
        #[arg(long, short, default_value = "out")]
        out: PathBuf,
        /// No progress lines on stderr.
        #[arg(long)]
        quiet: bool,
        /// Write OUT/checkpoint.bin every N communication steps (atomically; removed when
        /// the run completes), for `metachron resume OUT`.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
        checkpoint_every: Option<u64>,
    },
    /// Continues the run of DIR from DIR/checkpoint.bin after a crash or a kill: the scenario
    /// and the FMUs must be those the checkpoint was written with; results.csv continues at
    /// the checkpoint's row, and the results are those of an uninterrupted run, bit for bit.
    Resume {
        /// The output folder of the run.
        out: PathBuf,
        /// No progress lines on stderr.
        #[arg(long)]
        quiet: bool,
        /// Write checkpoints every N communication steps (default: as the checkpoint says).
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
        checkpoint_every: Option<u64>,
    },
    /// Draws the centreline of a cilium over its last beat cycle from a results.csv (like the
    /// paper's Fig. 4: red in the effective stroke, blue in the recovery stroke).
    Plot {
        /// The results.csv of a run whose outputs include `<instance>.cilium[i].r[j,1..2]`.
        results: PathBuf,
        /// The PNG to write.
        #[arg(long, short, default_value = "beat.png")]
        out: PathBuf,
        /// Which cilium, as its column prefix (default: the first in the file), e.g.
        /// `cilia.cilium[3]`.
        #[arg(long)]
        cilium: Option<String>,
    },
    /// Runs a scenario once per value of one FMU parameter (in parallel, JOBS at a time) into
    /// OUT/NN-VALUE/, analyses each run whose results hold cilia, and writes OUT/sweep.csv
    /// with the analysis figures per value and OUT/sweep-FIGURE.png against the value.
    Sweep {
        /// The scenario file.
        scenario: PathBuf,
        /// The swept parameter as INSTANCE.PARAMETER, e.g. `cilia.phase_rate`.
        #[arg(long, short)]
        parameter: String,
        /// The values, comma-separated TOML values, e.g. `0.1,0.3,0.5` or `"gradient","load"`.
        #[arg(long, short, allow_hyphen_values = true)]
        values: String,
        /// The output folder.
        #[arg(long, short, default_value = "sweep")]
        out: PathBuf,
        /// Runs at a time (default: the number of cores).
        #[arg(long, short, value_parser = clap::value_parser!(u64).range(1..))]
        jobs: Option<u64>,
        /// No progress lines on stderr.
        #[arg(long)]
        quiet: bool,
    },
    /// Analyses the synchrony of the cilia of a run (docs/phase.md): order parameters, the
    /// metachronal wave, flux and power per cycle into DIR/summary.json (key `analysis`),
    /// DIR/kymograph.png and DIR/snapshot.png. `run` does it by itself when the results hold
    /// several cilia.
    Analyze {
        /// The output folder of the run (with its results.csv).
        out: PathBuf,
    },
}

/// Runs the analysis of `out/results.csv` into `out` and prints its headline figures.
fn analyze(out: &std::path::Path) -> Result<(), metachron_analysis::AnalysisError> {
    let a = metachron_analysis::write_outputs(&out.join("results.csv"), out)?;
    let wave = match (a.wave.wavelength_spacings, a.wave.wavelength) {
        (Some(s), Some(l)) => format!(
            "wavelength {s:.2} spacings ({:.2} um), {:?}",
            l * 1e6,
            a.wave.direction
        ),
        _ => format!("{:?}", a.wave.direction),
    };
    eprintln!(
        "metachron: analysis of {} cilia over {:.1} cycles: Kuramoto {:.3}, phase locking {} \
         (random: {}), {wave}; synchronised after {}; written to {}",
        a.cilia,
        a.cycles,
        a.kuramoto,
        a.phase_locking
            .map_or("-".to_owned(), |l| format!("{l:.3}")),
        a.phase_locking_random
            .map_or("-".to_owned(), |l| format!("{l:.3}")),
        a.cycles_to_synchronise
            .map_or("never".to_owned(), |c| format!("{c:.1} cycles")),
        out.display()
    );
    Ok(())
}

/// Whether a results file holds the centrelines of several cilia (from its header alone).
fn several_cilia(results: &std::path::Path) -> bool {
    metachron::output::read_header(results)
        .map(|header| metachron_plot::cilia_in(&header).len() > 1)
        .unwrap_or(false)
}

fn plot(results: &std::path::Path, out: &std::path::Path, cilium: Option<String>) -> ExitCode {
    let drawn = metachron_plot::read_results(results).and_then(|(header, rows)| {
        let prefixes = metachron_plot::cilia_in(&header);
        let prefix =
            match cilium {
                Some(c) if prefixes.contains(&c) => c,
                Some(c) => {
                    return Err(metachron_plot::PlotError::Results {
                        file: results.to_owned(),
                        message: format!("no centreline of `{c}`; the file has {prefixes:?}"),
                    });
                }
                None => prefixes.into_iter().next().ok_or_else(|| {
                    metachron_plot::PlotError::Results {
                        file: results.to_owned(),
                        message: "no cilium centreline columns (`<instance>.cilium[i].r[j,1]`)"
                            .to_owned(),
                    }
                })?,
            };
        let frames = metachron_plot::beat_frames_of(results, &header, &rows, &prefix, 24)?;
        metachron_plot::plot_beat(&frames, &format!("{prefix}: last beat cycle"), out)
    });
    match drawn {
        Ok(()) => {
            eprintln!("metachron: wrote {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("metachron: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Plot {
            results,
            out,
            cilium,
        } => plot(&results, &out, cilium),
        Command::Analyze { out } => match analyze(&out) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("metachron: error: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Sweep {
            scenario,
            parameter,
            values,
            out,
            jobs,
            quiet,
        } => sweep(&scenario, &parameter, &values, &out, jobs, quiet),
        Command::Resume {
            out,
            quiet,
            checkpoint_every,
        } => {
            let options = RunOptions {
                progress: !quiet,
                checkpoint_every,
            };
            report(resume_dir(&out, &options), &out)
        }
        Command::Run {
            scenario,
            out,
            quiet,
            checkpoint_every,
        } => {
            let scenario = match scenario {
                Some(path) => Scenario::from_file(&path),
                None => Scenario::default_scenario(
                    &std::env::current_dir().unwrap_or_else(|_| PathBuf::from(".")),
                ),
            };
            let options = RunOptions {
                progress: !quiet,
                checkpoint_every,
            };
            let result = scenario
                .map_err(metachron::RunError::from)
                .and_then(|s| run_to_dir(s, &out, &options));
            report(result, &out)
        }
    }
}

/// `metachron sweep`: the runs, then one line per value.
fn sweep(
    scenario: &std::path::Path,
    parameter: &str,
    values: &str,
    out: &std::path::Path,
    jobs: Option<u64>,
    quiet: bool,
) -> ExitCode {
    let spec = match metachron::sweep::Sweep::parse(parameter, values) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("metachron: error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let jobs = jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, usize::from),
        |j| j as usize,
    );
    let options = RunOptions {
        progress: !quiet,
        checkpoint_every: None,
    };
    let result = Scenario::from_file(scenario)
        .map_err(metachron::RunError::from)
        .and_then(|s| metachron::sweep::run_sweep(&s, &spec, out, jobs, &options));
    match result {
        Ok(runs) => {
            let failed = runs.iter().filter(|r| r.loop_seconds.is_none()).count();
            eprintln!(
                "metachron: sweep of {parameter} over {} values ({failed} failed); table in {}",
                runs.len(),
                out.join("sweep.csv").display()
            );
            if failed == 0 {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            }
        }
        Err(e) => {
            eprintln!("metachron: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The last line of `run` and `resume`.
fn report(
    result: Result<metachron::output::Summary, metachron::RunError>,
    out: &std::path::Path,
) -> ExitCode {
    match result {
        Ok(summary) => {
            eprintln!(
                "metachron: {} steps to t = {} s ({}), {} rows; loop {:.3} s, master {:.3} us/step; results in {}",
                summary.steps,
                summary.end_time,
                summary.algorithm,
                summary.rows,
                summary.loop_seconds,
                summary.master_seconds_per_step * 1e6,
                out.display()
            );
            if let Some(end) = &summary.ended_by {
                eprintln!(
                    "metachron: instance `{}` ended the simulation at t = {} s (fmi2Terminated), before the stop time {} s",
                    end.instance, end.time, summary.stop_time
                );
            }
            if summary.completed
                && several_cilia(&out.join("results.csv"))
                && let Err(e) = analyze(out)
            {
                eprintln!("metachron: no analysis: {e}");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("metachron: error: {e}");
            ExitCode::FAILURE
        }
    }
}
