use asym::numeric::pade::*;
use asym::perturb::ThinLayerSeries;
fn main() {
    let s = ThinLayerSeries::derive(61, |_| {}).unwrap();
    let f = odd_lift_coefficients(&s.lift_over_pi);
    for m in 1..=15 {
        let p = Pade::new(&f, m - 1, m).unwrap().to_f64();
        println!(
            "m {m}: [m-1/m] max {:?} L(2) {} L(10) {} pole {:?}",
            p.lift_maximum(0.5, 20.0),
            p.lift(2.0),
            p.lift(10.0),
            p.poles().first()
        );
    }
}
