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
    let exact = ThinLayerSeries::derive(K, |_, _| {}).unwrap();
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

fn spin(n: i64, d: i64) -> asym::forces::Rotation {
    asym::forces::Rotation::new(Rational::ratio(n, d)).unwrap()
}

/// Spins across the whole range: both ends, rolling, counter-rolling, none, a generic one.
fn spins() -> Vec<asym::forces::Rotation> {
    [(-10, 1), (-1, 1), (0, 1), (3, 10), (1, 1), (10, 1)]
        .into_iter()
        .map(|(n, d)| spin(n, d))
        .collect()
}

/// The exact engine (the recursion's loads: $I_k$ through $1/g$ in the class, $F_k$ by
/// [`asym::contact::ExactContact::form_integral`]) against the multimodular engine ($I_k$
/// modulo primes, $F_k = 2\Gamma_k$): $I_k$, $F_k$, and from them $D_k$, $T_k$ at every spin and
/// $\omega^*_k$, term by term through order 41. The exact engine's odd $I_k$ are computed in
/// the class (the multimodular engine builds them in), and found zero.
#[test]
fn exact_and_modular_engines_agree_on_every_load_through_order_41() {
    const K: usize = 41;
    let exact = ThinLayerSeries::derive_exact(K, true, |_| {}).unwrap();
    let modular = ThinLayerLift::derive_with(K, true, |_, _| {}).unwrap();
    let series = ThinLayerSeries::derive_with(K, true, |_, _| {}).unwrap();
    assert_eq!(series.loads, exact.loads, "the multimodular series' loads");
    let (e, m) = (exact.loads.unwrap(), modular.load_moments().unwrap());
    assert_eq!(e.inverse_gap, m.inverse_gap);
    assert_eq!(e.form, m.form);
    assert!(e.asymmetry.iter().all(Rational::is_zero));
    for k in (1..=K).step_by(2) {
        assert!(
            e.inverse_gap[k].is_zero() && e.form[k].is_zero(),
            "order {k}"
        );
    }
    for r in spins() {
        let (d, t) = (e.drag(&r), e.axial_torque(&r));
        assert_eq!(d, m.drag(&r), "drag at ω = {}", r.omega());
        assert_eq!(t, m.axial_torque(&r), "torque at ω = {}", r.omega());
        // Parity: drag and torque even in η at every spin, computed.
        for k in (1..=K).step_by(2) {
            assert!(
                d[k].is_zero() && t[k].is_zero(),
                "order {k}, ω = {}",
                r.omega()
            );
        }
        // Finite values at the ends of the range, (1 + ω)^{k+1} included.
        assert!(d.iter().chain(&t).all(|q| q.to_f64().is_finite()));
    }
    let (we, wm) = (e.rotation_rate().unwrap(), m.rotation_rate().unwrap());
    assert_eq!(we, wm);
    // The multimodular balance against the same balance on the rationals themselves.
    assert_eq!(we, e.rotation_rate_direct().unwrap());
    assert!(we.iter().skip(1).step_by(2).all(Rational::is_zero));
    // First nonzero order 2, (I₂ − Γ₂)/(2π) in the moments over π.
    assert!(we[0].is_zero() && !we[2].is_zero());
    let two = Rational::from(2);
    assert_eq!(we[2], &(&e.inverse_gap[2] - &(&e.form[2] / &two)) / &two);
}

