//! The one exact recursion (`asym::perturb::recursion`) against routes independent of it: the
//! multimodular engine, the same recursion in the general class at n = 1 (no fast paths), the
//! explicit first-order formulas, and the wavenumber quadrature of each response's symbol.

use asym::contact::{Cylinder, DegenerateContact};
use asym::exact::{ClassFunction, GapFunction, Rational};
use asym::perturb::degenerate::{DegenerateFirstOrder, DegenerateFn};
use asym::perturb::recursion;
use asym::perturb::{ThinLayerLift, ThinLayerSeries};
use asym::response::{
    exact_first_order, GridResponse, HalfSpace, Response, ThinIncompressible, Winkler,
};
use std::f64::consts::PI;

/// $\frac1\pi\int f\,dx$ for a function of the $n = 1$ general class, where every integral is
/// $q\,\pi\csc(\pi/2) = q\pi$.
fn over_pi(raw: &[(Rational, Rational)]) -> Rational {
    raw.iter().fold(Rational::zero(), |acc, (a, q)| {
        assert_eq!(
            *a,
            Rational::ratio(1, 2),
            "n = 1 integrals are multiples of π"
        );
        &acc + q
    })
}

/// Through order 12 the thin layer (cylinder class with Kronecker and, from order 12, cached
/// spectral dot products) equals the multimodular engine (residues, CRT, rational
/// reconstruction) and the same recursion run in the general class `DegenerateFn` at n = 1
/// (plain products, no fast path), scalar by scalar and pressure by pressure.
#[test]
fn thin_layer_through_order_12_equals_two_independent_routes() {
    const K: usize = 12;
    let s = ThinLayerSeries::derive(K, |_, _| {}).unwrap();
    let modular = ThinLayerLift::derive(K, |_, _| {}).unwrap();
    assert_eq!(s.lift_over_pi, modular.lift_over_pi);
    assert_eq!(s.flux_constant, modular.flux_constant);
    assert_eq!(s.torque_over_pi, modular.torque_over_pi);

    let general = recursion::derive(&DegenerateContact::cylinder(), &Winkler, K, |_| {}).unwrap();
    assert_eq!(general.flux_constant, s.flux_constant);
    for k in 0..=K {
        assert_eq!(over_pi(&general.lift[k]), s.lift_over_pi[k], "L_{k}");
        assert_eq!(over_pi(&general.torque[k]), s.torque_over_pi[k], "Γ_{k}");
        let p = &general.pressure[k];
        assert_eq!(p.part(0), *s.pressure[k].even(), "p_{k} even part");
        assert_eq!(p.part(1), *s.pressure[k].odd(), "p_{k} odd part");
    }
    // The generic call with the cylinder is what the thin layer runs.
    let direct = recursion::derive(&Cylinder, &Winkler, K, |_| {}).unwrap();
    assert_eq!(direct.pressure, s.pressure);
}

/// The first order for $1 + x^{2n}$, written out by hand in the class (the derivation the
/// degenerate engine used before it ran through the recursion):
/// $p_0' = C_0t^3 - 6t^2$, $p_1' = C_1t^3 - 6t^3p_0 - 3t\,p_0p_0'$, $L_1 = -\int x\,p_1'$.
fn hand_first_order(n: u32) -> (Rational, Rational, DegenerateFn, DegenerateFn) {
    let t = |c: i64, m: usize| DegenerateFn::monomial(n, Rational::from(c), 0, m);
    let ratio = |a: &DegenerateFn, b: &DegenerateFn| {
        DegenerateFn::integral_ratio(&a.integral_raw().unwrap(), &b.integral_raw().unwrap())
            .unwrap()
    };
    let c0 = &Rational::from(6) * &ratio(&t(1, 2), &t(1, 3));
    let dp0 = t(1, 3).scale(&c0).add(&t(-6, 2));
    let p0 = dp0.antiderivative_of_even().unwrap();
    let rest = t(1, 3).mul(&p0).unwrap().scale(&Rational::from(-6)).add(
        &t(1, 1)
            .mul(&p0)
            .unwrap()
            .mul(&dp0)
            .unwrap()
            .scale(&Rational::from(-3)),
    );
    let c1 = -ratio(&rest, &t(1, 3));
    let dp1 = rest.add(&t(1, 3).scale(&c1));
    (c0, c1, p0, dp1)
}

