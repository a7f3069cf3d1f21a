//! Issue 15, forces beyond lift: the thin layer's and the degenerate contacts' drag, axial
//! torque and torque-free rotation rate, exact, against independent computations.

use asym::exact::Rational;
use asym::perturb::{ThinLayerLift, ThinLayerSeries};

/// The first inverse-gap moments by hand: $1/h = t/(1 + \eta t p)$, so
/// $I_1 = -\int t^2p_0 = 0$ (odd) and $I_2 = \int t^3p_0^2 - \int t^2p_1$ with $p_0 = 2xt^2$,
/// $p_1 = \frac{24}{5}t^5 - 3t^4$, $x^2 = (1-t)/t$ and $\int t^m = \pi\binom{2m-2}{m-1}4^{1-m}$:
/// $4(\frac{63}{256} - \frac{231}{1024}) - (\frac{24}{5}\frac{231}{1024} - 3\frac{63}{256}) = -\frac{21}{80}$.
#[test]
fn modular_inverse_gap_first_orders_by_hand() {
    let l = ThinLayerLift::derive_with(3, true, |_, _| {}).unwrap();
    let i = l.inverse_gap_over_pi.unwrap();
    assert_eq!(i[0], Rational::one());
    assert!(i[1].is_zero() && i[3].is_zero());
    assert_eq!(i[2], Rational::ratio(-21, 80));
}

/// `--forces` is opt-in: without it no inverse-gap series, and with it the lift, load and
/// torque are the same rationals (the extra series shares the primes, not the values).
#[test]
fn modular_forces_leave_the_other_scalars_alone() {
    let plain = ThinLayerLift::derive(21, |_, _| {}).unwrap();
    let forces = ThinLayerLift::derive_with(21, true, |_, _| {}).unwrap();
    assert!(plain.inverse_gap_over_pi.is_none());
    assert_eq!(plain.lift_over_pi, forces.lift_over_pi);
    assert_eq!(plain.flux_constant, forces.flux_constant);
    assert_eq!(plain.torque_over_pi, forces.torque_over_pi);
    assert_eq!(forces.inverse_gap_over_pi.unwrap().len(), 22);
}

/// $I_k$ by a route that shares no code with either engine's moments: the exact $p_k(x)$
/// evaluated in f64, $u = 1/g$ expanded pointwise ($g_j = t\,p_{j-1}$,
/// $u_k = -\sum_j g_ju_{k-j}$), and $\int t\,u_k\,dx$ by the $x = \tan\theta$ trapezoid rule.
#[test]
fn modular_inverse_gap_against_pointwise_quadrature() {
    const K: usize = 12;
    let exact = ThinLayerSeries::derive(K, |_| {}).unwrap();
    let modular = ThinLayerLift::derive_with(K, true, |_, _| {}).unwrap();
    let i = modular.inverse_gap_over_pi.unwrap();
    // Coefficients rounded once; Horner in t at each node.
    let horner = |c: &[f64], t: f64| c.iter().rev().fold(0.0, |a, &c| a * t + c);
    let parts: Vec<(Vec<f64>, Vec<f64>)> = exact.pressure[..K]
        .iter()
        .map(|p| (p.even().coeffs_f64(), p.odd().coeffs_f64()))
        .collect();
    // The x = tan θ midpoint rule, every order at once (exact for these rational integrands
    // once the nodes outnumber the degree).
    let nodes = 2000;
    let step = std::f64::consts::PI / nodes as f64;
    let mut sums = vec![0.0; K + 1];
    for n in 0..nodes {
        let theta = -std::f64::consts::FRAC_PI_2 + (n as f64 + 0.5) * step;
        let (x, c) = (theta.tan(), theta.cos());
        let t = 1.0 / (1.0 + x * x);
        let g: Vec<f64> = std::iter::once(1.0)
            .chain(
                parts
                    .iter()
                    .map(|(e, o)| t * (horner(e, t) + x * horner(o, t))),
            )
            .collect();
        let mut u = vec![1.0];
        for k in 1..=K {
            u.push(-(1..=k).map(|j| g[j] * u[k - j]).sum::<f64>());
        }
        for (s, u) in sums.iter_mut().zip(u) {
            *s += t * u * step / (c * c);
        }
    }
    for (k, (ik, q)) in i.iter().zip(sums).enumerate() {
        let q = q / std::f64::consts::PI;
        let scale = ik.to_f64().abs().max(1.0);
        assert!(
            (q - ik.to_f64()).abs() < 1e-11 * scale,
            "I_{k}/π: quadrature {q}, exact {ik}"
        );
    }
}