/// The drag and the torque straight from the tractions, in the class, with no moment identity:
/// $\tau = (1-\omega)/h + hp'/2$ with $p = (1+\omega)P(\zeta)$, so
/// $T_k(\omega) = (1+\omega)^k[(1-\omega)I_k + (1+\omega)S_k]$ with $S_k = \frac12[\eta^k]\int hP'$ summed
/// term by term ($h_0 = 1/t$, $h_j = p_{j-1}$), $I_k = \int t\,u_k$ with $u = 1/g$ from
/// [`asym::exact::GapFunction::mul`] (not the recursion's dot products), and
/// $D_k = -(1+\omega)^{k+1}\int 2x\,p_k - T_k$. Against [`asym::forces::LoadMoments`], which uses
/// $\frac12\int hp' = -\frac12(F + A)$.
#[test]
fn drag_and_torque_from_the_tractions_in_the_class() {
    use asym::exact::GapFunction;
    const K: usize = 11;
    let s = ThinLayerSeries::derive_with(K, true, |_, _| {}).unwrap();
    let loads = s.loads.as_ref().unwrap();
    let t = |m: usize| GapFunction::t_power(Rational::one(), m);
    let g: Vec<GapFunction> = std::iter::once(t(0))
        .chain(s.pressure[..K].iter().map(|p| p.times_t_power(1)))
        .collect();
    let mut u = vec![t(0)];
    for k in 1..=K {
        let mut sum = GapFunction::zero();
        for j in 1..=k {
            sum = sum.sub(&g[j].mul(&u[k - j]));
        }
        u.push(sum);
    }
    let half = Rational::ratio(1, 2);
    for (k, u_k) in u.iter().enumerate() {
        let i_k = u_k.times_t_power(1).integral_over_pi().unwrap();
        assert_eq!(i_k, loads.inverse_gap[k], "I_{k}");
        // ½[η^k]∫hP′: h₀P′_k = P′_k/t (every P′_k carries t²), then p_{j−1}P′_{k−j}.
        let dp = |j: usize| s.pressure[j].derivative();
        let mut hdp = {
            let d = dp(k);
            let even = d.even().shift_down(1).unwrap();
            let odd = d.odd().shift_down(1).unwrap();
            GapFunction::new(even, odd).unwrap()
        };
        for j in 1..=k {
            hdp = hdp.add(&s.pressure[j - 1].mul(&dp(k - j)));
        }
        let s_k = &hdp.integral_over_pi().unwrap() * &half;
        let form_k = &s.pressure[k].moment_over_pi().unwrap() * &Rational::from(2);
        assert_eq!(form_k, loads.form[k], "F_{k}");
        for r in spins() {
            let (e, sl) = (r.entrainment(), r.slip());
            let t_k = &e.pow(k as u32) * &(&(&sl * &i_k) + &(&e * &s_k));
            let d_k = -(&(&e.pow(k as u32 + 1) * &form_k) + &t_k);
            assert_eq!(t_k, loads.axial_torque(&r)[k], "T_{k} at ω = {}", r.omega());
            assert_eq!(d_k, loads.drag(&r)[k], "D_{k} at ω = {}", r.omega());
        }
    }
}

/// Pure rolling, $\omega = 1$: the surfaces move together, no Couette shear, $\tau = hp'/2$,
/// so the inverse gap drops out: $T_k = D_k = -2^kF_k$ (with $A = 0$), whatever $I_k$ is. And
/// $\omega = -1$: no entrainment, no pressure, pure Couette shear $\tau = 2/h_b$: $T = 2\pi$,
/// $D = -2\pi$, every higher order zero.
#[test]
fn pure_rolling_has_no_couette_shear_and_counter_rolling_no_pressure() {
    const K: usize = 21;
    let m = ThinLayerLift::derive_with(K, true, |_, _| {})
        .unwrap()
        .load_moments()
        .unwrap();
    let rolling = spin(1, 1);
    let mut scrambled = m.clone();
    scrambled.inverse_gap = (0..=K).map(|k| Rational::from(k as i64 + 7)).collect();
    assert_eq!(m.axial_torque(&rolling), scrambled.axial_torque(&rolling));
    assert_eq!(m.drag(&rolling), scrambled.drag(&rolling));
    for k in 0..=K {
        let expected = -(&Rational::from(2).pow(k as u32) * &m.form[k]);
        assert_eq!(m.axial_torque(&rolling)[k], expected, "T_{k}(1)");
        assert_eq!(m.drag(&rolling)[k], expected, "D_{k}(1)");
    }
    let counter = spin(-1, 1);
    let (t, d) = (m.axial_torque(&counter), m.drag(&counter));
    assert_eq!((&t[0], &d[0]), (&Rational::from(2), &Rational::from(-2)));
    assert!(t[1..].iter().chain(&d[1..]).all(Rational::is_zero));
}

