//! The `metachron` command line.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use metachron::{Scenario, run_to_dir};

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
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Run {
            scenario,
            out,
            quiet,
        } => {
            let scenario = match scenario {
                Some(path) => Scenario::from_file(&path),
                None => Scenario::default_scenario(
                    &std::env::current_dir().unwrap_or_else(|_| PathBuf::from(".")),
                ),
            };
            let result = scenario
                .map_err(metachron::RunError::from)
                .and_then(|s| run_to_dir(s, &out, !quiet));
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
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("metachron: error: {e}");
                    ExitCode::FAILURE
                }
            }
        }
    }
}