#[test]
fn degenerate_first_order_n_2_to_6_equals_the_hand_derivation_and_quadrature() {
    for n in 2..=6u32 {
        let d = DegenerateFirstOrder::derive(n as i64).unwrap();
        let (c0, c1, p0, dp1) = hand_first_order(n);
        assert_eq!(d.flux_constant, [c0, c1], "n = {n}");
        assert_eq!(d.pressure, p0, "n = {n}");
        assert_eq!(d.pressure_slope_1, dp1, "n = {n}");
        // p₁ leaves the class for n ≥ 2: the lift is −∫x p₁′, here against a quadrature of
        // the hand formula's p₁′ evaluated pointwise (x = tan θ, trapezoid in θ).
        let l1: f64 = d.lift[1].iter().map(|c| c.to_f64()).sum();
        let nodes = 4000;
        let h = PI / nodes as f64;
        let quad: f64 = (0..nodes)
            .map(|j| {
                let th = -PI / 2.0 + (j as f64 + 0.5) * h;
                let x = th.tan();
                let sec2 = 1.0 + x * x;
                -x * eval(&dp1, x) * sec2 * h
            })
            .sum();
        assert!(
            (l1 - quad).abs() < 1e-10 * l1.abs(),
            "n = {n}: L₁ {l1} vs quadrature {quad}"
        );
    }
}

/// $f(x)$ for the general class, from its parts.
fn eval(f: &DegenerateFn, x: f64) -> f64 {
    let n = f.n() as i32;
    let t = 1.0 / (1.0 + x.powi(2 * n));
    f.parts()
        .map(|(s, a)| {
            let c = a.coeffs_f64();
            x.powi(s as i32) * c.iter().rev().fold(0.0, |acc, &v| acc * t + v)
        })
        .sum()
}

/// The first order by the explicit formula on the cylinder, with $h_1$ given:
/// $p_1' = C_1t^3 - 6t^3h_1 - 3t\,h_1p_0'$.
fn hand_first_order_cylinder(h1: &GapFunction) -> (Rational, GapFunction, Rational) {
    let t3 = GapFunction::t_power(Rational::one(), 3);
    let p0 = GapFunction::odd_part(asym::exact::Poly::from_i64(&[0, 0, 2])).unwrap();
    let dp0 = p0.derivative();
    let known = h1
        .times_t_power(3)
        .scale(&Rational::from(-6))
        .sub(&h1.mul(&dp0).times_t_power(1).scale(&Rational::from(3)));
    let c1 = -(&known.integral_over_pi().unwrap() / &t3.integral_over_pi().unwrap());
    let p1 = known.add(&t3.scale(&c1)).decaying_antiderivative().unwrap();
    let l1 = p1.integral_over_pi().unwrap();
    (c1, p1, l1)
}

/// Half-space and thin incompressible layer: the recursion's first order equals the explicit
/// formula fed with $h_1$ from an independent route ($2\pi x/(1+x^2)$, the half-space response of
/// $p_0 = 2x/(1+x^2)^2$ by contour integration; $-p_0''$ written out in $x$ and matched
/// pointwise), and $L_1$ lies within the wavenumber quadrature's stated error.
#[test]
fn half_space_and_thin_incompressible_first_order_equal_independent_routes() {
    // h₁/π for the half-space: 2x t.
    let hs_gap = GapFunction::odd_part(asym::exact::Poly::from_i64(&[0, 2])).unwrap();
    let hs = exact_first_order(&HalfSpace::default()).unwrap();
    assert_eq!(hs.gap1, hs_gap);
    let (c1, p1, l1) = hand_first_order_cylinder(&hs_gap);
    assert_eq!((&hs.flux_constant1, &hs.pressure1), (&c1, &p1));
    assert_eq!(hs.lift1.coeff(), &l1);
    assert_eq!(hs.lift1.pi_power(), 2);

    let ti = exact_first_order(&ThinIncompressible).unwrap();
    // −p₀″ for p₀ = 2x/(1+x²)², by hand: p₀″ = 24x(x² − 1)/(1+x²)⁴.
    for x in [-2.0f64, -0.3, 0.0, 0.8, 5.0] {
        let by_hand = -24.0 * x * (x * x - 1.0) / (1.0 + x * x).powi(4);
        assert!((ti.gap1.eval_f64(x) - by_hand).abs() < 1e-14, "x = {x}");
    }
    let (c1, p1, l1) = hand_first_order_cylinder(&ti.gap1);
    assert_eq!((&ti.flux_constant1, &ti.pressure1), (&c1, &p1));
    assert_eq!(ti.lift1.coeff(), &l1);

    for (exact, quad) in [
        (hs.lift1.to_f64(), HalfSpace::default().first_order_lift()),
        (ti.lift1.to_f64(), ThinIncompressible.first_order_lift()),
        (
            exact_first_order(&Winkler).unwrap().lift1.to_f64(),
            Winkler.first_order_lift(),
        ),
    ] {
        assert!(
            (exact - quad.value()).abs() <= quad.error(),
            "{exact} vs {quad:?}"
        );
    }
}

