//! `fmi-fuzz [FMU ...]`: fuzzes the named FMUs (all without names) with
//! `METACHRON_FMI_FUZZ_CALLS` calls each (default 1,000,000) from `METACHRON_FMI_FUZZ_SEED`,
//! prints the calls per second and the outcome counts, and exits non-zero on the first
//! failure. `scripts/fuzz-valgrind.sh` runs it under valgrind memcheck.

use metachron_fmi_fuzz::fuzz::{self, TARGETS};

fn main() {
    let names: Vec<String> = std::env::args().skip(1).collect();
    let targets: Vec<&'static fuzz::Target> = if names.is_empty() {
        TARGETS.iter().collect()
    } else {
        match names.iter().map(|n| fuzz::target(n).ok_or(n)).collect() {
            Ok(t) => t,
            Err(n) => {
                let known: Vec<&str> = TARGETS.iter().map(|t| t.name).collect();
                eprintln!("fmi-fuzz: unknown FMU '{n}'; known: {known:?}");
                std::process::exit(2);
            }
        }
    };
    let calls = fuzz::calls_from_env(1_000_000);
    let seed = fuzz::seed_from_env();
    let profile = std::env::var_os("METACHRON_FMI_FUZZ_PROFILE").is_some();
    let mut failed = false;
    for target in targets {
        match fuzz::run(target, calls, seed) {
            Ok(r) => {
                println!(
                    "{:<10} {:>9} calls in {:>6.2} s = {:>8.0} calls/s: {} refused, {} accepted, \
                     {} model errors, {} discarded, {} steps, {} instances, {} states \
                     deserialized",
                    target.name,
                    r.calls,
                    r.seconds,
                    r.rate(),
                    r.refused,
                    r.accepted,
                    r.model_errors,
                    r.discarded,
                    r.steps,
                    r.instances,
                    r.deserialized
                );
                println!(
                    "    calls by state: instantiated {}, initialization {}, step complete {}, \
                     step failed {}, terminated {}, error {}",
                    r.by_state[0],
                    r.by_state[1],
                    r.by_state[2],
                    r.by_state[3],
                    r.by_state[4],
                    r.by_state[5]
                );
                if profile {
                    for (name, n, s) in &r.profile {
                        println!("    {name:<22} {n:>9} {s:>8.3} s");
                    }
                }
            }
            Err(e) => {
                eprintln!("fmi-fuzz: FAILED {e}");
                failed = true;
            }
        }
    }
    if failed {
        std::process::exit(1);
    }
}
