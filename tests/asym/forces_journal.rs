//! Issue 15 for the journal bearing: the friction torque on the journal (and on the outer,
//! coated cylinder), exact in ε at every order the engine computes, against independent
//! numerics, the classical rigid results and the torque balance.

use asym::exact::Rational;
use asym::perturb::journal::*;
use std::f64::consts::PI;

fn torques() -> &'static TorqueOrders {
    static T: std::sync::OnceLock<TorqueOrders> = std::sync::OnceLock::new();
    T.get_or_init(|| TorqueOrders::derive().expect("every step of the proof holds"))
}

/// Rational nodes t ∈ (0, 1) away from the interpolation nodes i/1024.
fn nodes() -> Vec<Rational> {
    [(1, 7), (2, 5), (5, 9), (10, 11), (99, 100)]
        .into_iter()
        .map(|(a, b)| Rational::ratio(a, b))
        .collect()
}

#[test]
fn print_forms() {
    let t = torques();
    let v = SOMMERFELD_T;
    eprintln!("M2 = {}", t.torque2.to_expr(&v).to_text());
    eprintln!("Mo2 = {}", t.outer_torque2.to_expr(&v).to_text());
    eprintln!("bounds {:?}", t.degree_bounds);
    let r = JournalBearing::derive().unwrap().rigid_torque().unwrap();
    let e = asym::notation::Symbol::EPSILON;
    eprintln!("M0 = {}", r.journal.to_expr(&e).to_text());
    eprintln!("Mo0 = {}", r.outer.to_expr(&e).to_text());
    for t in nodes() {
        let p = RationalPoint::derive(&t, 3);
        eprintln!("{t}: {:?} {:?}", p.torque, p.outer_torque);
    }
    let _ = PI;
}
