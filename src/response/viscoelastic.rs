//! The Kelvin–Voigt viscoelastic Winkler layer (beyond the paper; Pandey et al. 2016 study
//! viscoelastic coatings). Dimensionless, in the slider's frame, the layer's surface $H$ obeys
//! $$ H - \mathrm{De}\,\frac{\partial H}{\partial x} = p,\qquad \mathrm{De} = \frac{\tau V}{\ell}, $$
//! $\tau$ the layer's relaxation time and $\ell = \sqrt{2Rh_0}$ the horizontal scale of §2
//! (a material point of the layer moves past the slider at speed $V$: its stress relaxes over
//! the distance $\tau V$).
//!
//! ## Symbol and memory
//! With $\hat f(k) = \int f e^{-ikx}\,dx$ (as in [`crate::response`]), $\widehat{H'} = ik\hat H$, so
//! $(1 - ik\,\mathrm{De})\hat H = \hat p$ and
//! $$ \hat K(k) = \frac{1}{1 - ik\,\mathrm{De}} = \frac{1 + ik\,\mathrm{De}}{1 + k^2\mathrm{De}^2}, $$
//! whose even part is $1/(1 + k^2\mathrm{De}^2)$ (the odd part does not lift at first order). In
//! $x$ the decaying solution is the memory integral
//! $H(x) = \frac{1}{\mathrm{De}}\int_x^\infty e^{(x - x')/\mathrm{De}}\,p(x')\,dx'$ (differentiate:
//! $\mathrm{De}\,H' = H - p$). The first-order lift (weight $k^4e^{-2k}$ from [`crate::response`]) is
//! $$ L_1(\mathrm{De}) = \frac\pi2\int_0^\infty \frac{k^4 e^{-2k}}{1 + k^2\mathrm{De}^2}\,dk . $$
//!
//! ## Small De: an asymptotic (divergent) series with a proved remainder
//! With $u = k^2\mathrm{De}^2$, $\frac{1}{1+u} = \sum_{j<J}(-u)^j + \frac{(-u)^J}{1+u}$ exactly, and
//! $\int_0^\infty k^n e^{-2k}dk = n!/2^{n+1}$, so
//! $$ L_1 = \sum_{j<J} t_j + R_J,\qquad t_j = (-1)^j\,\frac\pi2\,\frac{(4+2j)!}{2^{5+2j}}\,\mathrm{De}^{2j},\qquad
//!    R_J = (-1)^J\mathrm{De}^{2J}\frac\pi2\int_0^\infty\frac{k^{4+2J}e^{-2k}}{1+k^2\mathrm{De}^2}dk, $$
//! and $0 < |R_J| < |t_J|$ with the sign of $t_J$: the remainder is the first omitted term times a
//! $\theta \in (0, 1)$. The coefficients grow like $(2j)!$, so the series diverges for every
//! $\mathrm{De} > 0$; $|t_{j+1}/t_j| = \mathrm{De}^2(5+2j)(6+2j)/4$ is smallest-term optimal near
//! $j \approx 1/\mathrm{De} - 3$, where $|t_j| \sim e^{-2/\mathrm{De}}$. $L_1(0) = t_0 = 3\pi/8$, the
//! thin layer's value.
//!
//! ## Large De: a convergent law with a logarithm
//! Put $a = 1/\mathrm{De}$. Dividing, $\frac{k^4}{k^2 + a^2} = k^2 - a^2 + \frac{a^4}{k^2+a^2}$, and
//! $\int_0^\infty \frac{e^{-2k}}{k^2 + a^2}dk = \frac{f(2a)}{a}$ with the auxiliary function
//! $f(z) = \int_0^\infty \frac{e^{-zt}}{1+t^2}dt = \mathrm{Ci}(z)\sin z - \big(\mathrm{Si}(z) - \frac\pi2\big)\cos z$. Hence the
//! closed form
//! $$ L_1 = \frac\pi2\Big[\frac{a^2}{4} - \frac{a^4}{2} + a^5 f(2a)\Big]. $$
//! With $\mathrm{Ci}(z) = \gamma + \ln z - \mathrm{Cin}(z)$ ($\mathrm{Cin}$ and $\mathrm{Si}$ entire),
//! $f(z) = \frac\pi2\cos z + (\gamma + \ln z)\sin z - g(z)$, $g = \mathrm{Cin}\,\sin + \mathrm{Si}\cos = \sum_m g_m z^{2m+1}$
//! with rational $g_m$. So, with $\lambda = \gamma + \ln(2/\mathrm{De})$,
//! $$ L_1 = \frac{\pi}{8\mathrm{De}^2} - \frac{\pi}{4\mathrm{De}^4} +
//!   \sum_{m\ge0}\Big[\pi^2 A_m\,\mathrm{De}^{-5-2m} + \pi\,(B_m\lambda + C_m)\,\mathrm{De}^{-6-2m}\Big], $$
//! $A_m = \frac{(-4)^m}{4(2m)!}$, $B_m = \frac{(-4)^m}{(2m+1)!}$, $C_m = -4^m g_m$: a series that
//! CONVERGES for every $\mathrm{De} > 0$ (entire functions and one logarithm). Its first terms:
//! $\frac{\pi}{8}\mathrm{De}^{-2} - \frac\pi4\mathrm{De}^{-4} + \frac{\pi^2}{4}\mathrm{De}^{-5} + \pi(\lambda - 1)\mathrm{De}^{-6} - \frac{\pi^2}{2}\mathrm{De}^{-7}$;
//! the odd powers and the logarithm are the non-analytic part, from the pole of the symbol at
//! $k = i/\mathrm{De}$.
//!
//! **Tail bound.** $|A_m| \le \frac{4^m}{4(2m)!}$, $|B_m| \le \frac{4^m}{(2m+1)!}$, and the Taylor
//! coefficients of $g$ are majorised by those of $(\cosh z - 1)\sinh z + \sinh z\cosh z \le \sinh 2z$,
//! so $|g_m| \le \frac{2^{2m+1}}{(2m+1)!}$ and $|C_m| \le \frac{2\cdot16^m}{(2m+1)!}$. The majorant
//! $u_m$ of the $m$-th bracket has $u_{m+1}/u_m \le \rho = \frac{16a^2}{(2M+1)(2M+2)}$ for $m \ge M$,
//! so the terms from $M$ on sum to at most $u_M/(1-\rho)$.

