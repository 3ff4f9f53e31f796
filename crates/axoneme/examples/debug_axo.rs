use metachron_axoneme::*;
use nalgebra::Vector3;
fn main() {
    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = std::env::args().nth(1).unwrap().parse().unwrap();
    c.links.nexin *= std::env::args().nth(2).unwrap().parse::<f64>().unwrap();
    let mut ax = Axoneme::new(&c).unwrap();
    let n = ax.station_count();
    let mut loads = vec![CentrelineLoad::zero(); n];
    loads[n - 1].force = Vector3::new(0.0, 1e-15, 0.0);
    ax.set_centreline_loads(&loads).unwrap();
    let r = ax.solve_static(0.0, 1, &NewtonParameters::default());
    println!("{r:?}");
    let s = ax.structure();
    for (i, sp) in s.springs().iter().enumerate() {
        let t = s.spring_tension(i);
        if !t.is_finite() { println!("spring {i} {sp:?} t={t}"); break; }
    }
    for i in 0..s.node_count() { if !s.position(i).x.is_finite() { println!("node {i} nan"); break; } }
}