/// The rigid resistance matrix: $D_0 = -2\pi$ at every spin (so $\partial D_0/\partial\omega = 0$)
/// and $T_0 = -2\pi\omega$, linear, vanishing without spin (so $\partial T_0/\partial V|_\Omega =
/// T_0(0) = 0$): the off-diagonal entries are equal (Lorentz reciprocity), both zero, and the
/// diagonal is $(2\pi, 2\pi)$, positive (the dissipation $-(DV + T\Omega)$ is positive).
#[test]
fn rigid_resistance_matrix_is_symmetric_and_positive() {
    let m = ThinLayerLift::derive_with(1, true, |_, _| {})
        .unwrap()
        .load_moments()
        .unwrap();
    let d0 = |r: &asym::forces::Rotation| m.drag(r)[0].clone();
    let t0 = |r: &asym::forces::Rotation| m.axial_torque(r)[0].clone();
    let none = asym::forces::Rotation::none();
    for r in spins() {
        assert_eq!(d0(&r), Rational::from(-2), "D₀ over π at ω = {}", r.omega());
        assert_eq!(t0(&r), &Rational::from(-2) * r.omega(), "T₀ over π");
        // Dissipation per V², over π: −(D₀ + T₀ω) = 2 + 2ω² > 0.
        let dissipation = -(&d0(&r) + &(&t0(&r) * r.omega()));
        assert!(dissipation > Rational::zero());
    }
    let d_slope = &d0(&spin(1, 1)) - &d0(&none);
    assert_eq!(d_slope, t0(&none));
    assert!(d_slope.is_zero());
}

/// The report's checks agree (rigid drag, rigid torque, reciprocity) at both ends of the spin
/// range, for both engines, and every format renders (regression: at ω = −1 the zero of the
/// pressure divided by p₀′(0) = 0 and panicked).
#[test]
fn report_checks_agree_at_the_ends_of_the_spin_range() {
    use asym::scene::thin_layer::{lift_report_with, report_with, Motion};
    let series = ThinLayerSeries::derive_with(5, true, |_, _| {}).unwrap();
    let lift = ThinLayerLift::derive_with(5, true, |_, _| {}).unwrap();
    for r in spins() {
        let motion = Motion {
            rotation: r.clone(),
            forces: true,
            free_rotation: true,
        };
        for report in [
            report_with(&series, &motion),
            lift_report_with(&lift, &motion),
        ] {
            assert!(
                report.checks.iter().all(|c| c.agrees()),
                "ω = {}",
                r.omega()
            );
            assert!(report.series("drag").is_some() && report.series("rotation_rate").is_some());
            assert!(!report.notes.iter().any(|n| n.contains("VIOLATED")));
            // Every format renders at every spin (ω = −1: no pressure at all).
            for f in asym::export::Format::ALL {
                assert!(!report.render(f).is_empty());
            }
        }
    }
}