use crate::exact::{PiMultiple, Rational};
use crate::notation::{Expr, Function};
use crate::numeric::wavenumber::{moment4_tail, K_MAX};
use crate::scene::material::{Factor, Law, Material, MaterialError, Parameter, Term};
use crate::value::Estimate;
use std::f64::consts::PI;

/// A Kelvin–Voigt Winkler layer with Deborah number $\mathrm{De} = \tau V/\ell \ge 0$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscoelasticLayer {
    de: f64,
}

/// Euler's constant γ (correctly rounded).
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Terms of the large-De law summed before its tail is bounded ($a \le 1$ makes the bound
/// $\rho \le 16/870$).
const LARGE_TERMS: usize = 14;

/// A series value is used for $L_1$ where its proved error is below this fraction of it; elsewhere
/// the wavenumber quadrature is (roughly $0.065 < \mathrm{De} < 1.5$).
const SERIES_ACCEPTED: f64 = 1e-13;

impl ViscoelasticLayer {
    /// The Deborah number.
    pub fn deborah(&self) -> f64 {
        self.de
    }

    /// $L_1(\mathrm{De})$ with its error: exactly $3\pi/8$ at $\mathrm{De} = 0$; the small-De series
    /// or the large-De law (proved bounds) where either reaches $10^{-13}$ relative; the
    /// wavenumber quadrature (an estimate) between.
    pub fn lift(&self) -> Estimate {
        if self.de == 0.0 {
            let v = three_pi_over_eight();
            return Estimate::bound(v, 0.5 * f64::EPSILON * v, "exact: L₁(0) = 3π/8");
        }
        for e in [self.small_de_lift(), self.large_de_lift()]
            .into_iter()
            .flatten()
        {
            if e.error() <= SERIES_ACCEPTED * e.value().abs() {
                return e;
            }
        }
        self.wavenumber_lift()
    }

    /// The wavenumber route $\frac\pi2\int_0^\infty k^4e^{-2k}\hat K\,dk$ on panels doubling from
    /// $1/\mathrm{De}$ (the poles at $\pm i/\mathrm{De}$), so that the peak of $1/(1+k^2\mathrm{De}^2)$ at
    /// $k \lesssim 1/\mathrm{De}$ is resolved however large De is. Its error is the change from
    /// 20 to 40 points per panel (an estimate) plus the proved tail.
    pub fn wavenumber_lift(&self) -> Estimate {
        crate::response::Response::first_order_lift(self)
    }

    /// The small-De series truncated at its smallest term $t_J$, with the midpoint of the proved
    /// remainder $\theta t_J$, $0 < \theta < 1$: $L_1 = \sum_{j<J}t_j + t_J/2 \pm |t_J|/2$ (plus
    /// rounding). `None` at $\mathrm{De} = 0$ (exact) — never otherwise, but the bound is useless
    /// beyond $\mathrm{De} \approx 0.3$.
    pub fn small_de_lift(&self) -> Option<Estimate> {
        if self.de == 0.0 {
            return None;
        }
        let (terms, last) = small_de_terms(self.de * self.de);
        let j = terms.len();
        // Smallest terms first: the partial sums stay small until t₀ is added.
        let sum = terms.iter().rev().sum::<f64>();
        let value = sum + 0.5 * last;
        // t_j by the recurrence carries at most (5j/2 + 1/2)ε of relative rounding (De² once,
        // two products a step); adding term j to the small partial sums at most jε of them,
        // t₀ and t_J/2 last at most ε|value| each.
        let eps = f64::EPSILON;
        let small: f64 = terms
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, t)| t.abs() * (2.5 * i as f64 + 1.0 + j as f64))
            .sum();
        let first = terms.first().map_or(0.0, |t| t.abs());
        let rounding =
            eps * (1.5 * first + small + 2.5 * j as f64 * last.abs()) + 2.0 * eps * value.abs();
        Some(Estimate::bound(
            value,
            (0.5 * last.abs() + rounding) * (1.0 + 4.0 * eps),
            format!(
                "small-De series Σ (−1)^j (π/2)(4+2j)!/2^(5+2j) De^(2j), {j} term{} to its smallest term, remainder θ·t_{j} with 0 < θ < 1 (proved)",
                if j == 1 { "" } else { "s" }
            ),
        ))
    }

    /// The convergent large-De law summed to $m < 14$ with its majorant tail bound and a
    /// rounding bound; `None` for $\mathrm{De} < 1$, where its terms cancel.
    pub fn large_de_lift(&self) -> Option<Estimate> {
        if self.de < 1.0 {
            return None;
        }
        let a = 1.0 / self.de;
        let (value, error) = large_de_sum(a);
        Some(Estimate::bound(
            value,
            error,
            format!(
                "large-De law π/(8De²) − π/(4De⁴) + Σ_m [π²A_m De^(−5−2m) + π(B_m(γ + ln(2/De)) + C_m) De^(−6−2m)], {LARGE_TERMS} brackets, convergent, tail bounded by a majorant (proved)"
            ),
        ))
    }
}

