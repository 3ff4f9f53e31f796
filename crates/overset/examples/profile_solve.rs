//! Where the time of one quasi-steady overset solve goes, for 1 and 8 cilia, at the packaging
//! of the single-cilium `Asl.fmu` (the cases of `benches/common/mod.rs`: upright cilia turning
//! about their bases; 8 x 8 um and 8 x 16 um patches, background cells of 0.25 um, cilium
//! grids 8 x 12 x 56).
//!
//! For each case: one cold solve (the Schwarz iteration from zero hole values, as the first
//! step of a run) and one warm-started solve of the next communication step (1 / (200 x 15 Hz)
//! later, from the hole values of the first: what every later step of a run costs). For each,
//! the wall time split by part ([`OversetTimings`]), the Schwarz iterations, the GMRES
//! iterations of the cilium grids and of the background, then the seconds per communication
//! step, the core-seconds per cilium per beat cycle at 200 steps per cycle (wall time x rayon
//! threads x 200 / cilia, and from the CPU time the process used, of the warm solve: on a
//! shared machine the two differ), and the peak memory of the process (`VmHWM`).
//!
//! `cargo run --release -p metachron-overset --example profile_solve [-- 1 | 8]`
//! (both cases without an argument).

#[path = "../benches/common/mod.rs"]
mod common;

use metachron_overset::OversetSolution;
use metachron_overset::OversetTimings;

fn vm_hwm() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .map(|l| l["VmHWM:".len()..].trim().to_string())
        })
        .unwrap_or_else(|| "unknown (no /proc/self/status)".into())
}

/// CPU time \[s\] of the process so far, all threads (`utime + stime` of `/proc/self/stat`,
/// in the USER_HZ = 100 ticks of the Linux ABI).
fn cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            // The fields after the command name (in parentheses, which may hold spaces).
            let rest = &s[s.rfind(')')? + 2..];
            let f: Vec<&str> = rest.split_whitespace().collect();
            let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
            Some(ticks / 100.0)
        })
        .unwrap_or(f64::NAN)
}

fn print_solve(name: &str, s: &OversetSolution, cpu: f64) {
    let t: OversetTimings = s.timings;
    let total = t.total.as_secs_f64();
    let parts = [
        ("grid generation and checks", t.grids),
        ("cilium-grid assembly", t.assembly),
        ("background steps", t.background),
        ("interpolation to the cilium grids", t.interpolation),
        ("cilium-grid Stokes solves", t.cilium_solves),
        ("holes (cut, values, relaxation)", t.holes),
        ("forces (tractions, lumping)", t.forces),
    ];
    let accounted: f64 = parts.iter().map(|(_, d)| d.as_secs_f64()).sum();
    println!(
        "  {name}: {total:.2} s, {} Schwarz iterations, {} cilium-grid GMRES iterations, {} \
         background GMRES iterations; CPU time {cpu:.2} s ({:.2} cores busy)",
        s.schwarz_iterations,
        s.stokes_iterations,
        t.background_iterations,
        cpu / total
    );
    for (part, d) in parts {
        let d = d.as_secs_f64();
        println!("    {part:<36} {d:8.3} s  {:5.1} %", 100.0 * d / total);
    }
    println!(
        "    {:<36} {:8.3} s  {:5.1} %",
        "rest",
        total - accounted,
        100.0 * (total - accounted) / total
    );
    let sweeps = s.schwarz_iterations as f64;
    println!(
        "    per Schwarz iteration: background {:.3} s, cilium grids {:.3} s",
        t.background.as_secs_f64() / sweeps,
        t.cilium_solves.as_secs_f64() / sweeps
    );
}

fn main() {
    let counts: Vec<usize> = match std::env::args().nth(1) {
        Some(a) => vec![a.parse().expect("the argument is 1 or 8 (cilia)")],
        None => vec![1, 8],
    };
    let threads = rayon::current_num_threads();
    println!(
        "rayon threads: {threads}; communication step {:.3e} s ({} per cycle at {} Hz)",
        common::STEP,
        common::STEPS_PER_CYCLE,
        common::BEAT_FREQUENCY
    );
    for count in counts {
        let mut case = common::case(count);
        let bg = case.solver.background().model().grid().clone();
        println!(
            "{}: background {} x {} x {}, cilium grids 8 x 12 x 56 ({} cells each), hole \
             radius {:.3e} m, outer radius {:.3e} m",
            case.label,
            bg.nx(),
            bg.ny(),
            bg.nz(),
            8 * 12 * (56 + case.params.cap_cells),
            case.hole_radius,
            case.params.outer_radius
        );
        let first = common::cilia(&case.bases, 0);
        let cpu = cpu_seconds();
        let cold = case
            .solver
            .solve(&common::inputs(&first), 0.0)
            .expect("the cold solve converges");
        print_solve(
            "cold solve (from zero hole values)",
            &cold,
            cpu_seconds() - cpu,
        );
        let next = common::cilia(&case.bases, 1);
        let cpu = cpu_seconds();
        let warm = case
            .solver
            .solve(&common::inputs(&next), common::STEP)
            .expect("the warm solve converges");
        let warm_cpu = cpu_seconds() - cpu;
        print_solve(
            "warm solve (next step, from the last hole values)",
            &warm,
            warm_cpu,
        );
        let grid_bytes: usize = case.solver.grids().map(|g| g.grid().memory_bytes()).sum();
        let step = warm.timings.total.as_secs_f64();
        let per_cycle = |core_s: f64| core_s * common::STEPS_PER_CYCLE as f64 / count as f64;
        println!(
            "  seconds per communication step (warm): {step:.2} s; core-seconds per cilium per \
             beat cycle: {:.0} from the wall time x {threads} threads, {:.0} from the CPU time \
             (the paper: 26.3, the goal of issue 12: 3)",
            per_cycle(step * threads as f64),
            per_cycle(warm_cpu)
        );
        println!(
            "  cilium-grid geometry (HexGrid::memory_bytes): {:.1} MB per grid; peak memory of \
             the process so far (VmHWM): {}",
            grid_bytes as f64 / count as f64 / 1e6,
            vm_hwm()
        );
    }
}
