//! Plots the beat of the first cilium in a results file:
//! `cargo run -p metachron-plot --example plot_beat -- out/results.csv out/beat.png`.
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let [results, png] = args.as_slice() else {
        return Err("usage: plot_beat RESULTS.csv OUT.png".into());
    };
    let (header, _) = metachron_plot::read_results(results)?;
    let prefix = metachron_plot::cilia_in(&header)
        .into_iter()
        .next()
        .ok_or("the results hold no cilium centreline")?;
    let frames = metachron_plot::beat_frames(results, &prefix, 24)?;
    metachron_plot::plot_beat(&frames, &format!("{prefix}: one beat cycle"), png)?;
    println!("wrote {}", png.display());
    Ok(())
}