impl ViscoelasticLayer {
    /// The odd part of the symbol, $\kappa(k) = k\,\mathrm{De}/(1 + k^2\mathrm{De}^2)$, as
    /// $1/(u + 1/u)$, $u = k\,\mathrm{De}$: no overflow of $u^2$ at $\mathrm{De} = 10^{150}$.
    pub fn odd_symbol(&self, k: f64) -> f64 {
        let u = k * self.de;
        1.0 / (u + 1.0 / u)
    }

    /// $F_1$, $I_1$, $A_1$ (drag and torque at first order, [`crate::forces`]) from the odd part
    /// of the symbol, the layer's delay behind the pressure ([`crate::numeric::wavenumber`]).
    /// $\kappa \le 1/2$, $\le k\,\mathrm{De}$, $\le 1/(k\,\mathrm{De})$ keep the tail bound
    /// relative at both ends of the range. Exactly 0 at $\mathrm{De} = 0$ (Winkler, symmetric).
    pub fn first_order_loads(&self) -> crate::numeric::wavenumber::FirstOrderLoads {
        use crate::numeric::wavenumber::{first_order_loads, OddBounds};
        first_order_loads(
            &|k| self.odd_symbol(k),
            &crate::response::Response::scales(self),
            OddBounds {
                peak: 0.5,
                slope: self.de,
                decay: 1.0 / self.de,
            },
            &format!(
                "Kelvin–Voigt layer De = {}, Im K̂ = k De/(1 + k²De²)",
                crate::export::number(self.de)
            ),
        )
    }
}

