//! The grid engine (`asym::numeric::grid_series`): the one recursion on the θ grid against the
//! exact engine, the exact first order of the degenerate contacts, spectral convergence, and
//! the rounding of the half-space action.

use asym::contact::DegenerateContact;
use asym::numeric::grid_series::{grid_series, GridKernel, SpectralGrid};
use asym::perturb::ThinLayerSeries;
use std::f64::consts::PI;

/// Winkler on the cylinder is the thin layer: the grid recursion, run to order 8, must give
/// the exact $L_k$, $C_k$ and $p_k$ of the exact engine.
#[test]
fn winkler_cylinder_reproduces_the_exact_thin_layer_through_order_8() {
    let exact = ThinLayerSeries::derive(8, |_, _| {}).unwrap();
    let s = grid_series(
        &DegenerateContact::new(1).unwrap(),
        &GridKernel::Winkler,
        8,
        256,
    );
    for k in 0..=8 {
        let l = exact.lift_over_pi[k].to_f64() * PI;
        let c = exact.flux_constant[k].to_f64();
        eprintln!("k = {k}: L {} vs {l}, C {} vs {c}", s.lift[k], s.load[k]);
        assert!(
            (s.lift[k] - l).abs() <= 1e-12 * (1.0 + l.abs()),
            "L_{k}: {} vs {l}",
            s.lift[k]
        );
        assert!(
            (s.load[k] - c).abs() <= 1e-12 * (1.0 + c.abs()),
            "C_{k}: {} vs {c}",
            s.load[k]
        );
        let scale = s.pressure[k].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (x, p) in s.nodes.iter().zip(&s.pressure[k]) {
            let want = exact.pressure[k].eval_f64(*x);
            assert!(
                (p - want).abs() <= 1e-12 * scale,
                "p_{k}({x}) = {p} vs {want}"
            );
        }
    }
}

/// $h_0 = 1 + x^4$: the grid's $L_1$ is the paper's exact $351\sqrt2\pi/1568$ (§4).
#[test]
fn quartic_contact_first_order_lift_is_exact() {
    let want = 351.0 * 2f64.sqrt() * PI / 1568.0;
    let s = grid_series(
        &DegenerateContact::new(2).unwrap(),
        &GridKernel::Winkler,
        1,
        256,
    );
    assert!((s.lift[1] - want).abs() < 1e-13, "{} vs {want}", s.lift[1]);
    // And the exact engine's value.
    let d = asym::perturb::degenerate::DegenerateFirstOrder::derive(2).unwrap();
    assert!((s.lift[1] - d.lift[1][0].to_f64()).abs() < 1e-13);
}

/// Spectral convergence: doubling N doubles the correct digits of every p_k (until rounding),
/// against the exact p_k at n = 1 and against a fine grid's interpolant at n = 2.
#[test]
fn pressures_converge_spectrally() {
    let exact = ThinLayerSeries::derive(3, |_, _| {}).unwrap();
    let n2_reference = grid_series(
        &DegenerateContact::new(2).unwrap(),
        &GridKernel::Winkler,
        3,
        1024,
    );
    let fine = SpectralGrid::new(1024);
    for n in [1u32, 2] {
        let error = |nodes: usize, k: usize| -> f64 {
            let s = grid_series(
                &DegenerateContact::new(n as i64).unwrap(),
                &GridKernel::Winkler,
                3,
                nodes,
            );
            s.nodes
                .iter()
                .zip(&s.pressure[k])
                .map(|(x, p)| {
                    let want = if n == 1 {
                        exact.pressure[k].eval_f64(*x)
                    } else {
                        fine.interpolate(&n2_reference.pressure[k], *x)
                    };
                    (p - want).abs()
                })
                .fold(0.0, f64::max)
        };
        for k in 0..=3 {
            let errs: Vec<f64> = [8usize, 16, 32, 64, 128]
                .iter()
                .map(|&m| error(m, k))
                .collect();
            eprintln!("n = {n}, p_{k}: max errors at N = 8, 16, 32, 64, 128: {errs:?}");
            for w in errs.windows(2) {
                if w[0] > 1e-10 {
                    // Digits double: −log err(2N) ≥ 1.6 (−log err(N)), or rounding is reached.
                    assert!(
                        w[1] < w[0].powf(1.6) || w[1] < 1e-13,
                        "n = {n}, p_{k}: {errs:?}"
                    );
                }
            }
            assert!(errs[4] < 1e-12, "n = {n}, p_{k}: {errs:?}");
        }
    }
}