/// The half-space's class action exists only on the cylinder's class: on $1 + x^4$ the
/// recursion refuses with the reason instead of returning a number.
#[test]
fn half_space_refuses_a_flatter_contact() {
    let e = recursion::derive(
        &DegenerateContact::new(2).unwrap(),
        &HalfSpace::default(),
        1,
        |_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("order 1"), "{e}");
}

/// The grid action of each class response against its exact class action (an independent,
/// exact route), pointwise at every node; and the half-space's mean part against
/// $K_Y[t] = \pi\log Y - \pi\log(1+x^2)$ up to a constant: the grid's normalisation at
/// infinity converges only like $1/N$ for a pressure with an $x^{-2}$ tail (a known limit,
/// `SpectralGrid::half_space_from_slope`), and a constant in $h_k$ is absorbed by $C_k$ and
/// drops from $L_k$ by parity — so the difference must be one constant, small, and shrinking
/// with $N$.
#[test]
fn grid_actions_match_the_exact_class_actions() {
    use asym::response::ClassResponse;
    let grid = asym::numeric::grid_series::SpectralGrid::new(256);
    let t = |c: i64, m: usize| GapFunction::t_power(Rational::from(c), m);
    // A zero-mean class pressure (p₀ plus d/dx of t³) and a unit of mean, t/π.
    let zero_mean = GapFunction::odd_part(asym::exact::Poly::from_i64(&[0, 0, 2]))
        .unwrap()
        .add(&t(1, 3).derivative());
    let sample = |f: &dyn Fn(f64) -> f64| grid.nodes().iter().map(|&x| f(x)).collect::<Vec<f64>>();
    let slope_of_zero_mean = zero_mean.derivative();
    let t_slope = |x: f64| -2.0 * x / (1.0 + x * x).powi(2);
    let y = 1000.0;
    let hs = HalfSpace::new(y).unwrap();
    let class = hs.act(&zero_mean).unwrap();
    let offset_at = |nodes: usize| -> f64 {
        let grid = asym::numeric::grid_series::SpectralGrid::new(nodes);
        let at = |f: &dyn Fn(f64) -> f64| grid.nodes().iter().map(|&x| f(x)).collect::<Vec<f64>>();
        let p = at(&|x| zero_mean.eval_f64(x) + 1.0 / (1.0 + x * x));
        let dp = at(&|x| slope_of_zero_mean.eval_f64(x) + t_slope(x));
        let on_grid = hs.act_on_grid(&grid, &p, &dp);
        let diff: Vec<f64> = grid
            .nodes()
            .iter()
            .zip(&on_grid)
            .map(|(&x, k)| k - PI * (class.eval_f64(x) + y.ln() - (x * x).ln_1p()))
            .collect();
        let c = diff[nodes / 2];
        for (d, x) in diff.iter().zip(grid.nodes()) {
            assert!(
                (d - c).abs() < 1e-9,
                "half-space at x = {x}: not a constant offset ({d} vs {c})"
            );
        }
        c
    };
    let (coarse, fine) = (offset_at(256), offset_at(1024));
    assert!(
        coarse.abs() < 0.05 && fine.abs() < 0.3 * coarse.abs(),
        "{coarse} → {fine}"
    );
    // A zero-mean pressure decaying like x⁻³: exact pointwise.
    let p = sample(&|x| zero_mean.eval_f64(x));
    let dp = sample(&|x| slope_of_zero_mean.eval_f64(x));
    let on_grid = hs.act_on_grid(&grid, &p, &dp);
    for (i, &x) in grid.nodes().iter().enumerate() {
        let expect = PI * class.eval_f64(x);
        assert!(
            (on_grid[i] - expect).abs() < 1e-10 * (1.0 + expect.abs()),
            "half-space at x = {x}: {} vs {expect}",
            on_grid[i]
        );
    }
    let p0 = sample(&|x| zero_mean.eval_f64(x));
    let dp0 = sample(&|x| slope_of_zero_mean.eval_f64(x));
    for (name, got, class) in [
        (
            "Winkler",
            Winkler.act_on_grid(&grid, &p0, &dp0),
            Winkler.act(&zero_mean).unwrap(),
        ),
        (
            "thin incompressible",
            ThinIncompressible.act_on_grid(&grid, &p0, &dp0),
            ThinIncompressible.act(&zero_mean).unwrap(),
        ),
    ] {
        for (i, &x) in grid.nodes().iter().enumerate() {
            let expect = class.eval_f64(x);
            assert!(
                (got[i] - expect).abs() < 1e-9 * (1.0 + expect.abs()),
                "{name} at x = {x}: {} vs {expect}",
                got[i]
            );
        }
    }
}