fn three_pi_over_eight() -> f64 {
    PiMultiple::new(Rational::ratio(3, 8), 1).to_f64()
}

/// The terms $t_j$, $j < J$, with $J$ the index of the smallest term (or of the first term below
/// $2^{-60}$ of $t_0$), and $t_J$.
fn small_de_terms(d2: f64) -> (Vec<f64>, f64) {
    let mut t = three_pi_over_eight();
    let floor = t * 2f64.powi(-60);
    let mut terms = Vec::new();
    loop {
        let j = terms.len();
        // t_{j+1} = −t_j De² (5+2j)(6+2j)/4.
        let next = -t * d2 * ((5 + 2 * j) * (6 + 2 * j)) as f64 / 4.0;
        if next.abs() >= t.abs() || t.abs() <= floor {
            return (terms, t);
        }
        terms.push(t);
        t = next;
    }
}

/// The exact coefficients $(A_m, B_m, C_m)$ of the large-De law, $m < n$.
pub fn large_de_coefficients(n: usize) -> Vec<(Rational, Rational, Rational)> {
    // Taylor coefficients in z: cos, sin, Cin, Si (index = power of z).
    let deg = 2 * n + 2;
    let mut fact = vec![Rational::one()];
    for i in 1..=deg {
        let f = &fact[i - 1] * &Rational::from(i as i64);
        fact.push(f);
    }
    let sign = |i: usize| Rational::from(if i % 2 == 0 { 1 } else { -1 });
    // (−1)^⌊p/2⌋ / (p! · extra) on powers of the given parity, else 0.
    let term = |p: usize, parity: usize, extra: i64| {
        if p % 2 == parity {
            &sign(p / 2) / &(&fact[p] * &Rational::from(extra))
        } else {
            Rational::zero()
        }
    };
    let cos = |p: usize| term(p, 0, 1);
    let sin = |p: usize| term(p, 1, 1);
    // Cin(z) = Σ_{n≥1} (−1)^{n+1} z^{2n}/(2n (2n)!), Si(z) = Σ (−1)^n z^{2n+1}/((2n+1)(2n+1)!).
    let cin = |p: usize| match p {
        0 => Rational::zero(),
        _ => -term(p, 0, p as i64),
    };
    let si = |p: usize| term(p, 1, p as i64);
    (0..n)
        .map(|m| {
            let p = 2 * m + 1;
            let mut g = Rational::zero();
            for i in 0..=p {
                g += &(&cin(i) * &sin(p - i));
                g += &(&si(i) * &cos(p - i));
            }
            let four_m = Rational::from(4).pow(m as u32);
            let s = sign(m);
            let am = &(&s * &four_m) / &(&Rational::from(4) * &fact[2 * m]);
            let bm = &(&s * &four_m) / &fact[2 * m + 1];
            let cm = -(&four_m * &g);
            (am, bm, cm)
        })
        .collect()
}

