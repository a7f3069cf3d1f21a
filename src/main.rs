fn main() {
    let k: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(10);
    let t = std::time::Instant::now();
    let s = asym::perturb::ThinLayerSeries::derive(k, |_| {}).unwrap();
    eprintln!("{:?}", t.elapsed());
    for k in 0..=s.orders() {
        let p=&s.pressure[k]; let poly = if p.even().is_zero() {p.odd()} else {p.even()};
        println!("{k} bits={} len={} content num bits={} den bits={}", s.pressure[k].max_bits(), poly.len(), poly.content().numer().bits(), poly.content().denom().bits());
    }
    println!("{:?}\n{:?}", s.pressure[0], s.pressure[1]);
}