/// A computed first-order lift says how its error is known: the wavenumber quadrature is an
/// estimate (its 20/40-point difference is not a proof), the poroelastic small-β expansion a
/// proved bound.
#[test]
fn first_order_lift_error_kinds() {
    use asym::response::PoroelasticLayer;
    use asym::value::ErrorKind;
    for e in [
        Winkler.first_order_lift(),
        HalfSpace::default().first_order_lift(),
        PoroelasticLayer::new(1.0, 0.0).unwrap().lift_coefficient(),
    ] {
        assert_eq!(e.kind(), ErrorKind::Estimate, "{e:?}");
        assert!(e.method().contains("estimate"), "{e:?}");
    }
    let fast = PoroelasticLayer::new(1e-6, 0.0).unwrap().lift_coefficient();
    assert_eq!(fast.kind(), ErrorKind::Bound, "{fast:?}");
}

/// Winkler, but not declaring its symmetry: the recursion must then compute the asymmetry
/// moment $A_k$ itself, and find zero.
struct UndeclaredWinkler;

impl asym::response::ClassResponse for UndeclaredWinkler {
    fn pi_power(&self) -> u32 {
        0
    }
    fn act<F: ClassFunction>(&self, f: &F) -> Result<F, asym::exact::ClassError> {
        Ok(f.clone())
    }
}

/// The load moments of [`asym::forces`] from the recursion: the cylinder's fast class and the
/// general class at n = 1 agree; F₀ = 2π, I₀ = π; A_k computed (not assumed) vanishes; and
/// Σ I_k η^k matches a quadrature of ∫dx/h with h = 1 + x² + η Σ η^j p_j(x) in f64 (a route
/// that shares the p_j, not the inverse-gap series u_k), like Σ F_k η^k against ∫2x p.
#[test]
fn load_moments_agree_across_classes_and_with_quadrature() {
    use recursion::{derive_with, Questions};
    const K: usize = 8;
    let ask = Questions { loads: true };
    let fast = derive_with(&Cylinder, &Winkler, K, ask, |_| {}).unwrap();
    let general = derive_with(&DegenerateContact::cylinder(), &Winkler, K, ask, |_| {}).unwrap();
    let undeclared = derive_with(&Cylinder, &UndeclaredWinkler, K, ask, |_| {}).unwrap();
    let (l, g, u) = (
        fast.loads.as_ref().unwrap(),
        general.loads.as_ref().unwrap(),
        undeclared.loads.as_ref().unwrap(),
    );
    assert_eq!(l.form[0], Rational::from(2));
    assert_eq!(l.inverse_gap[0], Rational::one());
    for k in 0..=K {
        assert_eq!(over_pi(&g.form[k]), l.form[k], "F_{k}");
        assert_eq!(over_pi(&g.inverse_gap[k]), l.inverse_gap[k], "I_{k}");
        assert!(u.asymmetry[k].is_zero(), "A_{k} computed");
        assert_eq!(u.inverse_gap[k], l.inverse_gap[k]);
        // The form moment is twice the pressure torque on the cylinder.
        assert_eq!(
            l.form[k],
            &fast.torque[k] * &Rational::from(2),
            "F_{k} = 2Γ_{k}"
        );
        if k % 2 == 1 {
            assert!(
                l.inverse_gap[k].is_zero() && l.form[k].is_zero(),
                "parity at {k}"
            );
        }
    }
    let eta: f64 = 0.05;
    let sum = |v: &[Rational]| -> f64 {
        v.iter()
            .enumerate()
            .map(|(k, c)| c.to_f64() * PI * eta.powi(k as i32))
            .sum()
    };
    // x = tan θ: ∫dx/h = ∫dθ/(1 + η cos²θ p), smooth and periodic, so the trapezoid rule
    // converges geometrically.
    let m = 4000;
    let (mut inverse_gap, mut form) = (0.0, 0.0);
    for i in 0..m {
        let theta = -PI / 2.0 + PI * (i as f64 + 0.5) / m as f64;
        let x = theta.tan();
        let p: f64 = fast
            .pressure
            .iter()
            .enumerate()
            .map(|(k, pk)| pk.eval_f64(x) * eta.powi(k as i32))
            .sum();
        let c2 = theta.cos().powi(2);
        inverse_gap += 1.0 / (1.0 + eta * c2 * p);
        form += 2.0 * x * p / c2;
    }
    inverse_gap *= PI / m as f64;
    form *= PI / m as f64;
    // The series is truncated at η⁹ ≈ 2e-12 (times growing coefficients).
    assert!(
        (sum(&l.inverse_gap) - inverse_gap).abs() < 1e-9,
        "{} vs {inverse_gap}",
        sum(&l.inverse_gap)
    );
    assert!(
        (sum(&l.form) - form).abs() < 1e-9,
        "{} vs {form}",
        sum(&l.form)
    );
}