/// The large-De coefficients in `f64` (computed once).
fn large_de_f64() -> &'static [(f64, f64, f64)] {
    static C: std::sync::OnceLock<Vec<(f64, f64, f64)>> = std::sync::OnceLock::new();
    C.get_or_init(|| {
        large_de_coefficients(LARGE_TERMS)
            .iter()
            .map(|(a, b, c)| (a.to_f64(), b.to_f64(), c.to_f64()))
            .collect()
    })
}

/// Neumaier's compensated sum: its error is at most $2\varepsilon|S| + O(n\varepsilon^2)\sum|t|$.
fn compensated_sum(terms: &[f64]) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for &t in terms {
        let u = s + t;
        c += if s.abs() >= t.abs() {
            (s - u) + t
        } else {
            (t - u) + s
        };
        s = u;
    }
    s + c
}

/// The large-De law at $a = 1/\mathrm{De} \le 1$: its value and a proved error (tail majorant plus
/// rounding: each term's relative rounding is at most $(p + 8)\varepsilon$ for the power $a^p$,
/// the logarithm's absolute error $\varepsilon(\gamma + |\ln 2a|)$ more).
fn large_de_sum(a: f64) -> (f64, f64) {
    let c = large_de_f64();
    let lambda = EULER_GAMMA + (2.0 * a).ln();
    let lambda_abs = EULER_GAMMA + (2.0 * a).ln().abs() + 1.0;
    let eps = f64::EPSILON;
    let mut terms = vec![PI / 8.0 * a * a, -PI / 4.0 * a.powi(4)];
    let mut rounding = 10.0 * eps * terms[0].abs() + 12.0 * eps * terms[1].abs();
    for (m, &(am, bm, cm)) in c.iter().enumerate() {
        let p = 5 + 2 * m as i32;
        let odd = PI * PI * am * a.powi(p);
        let even_pow = PI * a.powi(p + 1);
        let log = even_pow * bm * lambda;
        let rational = even_pow * cm;
        rounding += (p as f64 + 8.0) * eps * odd.abs()
            + (p as f64 + 13.0) * eps * (even_pow * bm).abs() * lambda_abs
            + (p as f64 + 9.0) * eps * rational.abs();
        terms.extend([odd, log, rational]);
    }
    // Tail from m = M on: the majorant u_M / (1 − ρ).
    let m = LARGE_TERMS as i32;
    let fact = |n: i32| (1..=n).map(f64::from).product::<f64>();
    let u = PI * PI * 4f64.powi(m) * a.powi(5 + 2 * m) / (4.0 * fact(2 * m))
        + PI * a.powi(6 + 2 * m) * (4f64.powi(m) * lambda_abs + 2.0 * 16f64.powi(m))
            / fact(2 * m + 1);
    let rho = 16.0 * a * a / ((2 * m + 1) * (2 * m + 2)) as f64;
    let tail = u / (1.0 - rho);
    // Smallest terms first.
    terms.reverse();
    let value = compensated_sum(&terms);
    let n = terms.len() as f64;
    let sum_abs: f64 = terms.iter().map(|t| t.abs()).sum();
    let error = tail + rounding + 2.0 * eps * value.abs() + n * n * eps * eps * sum_abs;
    (value, error * (1.0 + 4.0 * eps))
}

/// The exact coefficient of $\mathrm{De}^{2j}$ in the small-De series, $(-1)^j\frac{(4+2j)!}{2^{6+2j}}\pi$.
pub fn small_de_coefficient(j: u32) -> PiMultiple {
    let n = 4 + 2 * j as i64;
    let mut f = Rational::one();
    for i in 2..=n {
        f = &f * &Rational::from(i);
    }
    let q = &f / &Rational::from(2).pow(6 + 2 * j);
    PiMultiple::new(if j % 2 == 0 { q } else { -q }, 1)
}