/// $\int_{\mathbb{R}} (1+x^{2n})^{-m}\,dx$ by composite Gauss–Legendre: $[0, 1]$ and, with
/// $x = 1/s$, $[1, \infty)$ as $\int_0^1 s^{2nm-2}(1+s^{2n})^{-m}ds$, on panels fine enough
/// for the wall of width $\sim 1/n$ at $x = 1$. No Beta function, no class.
fn gap_power_integral(n: u32, m: i32) -> f64 {
    let rule = asym::numeric::wavenumber::gauss_legendre_f64(20);
    let panels = 16 * n as usize + 16;
    let f = |x: f64| {
        let x2n = x.powi(2 * n as i32);
        (1.0 + x2n).powi(-m) * (1.0 + x.powi(2 * n as i32 * m - 2))
    };
    let h = 1.0 / panels as f64;
    let half: f64 = (0..panels)
        .map(|i| {
            let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
            rule.iter()
                .map(|(u, w)| w * f(0.5 * (a + b) + 0.5 * (b - a) * u))
                .sum::<f64>()
                * 0.5
                * (b - a)
        })
        .sum();
    2.0 * half
}

/// The sliding degenerate body's rigid drag and shear torque against quadrature that shares
/// nothing with the class: with $J_m = \int t^m dx$, $C_0 = 6J_2/J_3$ (solvability) and
/// $p_0' = C_0t^3 - 6t^2$, the tractions give $D_0 = \frac{C_0}{2}J_2 - 4J_1$ and
/// $T_0 = \frac{C_0}{2}J_2 - 2J_1$ (by parts once, $\int h_0'p_0 = -\int h_0p_0'$). $D_1$ and
/// $T_1$ vanish by the symmetry $x \to -x$, $\eta \to -\eta$: computed, and found zero. $n = 1$ is
/// the cylinder: $D_0 = -2\pi$, $T_0 = 0$.
#[test]
fn degenerate_drag_and_shear_torque_against_quadrature_for_every_n() {
    use asym::exact::csc::PiCsc;
    use asym::perturb::degenerate::DegenerateFirstOrder;
    for n in 1..=200u32 {
        let d = DegenerateFirstOrder::derive(n as i64).unwrap();
        let f = &d.forces;
        assert!(
            f.drag[1].iter().all(PiCsc::is_zero) && f.shear_torque[1].iter().all(PiCsc::is_zero),
            "n = {n}: D₁ = {:?}, T₁ = {:?}",
            f.drag[1],
            f.shear_torque[1]
        );
        // Every coefficient is one multiple of π csc(π/2n).
        assert_eq!(f.drag[0].len(), 1, "n = {n}: {:?}", f.drag[0]);
        // Quadrature for the first dozen and across the range, steep walls included.
        if !(n <= 12 || n % 25 == 0) {
            continue;
        }
        let j: Vec<f64> = (1..=3).map(|m| gap_power_integral(n, m)).collect();
        let c0 = 6.0 * j[1] / j[2];
        let (drag, torque) = (0.5 * c0 * j[1] - 4.0 * j[0], 0.5 * c0 * j[1] - 2.0 * j[0]);
        let exact_drag = PiCsc::sum_to_f64(&f.drag[0]);
        let exact_torque = PiCsc::sum_to_f64(&f.shear_torque[0]);
        assert!(
            (drag - exact_drag).abs() < 1e-12 * exact_drag.abs(),
            "n = {n}: D₀ exact {exact_drag}, quadrature {drag}"
        );
        assert!(
            (torque - exact_torque).abs() < 1e-12 * exact_drag.abs(),
            "n = {n}: T₀ exact {exact_torque}, quadrature {torque}"
        );
        if n == 1 {
            let pi = std::f64::consts::PI;
            assert_eq!(
                f.drag[0],
                vec![PiCsc::new(Rational::from(-2), &Rational::ratio(1, 2))]
            );
            assert!(
                f.shear_torque[0].iter().all(PiCsc::is_zero),
                "{:?}",
                f.shear_torque[0]
            );
            assert!((exact_drag + 2.0 * pi).abs() < 1e-15);
        }
    }
}