/// The closed forms in $n$ of the sliding degenerate body, by hand from the tractions with
/// $J_m = \int t^m = \frac1n\frac{\Gamma(m - 1/2n)}{\Gamma(m)\Gamma(1-1/2n)}\pi\csc\frac{\pi}{2n}$
/// and $C_0 = 24n/(4n-1)$: $D_0 = \frac{C_0}{2}J_2 - 4J_1 = -\frac{2(2n+1)}{n(4n-1)}\pi\csc\frac{\pi}{2n}$
/// and $T_0 = \frac{C_0}{2}J_2 - 2J_1 = \frac{4(n-1)}{n(4n-1)}\pi\csc\frac{\pi}{2n}$, for every $n$;
/// and the same $D_0$, $T_0$ from the recursion's load moments ($-F_0/2 - I_0$, $I_0 - F_0/2$,
/// [`asym::contact::ExactContact::form_integral`]), with $D_1 = -F_1/2 - I_1 = 0$ from
/// `form_by_parts`.
#[test]
fn degenerate_closed_forms_and_the_recursion_loads_for_every_n() {
    use asym::contact::DegenerateContact;
    use asym::exact::csc::PiCsc;
    use asym::perturb::degenerate::DegenerateFirstOrder;
    use asym::perturb::recursion::{derive_with, Questions};
    let sum = |v: &[(Rational, Rational)], scale: Rational| -> Vec<PiCsc> {
        let mut out: Vec<PiCsc> = Vec::new();
        for (a, q) in v {
            let term = PiCsc::new(q * &scale, a);
            match out.iter_mut().find(|p| p.same_constant(&term)) {
                Some(p) => *p = p.plus(&term).unwrap(),
                None => out.push(term),
            }
        }
        out.retain(|p| !p.is_zero());
        out
    };
    let combine = |a: &[PiCsc], b: &[PiCsc]| -> Vec<PiCsc> {
        let mut out: Vec<PiCsc> = a.to_vec();
        for term in b {
            match out.iter_mut().find(|p| p.same_constant(term)) {
                Some(p) => *p = p.plus(term).unwrap(),
                None => out.push(term.clone()),
            }
        }
        out.retain(|p| !p.is_zero());
        out
    };
    for n in 1..=200i64 {
        let d = DegenerateFirstOrder::derive(n).unwrap();
        let arg = Rational::ratio(1, 2 * n);
        let drag = PiCsc::new(Rational::ratio(-2 * (2 * n + 1), n * (4 * n - 1)), &arg);
        let torque = PiCsc::new(Rational::ratio(4 * (n - 1), n * (4 * n - 1)), &arg);
        assert_eq!(d.forces.drag[0], vec![drag], "D₀, n = {n}");
        let torque_terms: Vec<PiCsc> = [torque].into_iter().filter(|p| !p.is_zero()).collect();
        assert_eq!(d.forces.shear_torque[0], torque_terms, "T₀, n = {n}");

        let contact = DegenerateContact::new(n).unwrap();
        let s = derive_with(
            &contact,
            &asym::response::Winkler,
            1,
            Questions { loads: true },
            |_| {},
        )
        .unwrap();
        let loads = s.loads.unwrap();
        let half = Rational::ratio(-1, 2);
        for k in 0..=1 {
            let by_moments_drag = combine(
                &sum(&loads.form[k], half.clone()),
                &sum(&loads.inverse_gap[k], Rational::from(-1)),
            );
            let by_moments_torque = combine(
                &sum(&loads.form[k], half.clone()),
                &sum(&loads.inverse_gap[k], Rational::one()),
            );
            assert_eq!(by_moments_drag, d.forces.drag[k], "D_{k}, n = {n}");
            assert_eq!(
                by_moments_torque, d.forces.shear_torque[k],
                "T_{k}, n = {n}"
            );
        }
    }
}