/// The half-space action on the grid keeps its rounding at the level of the samples: the
/// orders that vanish by the symmetry x → −x (L₂, C₃) vanish to 2e-14 (1 + |L₃|) on every
/// grid, and L₃ agrees between N = 1024 and 8192 to 3e-13 (1 + |L₃|). The old action (coefficients of p sec²θ,
/// normalised by the series' value at θ = ±π/2) amplified the rounding of p at the end nodes
/// by N²: C₃ = −4e-9 and L₂ = −2e-10 at N = 4096, and L₃ moved by 2e-9 from N = 4096 to 8192.
#[test]
fn half_space_orders_keep_their_rounding() {
    for log_y in [0.0, 1000f64.ln()] {
        let l3: Vec<f64> = [1024usize, 2048, 4096, 8192]
            .iter()
            .map(|&nodes| {
                let s = grid_series(
                    &DegenerateContact::new(1).unwrap(),
                    &GridKernel::HalfSpace { log_y },
                    3,
                    nodes,
                );
                eprintln!(
                    "log Y = {log_y}, N = {nodes}: L₃ = {}, L₂ = {:e}, C₁ = {:e}, C₃ = {:e}",
                    s.lift[3], s.lift[2], s.load[1], s.load[3]
                );
                // Relative to the size of the terms, which grows with |log Y|.
                let scale = 1.0 + s.lift[3].abs();
                for v in [s.lift[0], s.lift[2], s.load[1], s.load[3]] {
                    assert!(v.abs() < 2e-14 * scale, "N = {nodes}: {v:e}");
                }
                s.lift[3]
            })
            .collect();
        for v in &l3 {
            assert!(
                (v - l3[0]).abs() < 3e-13 * (1.0 + l3[0].abs()),
                "log Y = {log_y}: {l3:?}"
            );
        }
    }
}

/// The adaptive degenerate higher orders reach their 1e-10 target for every n (the old O(N²)
/// transform stopped at 4096 nodes, where n = 200 reached only 1.3e-7 relative).
#[test]
fn degenerate_higher_orders_reach_the_target_for_every_n() {
    for n in [1u32, 2, 3, 4, 5, 8, 12, 50, 108, 150, 200] {
        let h = asym::numeric::degenerate::higher_orders_adaptive(
            DegenerateContact::new(n as i64).unwrap(),
        );
        eprintln!("n = {n}: L₃ = {:?}", h.lift3);
        assert_eq!(h.lift3.kind(), asym::value::ErrorKind::Estimate);
        assert!(
            h.lift3.error() <= 1e-10 * h.lift3.value().abs(),
            "n = {n}: {:?}",
            h.lift3
        );
        assert!(
            h.lift2.value().abs() <= h.lift2.error(),
            "n = {n}: {:?}",
            h.lift2
        );
    }
}

/// The grid's spectral derivative (offered to responses acting on the grid) against the
/// engine's pointwise $p_k'$, and its integral against the lift by parts.
#[test]
fn spectral_derivative_matches_the_pointwise_slope() {
    let grid = SpectralGrid::new(256);
    let s = asym::numeric::grid_series::series_on(
        &grid,
        &DegenerateContact::new(2).unwrap(),
        &GridKernel::Winkler,
        3,
    );
    for k in 0..=3 {
        let d = grid.derivative(&s.pressure[k]);
        let scale = s.slope[k].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in d.iter().zip(&s.slope[k]) {
            assert!((a - b).abs() < 1e-11 * scale, "p_{k}': {a} vs {b}");
        }
        let l = grid.integral(&s.pressure[k]);
        assert!((l - s.lift[k]).abs() < 1e-12 * (1.0 + l.abs()), "L_{k}");
    }
}