impl crate::response::Response for ViscoelasticLayer {
    fn name(&self) -> String {
        format!(
            "Kelvin–Voigt layer De = {}, even part of K̂ = 1/(1 + k²De²)",
            crate::export::number(self.de)
        )
    }
    fn symbol(&self, k: f64) -> f64 {
        // (k De)² overflows to ∞ for k De > 1e154, and 1/∞ = 0 is the right limit.
        let kd = k * self.de;
        1.0 / (1.0 + kd * kd)
    }
    fn scales(&self) -> Vec<f64> {
        if self.de > 0.0 {
            vec![1.0 / self.de]
        } else {
            Vec::new()
        }
    }
    /// The symbol decreases in $k$: its value at `k` bounds it beyond.
    fn symbol_bound_beyond(&self, k: f64) -> f64 {
        self.symbol(k)
    }
    /// $\int_{K}^\infty \frac{k^4e^{-2k}}{1+k^2\mathrm{De}^2}dk \le \frac{1}{1+K^2\mathrm{De}^2}\int_K^\infty k^4e^{-2k}dk$, relative to
    /// $L_1 \approx \pi/(8\mathrm{De}^2)$ at any De.
    fn tail_bound(&self) -> f64 {
        self.symbol(K_MAX) * moment4_tail(K_MAX) * (1.0 + 2.0 * f64::EPSILON)
    }
}

/// $\lambda = \gamma + \ln(2/\mathrm{De})$ in the large-De law.
/// $\gamma_E + \ln(2/\mathrm{De})$.
const LAMBDA: Factor =
    Factor(|de| Expr::EulerGamma + Expr::call(Function::Log, Expr::quotient(Expr::int(2), de)));

impl Material for ViscoelasticLayer {
    const SCENE: &'static str = "viscoelastic";
    const TITLE: &'static str = "Kelvin–Voigt viscoelastic Winkler layer: H − De ∂H/∂x = p";
    const ABOUT: &'static str = "Kelvin–Voigt viscoelastic Winkler layer, H − De H′ = p: L1(De), its small-De series and large-De law (beyond the paper)";
    const PARAMETER: Parameter = Parameter {
        key: "de",
        flag: "--de",
        latex: "\\mathrm{De}",
        sympy: "De",
        domain: ViscoelasticLayer::DE,
        sweep_example: "1e-3..1e3",
    };

    fn at(de: f64) -> Result<Self, MaterialError> {
        Self::PARAMETER.check(de).map(|de| ViscoelasticLayer { de })
    }
    fn value(&self) -> f64 {
        self.de
    }
    fn lift(&self) -> Estimate {
        ViscoelasticLayer::lift(self)
    }
    fn exact_lift(&self) -> Option<PiMultiple> {
        (self.de == 0.0).then(|| small_de_coefficient(0))
    }
    fn routes(&self) -> Vec<(&'static str, Estimate)> {
        let mut r = vec![("wavenumber integral", self.wavenumber_lift())];
        r.extend(self.small_law_at().map(|e| ("small-De series", e)));
        r.extend(self.large_law_at().map(|e| ("large-De law", e)));
        r
    }
    fn small_law_at(&self) -> Option<Estimate> {
        self.small_de_lift()
            .filter(|e| e.error() <= 1e-3 * e.value().abs())
    }
    fn large_law_at(&self) -> Option<Estimate> {
        self.large_de_lift()
    }

