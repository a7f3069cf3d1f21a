use asym::contact::DegenerateContact;
use asym::numeric::grid_series::{grid_loads, GridKernel};
fn main() {
    for ly in [0.0, 1000f64.ln()] {
        for n in [256, 512, 1024, 2048, 4096, 8192, 16384] {
            let (_, l) = grid_loads(&DegenerateContact::cylinder(), &GridKernel::HalfSpace { log_y: ly }, 2, n);
            println!("ly {ly:.3} N {n}: F2 {:.16e} I2 {:.16e} A2 {:.3e}", l.form[2], l.inverse_gap[2], l.asymmetry[2]);
        }
    }
    for n in [64, 128, 256, 1024] {
        let (_, l) = grid_loads(&DegenerateContact::cylinder(), &GridKernel::Winkler, 4, n);
        println!("Winkler N {n}: {:?}", l);
    }
}
