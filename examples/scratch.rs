use asym::numeric::{solve, solve_from, Mapping, RigidGap, SolverParams};
fn main() {
    let gap = RigidGap::degenerate(2).unwrap();
    let eta = 1000.0;
    for m in [Mapping::default(), Mapping::for_softness(gap, eta)] {
        let mut prev: Option<asym::numeric::ThinLayerSolution<f64>> = None;
        for n in [65usize, 129, 257, 513, 1025, 2049] {
            let p = SolverParams {
                nodes: n,
                mapping: m,
                rigid_gap: gap,
                max_spectral_tail: f64::INFINITY,
                ..Default::default()
            };
            let s = match &prev {
                Some(pr) => solve_from(eta, &p, pr).or_else(|_| solve(eta, &p)),
                None => solve(eta, &p),
            };
            match s {
                Ok(s) => {
                    let g = s.gap_minimum();
                    println!(
                        "{m:?} N {n}: L {:.15} C {:.12} tail {:.1e} hmin {:.6} at {:.5} steps {}",
                        s.lift,
                        s.load_constant,
                        s.spectral_tail,
                        g.gap,
                        g.position,
                        s.continuation_steps
                    );
                    prev = Some(s);
                }
                Err(e) => println!("N {n}: {e}"),
            }
        }
    }
}