    fn model() -> Vec<(String, String)> {
        use crate::export::{model_line, Statement};
        use crate::notation::Symbol;
        use crate::scene::model::{self as m, sym};
        let deformation = Symbol::fixed("H", "H", "H_def", "deformation of the layer");
        let de = || sym(Symbol::DE);
        let tau = Symbol::fixed("τ", "\\tau", "tau", "relaxation time of the layer");
        let ell = Symbol::fixed("ℓ", "\\ell", "ell", "contact length");
        let l1 = Symbol::fixed("L₁(De)", "L_1(\\mathrm{De})", "L_1", "first-order lift");
        let eta = || sym(Symbol::ETA);
        vec![
            model_line(&[
                m::gap(m::rigid_gap(Expr::one()), sym(deformation.clone())),
                Statement::new(
                    sym(deformation.clone()) - de() * Expr::derivative(sym(deformation), Symbol::X),
                    sym(m::P),
                ),
                Statement::new(
                    de(),
                    Expr::product([
                        sym(tau),
                        sym(Symbol::SPEED),
                        Expr::powi(sym(ell.clone()), -1),
                    ]),
                ),
                Statement::new(
                    sym(ell),
                    Expr::sqrt(Expr::product([
                        Expr::int(2),
                        sym(Symbol::RADIUS),
                        sym(Symbol::GAP),
                    ])),
                ),
            ]),
            model_line(&[
                m::reynolds(),
                m::far_field(),
                Statement::new(
                    Symbol::lhs("L", "L"),
                    sym(l1) * eta() + Expr::order(Expr::powi(eta(), 2)),
                ),
            ]),
        ]
    }

    fn method() -> Vec<String> {
        vec![
            "With $\\hat f(k) = \\int f e^{-ikx}dx$, $\\widehat{H'} = ik\\hat H$, so $\\hat K(k) = \\frac{1}{1 - ik\\,\\mathrm{De}}$; in $x$ this is the memory $H(x) = \\frac{1}{\\mathrm{De}}\\int_x^\\infty e^{(x-x')/\\mathrm{De}}p(x')\\,dx'$. The odd part of the symbol does not lift at first order; the even part is $\\frac{1}{1+k^2\\mathrm{De}^2}$, and with the adjoint weight $W = 12x(1-x^2)/(1+x^2)^4$ and Parseval $L_1 = \\frac\\pi2\\int_0^\\infty\\frac{k^4e^{-2k}}{1+k^2\\mathrm{De}^2}dk$.".into(),
            "Small De: $\\frac{1}{1+u} = \\sum_{j<J}(-u)^j + \\frac{(-u)^J}{1+u}$ with $u = k^2\\mathrm{De}^2$ and $\\int_0^\\infty k^ne^{-2k}dk = \\frac{n!}{2^{n+1}}$ give $L_1 = \\sum_{j<J}t_j + \\theta\\,t_J$, $t_j = (-1)^j\\frac\\pi2\\frac{(4+2j)!}{2^{5+2j}}\\mathrm{De}^{2j}$, $0 < \\theta < 1$: a divergent series whose remainder is proved smaller than the first omitted term; it is cut at its smallest term ($j \\approx 1/\\mathrm{De} - 3$, size $\\sim e^{-2/\\mathrm{De}}$).".into(),
            "Large De: $\\frac{k^4}{k^2+a^2} = k^2 - a^2 + \\frac{a^4}{k^2+a^2}$, $a = 1/\\mathrm{De}$, and $\\int_0^\\infty\\frac{e^{-2k}}{k^2+a^2}dk = \\frac{f(2a)}{a}$, $f(z) = \\mathrm{Ci}(z)\\sin z - (\\mathrm{Si}(z) - \\frac\\pi2)\\cos z$, give $L_1 = \\frac\\pi2[\\frac{a^2}{4} - \\frac{a^4}{2} + a^5f(2a)]$ exactly. Expanding the entire functions $\\cos$, $\\sin$, $\\mathrm{Si}$ and $\\mathrm{Cin} = \\gamma + \\ln z - \\mathrm{Ci}$ with exact rational coefficients gives a law that converges for every De; it is summed with a majorant bound on its tail (from $|g_m| \\le 2^{2m+1}/(2m+1)!$) and on rounding.".into(),
            "$L_1$ is taken from the series or the law where its proved error is below $10^{-13}$ of it, and otherwise from the wavenumber integral: composite Gauss–Legendre on panels doubling from $1/\\mathrm{De}$ (the poles at $k = \\pm i/\\mathrm{De}$) and from 1, 40 points per panel, the error estimated by the change from 20 points plus a proved tail bound beyond $k = 40$.".into(),
        ]
    }

