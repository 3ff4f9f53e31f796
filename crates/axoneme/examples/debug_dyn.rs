use metachron_axoneme::*;
fn main() {
    let mut c = AxonemeConfig::paper();
    c.elements_per_microtubule = std::env::args().nth(1).unwrap().parse().unwrap();
    c.links.nexin *= std::env::args().nth(2).unwrap().parse::<f64>().unwrap();
    let f: f64 = std::env::args().nth(3).unwrap().parse().unwrap();
    let mut ax = Axoneme::new(&c).unwrap();
    let mut d = DyneinForcing::off(ax.station_count());
    d.waves[0].amplitude.fill(f);
    d.waves[8].amplitude.fill(-f);
    ax.set_dynein(&d).unwrap();
    let r = ax.solve_static(0.0, 1, &NewtonParameters::default());
    println!("{r:?}");
    let cl = ax.centreline();
    println!("tip {:?}", cl.last().unwrap());
    for b in 0..11 { let n = ax.beam_node(b, c.elements_per_microtubule).unwrap(); println!("beam {b} tip {:?}", ax.structure().position(n) - ax.structure().reference_position(n)); }
}