/// The CLI: JSON lists `drag`, `axial_torque`, `rotation_rate` with one entry per order (order,
/// exact, latex, value, error), only when asked; `--free-rotation` implies `--forces`; both
/// engines; the degenerate scene's two orders.
#[test]
fn cli_forces_json_lists() {
    let entries = |v: &serde_json::Value, key: &str| -> Option<usize> {
        v["series"][key]["entries"]
            .as_array()
            .or_else(|| v["series"][key].as_array())
            .map(Vec::len)
    };
    let plain = crate::asym_json(&["derive", "thin-layer", "--orders", "5", "--format", "json"]);
    assert!(plain["series"].get("drag").is_none(), "opt-in");
    for lift_only in [false, true] {
        let mut args = vec!["derive", "thin-layer", "--orders", "7", "--free-rotation"];
        args.extend(["--omega", "0.3", "--format", "json"]);
        if lift_only {
            args.push("--lift-only");
        }
        let v = crate::asym_json(&args);
        for key in ["drag", "axial_torque", "rotation_rate"] {
            assert_eq!(
                entries(&v, key),
                Some(8),
                "{key} in {args:?}: {}",
                v["series"]
            );
        }
        let text = v.to_string();
        assert!(text.contains("\"3/10\""), "ω exact in the parameters");
    }
    let d = crate::asym_json(&[
        "derive",
        "degenerate",
        "--n",
        "2",
        "--forces",
        "--format",
        "json",
    ]);
    assert_eq!(entries(&d, "drag"), Some(2));
    assert_eq!(entries(&d, "axial_torque"), Some(2));
}

/// Bad input exits 2, naming the value and the accepted range, never panicking.
#[test]
fn cli_bad_spin_exits_2_naming_value_and_range() {
    for w in [
        "11",
        "-10.0000001",
        "abc",
        "1/0",
        "1e999",
        "1e-999",
        "nan",
        "",
    ] {
        let out = crate::asym(&["derive", "thin-layer", "--forces", "--omega", w]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--omega {w:?}: {err}");
        assert!(
            err.contains("[-10, 10]") && err.contains("--omega"),
            "{w:?}: {err}"
        );
    }
    // The ends themselves are accepted, exactly.
    for w in ["-10", "10", "1e1", "-1", "2/3"] {
        crate::asym_ok(&[
            "derive",
            "thin-layer",
            "--orders",
            "3",
            "--forces",
            "--omega",
            w,
        ]);
    }
    let out = crate::asym(&[
        "derive",
        "degenerate",
        "--n",
        "2",
        "--forces",
        "--omega",
        "0.5",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("§4") && err.contains("1/2"), "{err}");
    crate::asym_ok(&[
        "derive",
        "degenerate",
        "--n",
        "2",
        "--forces",
        "--omega",
        "0",
    ]);
    let out = crate::asym(&["derive", "degenerate", "--n", "general", "--forces"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--n N"));
}

#[test]
fn thin_layer_forces_text_and_latex_snapshots() {
    for format in ["text", "latex"] {
        let mut c = std::process::Command::new(insta_cmd::get_cargo_bin("asym"));
        c.args([
            "derive",
            "thin-layer",
            "--orders",
            "5",
            "--forces",
            "--free-rotation",
        ]);
        c.args(["--format", format]);
        crate::in_snapshots!({
            insta_cmd::assert_cmd_snapshot!(format!("thin_layer_forces_{format}"), c)
        });
    }
}

/// At a spin the dimensional lift says what V is: the sliding speed, with the entrainment's
/// $(1+\omega)^2$ in the coefficient, which is $(1+\omega)^2 \cdot 3\pi/8$ (not the paper's
/// "V stands for V − ωR", its slip).
#[test]
fn spun_lift_says_what_v_is() {
    use asym::scene::thin_layer::{report_with, Motion};
    let s = ThinLayerSeries::derive(3, |_, _| {}).unwrap();
    let motion = Motion {
        rotation: spin(3, 10),
        ..Motion::default()
    };
    let r = report_with(&s, &motion);
    let lift = r
        .facts
        .iter()
        .find(|f| f.key == "dimensional_lift")
        .unwrap();
    assert!(
        lift.remark.as_deref().unwrap().contains("169/100"),
        "{:?}",
        lift.remark
    );
    let l1 = match &r.series("lift").unwrap().entries[1] {
        asym::export::Quantity::Number(q) => q.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(
        l1.coeff(),
        &(&Rational::ratio(169, 100) * &s.lift_over_pi[1])
    );
    assert!(r.series("drag").is_none());
}