    fn small_law() -> Law {
        Law {
            key: "small_de",
            title: "Small De: asymptotic series (divergent), remainder below the first omitted term".into(),
            terms: (0..5)
                .map(|j| Term {
                    coeff: small_de_coefficient(j),
                    power: 2 * j as i32,
                    factor: None,
                })
                .collect(),
            convergent: false,
            note: "t_j = (−1)^j (π/2)(4+2j)!/2^(5+2j) De^(2j); L₁(0) = 3π/8 exactly (the thin layer). The coefficients grow like (2j)!: the series diverges for every De > 0 and is cut at its smallest term, j ≈ 1/De − 3, of size ~e^(−2/De)".into(),
        }
    }

    fn large_law() -> Law {
        let c = large_de_coefficients(2);
        let mut terms = vec![
            Term {
                coeff: PiMultiple::new(Rational::ratio(1, 8), 1),
                power: -2,
                factor: None,
            },
            Term {
                coeff: PiMultiple::new(Rational::ratio(-1, 4), 1),
                power: -4,
                factor: None,
            },
        ];
        for (m, (am, bm, cm)) in c.into_iter().enumerate() {
            let p = 5 + 2 * m as i32;
            terms.push(Term {
                coeff: PiMultiple::new(am, 2),
                power: -p,
                factor: None,
            });
            terms.push(Term {
                coeff: PiMultiple::new(bm, 1),
                power: -p - 1,
                factor: Some(LAMBDA),
            });
            terms.push(Term {
                coeff: PiMultiple::new(cm, 1),
                power: -p - 1,
                factor: None,
            });
        }
        Law {
            key: "large_de",
            title: "Large De: convergent law with a logarithm".into(),
            terms,
            convergent: true,
            note: "from the closed form L₁ = (π/2)[a²/4 − a⁴/2 + a⁵ f(2a)], a = 1/De, f(z) = Ci(z) sin z − (Si(z) − π/2) cos z; converges for every De > 0. The odd powers De⁻⁵, De⁻⁷, … and the logarithm γ + ln(2/De) (from De⁻⁶ on) are the non-analytic part, from the pole of the symbol at k = i/De; the general bracket is π²A_m De^(−5−2m) + π(B_m λ + C_m) De^(−6−2m), A_m = (−4)^m/(4(2m)!), B_m = (−4)^m/(2m+1)!, C_m = −4^m g_m, g = Cin·sin + Si·cos = Σ g_m z^(2m+1)".into(),
        }
    }

    fn load_moments(&self) -> Option<crate::forces::LoadMoments<Estimate>> {
        Some(crate::scene::material::with_rigid(&[self
            .first_order_loads()
            .order()]))
    }

    fn notes(&self) -> Vec<String> {
        vec![
            "beyond the paper: Skotheim & Mahadevan (2005) treat elastic and poroelastic layers; the Kelvin–Voigt layer (Pandey et al. 2016 study viscoelastic coatings) is added here as a new material".into(),
            "L₁ decreases strictly with De, from the thin layer's 3π/8 at De = 0 to π/(8De²) at large De, since the even part 1/(1 + k²De²) of the symbol decreases in De at every k; the odd (causal) part ik De/(1 + k²De²), which carries the layer's delay behind the pressure, does not lift at first order".into(),
            "the dimensional lift is L₁(De) times the thin layer's scale (paper §3): L = L₁(De) η p₀ l_c + O(η²)".into(),
        ]
    }
}
