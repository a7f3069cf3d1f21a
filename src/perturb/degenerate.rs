//! Degenerate contacts $h_0 = 1 + x^{2n}$ on a thin compressible layer (paper §4): the exact
//! first-order expansion for every $n \ge 1$.
//!
//! With $t = 1/(1+x^{2n})$ the first two orders of $h^3 p' = C - 6h$, $h = h_0 + \eta p$, are
//! $$ p_0' = C_0 t^3 - 6t^2, \qquad p_1' = C_1 t^3 - 6 t^3 p_0 - 3 t\, p_0\, p_0' . $$
//! Both live in the class $\sum_{s<2n} x^s A_s(t)$ ([`DegenerateFn`]); $C_0$ and $C_1$ follow
//! from solvability, $p_0$ is the decaying antiderivative, and the lift needs only $p_1'$:
//! $L_1 = \int p_1\,dx = -\int x\,p_1'\,dx$. For $n \ge 2$, $p_1$ itself leaves the class
//! (its antiderivative is hypergeometric), which is why the adjoint form is used.

use crate::exact::csc::PiCsc;
use crate::exact::ratfun::RationalFunction;
use crate::exact::{Poly, Rational};

/// The largest exponent of the exact first order; the accepted range is
/// [`DegenerateFirstOrder::N`].
pub const MAX_N: u32 = 200;

/// $f(x) = \sum_{s=0}^{2n-1} x^s A_s(t)$, $t = 1/(1+x^{2n})$, $A_s \in \mathbb{Q}[t]$.
///
/// Closed under products (using $x^{2n} = (1-t)/t$) and $d/dx$ (using
/// $dt/dx = -2n\,x^{2n-1}t^2$).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DegenerateFn {
    n: u32,
    parts: Vec<Poly>,
}

/// Where a first-order derivation left the class or lost solvability.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DegenerateError {
    #[error(transparent)]
    OutOfRange(#[from] crate::domain::DomainError),
    #[error("{0}")]
    Class(&'static str),
    #[error(transparent)]
    Recursion(#[from] crate::perturb::recursion::RecursionError),
}

impl From<DegenerateError> for crate::exact::ClassError {
    fn from(e: DegenerateError) -> Self {
        match e {
            DegenerateError::Class(s) => crate::exact::ClassError::LeavesClass(s),
            DegenerateError::OutOfRange(_) => {
                crate::exact::ClassError::LeavesClass("the exponent n is out of range")
            }
            DegenerateError::Recursion(_) => {
                crate::exact::ClassError::LeavesClass("the recursion failed")
            }
        }
    }
}

impl DegenerateFn {
    pub fn zero(n: u32) -> Self {
        DegenerateFn {
            n,
            parts: vec![Poly::zero(); 2 * n as usize],
        }
    }
    /// $c\,x^s t^m$.
    pub fn monomial(n: u32, c: Rational, s: usize, m: usize) -> Self {
        let mut f = DegenerateFn::zero(n);
        f.parts[s] = Poly::monomial(c, m);
        f
    }
    /// The parts $(s, A_s)$ that are not zero.
    pub fn parts(&self) -> impl Iterator<Item = (u32, &Poly)> {
        self.parts
            .iter()
            .enumerate()
            .filter(|(_, p)| !p.is_zero())
            .map(|(s, p)| (s as u32, p))
    }
    pub fn n(&self) -> u32 {
        self.n
    }
    pub fn add(&self, g: &Self) -> Self {
        DegenerateFn {
            n: self.n,
            parts: self
                .parts
                .iter()
                .zip(&g.parts)
                .map(|(a, b)| a.add(b))
                .collect(),
        }
    }
    pub fn scale(&self, c: &Rational) -> Self {
        DegenerateFn {
            n: self.n,
            parts: self.parts.iter().map(|a| a.scale(c)).collect(),
        }
    }

    // x^a A · x^b B = x^(a+b) AB, and x^(2n) = (1 − t)/t when a + b ≥ 2n.
    pub fn mul(&self, g: &Self) -> Result<Self, DegenerateError> {
        let two_n = 2 * self.n as usize;
        let mut out = DegenerateFn::zero(self.n);
        for (a, pa) in self.parts.iter().enumerate().filter(|(_, p)| !p.is_zero()) {
            for (b, pb) in g.parts.iter().enumerate().filter(|(_, p)| !p.is_zero()) {
                let prod = pa.mul(pb);
                let (s, term) = if a + b < two_n {
                    (a + b, prod)
                } else {
                    let over_t = prod.shift_down(1).ok_or(DegenerateError::Class(
                        "a product left the class (no factor t)",
                    ))?;
                    (a + b - two_n, over_t.sub(&prod))
                };
                out.parts[s] = out.parts[s].add(&term);
            }
        }
        Ok(out)
    }

    // d/dx x^s A(t) = x^(s−1) [s A − 2n t A′ + 2n t² A′] for s ≥ 1, and −2n x^(2n−1) t² A′ for s = 0.
    pub fn derivative(&self) -> Self {
        let two_n = Rational::from(2 * self.n as i64);
        let mut out = DegenerateFn::zero(self.n);
        for (s, a) in self.parts.iter().enumerate().filter(|(_, p)| !p.is_zero()) {
            let da = a.derivative();
            if s == 0 {
                let last = out.parts.len() - 1;
                out.parts[last] = out.parts[last].sub(&da.shift_up(2).scale(&two_n));
            } else {
                let t_da = da.shift_up(1);
                let term = a
                    .scale(&Rational::from(s as i64))
                    .sub(&t_da.scale(&two_n))
                    .add(&t_da.shift_up(1).scale(&two_n));
                out.parts[s - 1] = out.parts[s - 1].add(&term);
            }
        }
        out
    }

    /// $A_s(t)$, the part of $x^s$ (zero for $s \ge 2n$).
    pub fn part(&self, s: usize) -> Poly {
        self.parts.get(s).cloned().unwrap_or_default()
    }
    /// $\sum_s x^s A_s(t)$ from the parts $A_0, A_1, \dots$ (at most $2n$ of them).
    pub fn from_parts(n: u32, parts: Vec<Poly>) -> Self {
        let mut f = DegenerateFn::zero(n);
        assert!(parts.len() <= f.parts.len(), "at most 2n parts");
        for (s, p) in parts.into_iter().enumerate() {
            f.parts[s] = p;
        }
        f
    }
    /// $t^k f$.
    pub fn times_t_power(&self, k: usize) -> Self {
        DegenerateFn {
            n: self.n,
            parts: self.parts.iter().map(|a| a.shift_up(k)).collect(),
        }
    }
    /// The antiderivative vanishing at $\pm\infty$ where the class holds it: the even part
    /// $A_0(t)$ integrates to $x\,F(t)$ ([`DegenerateFn::antiderivative_of_even`]) and
    /// $x^{2n-1}A(t)$ to $G(t)$ with $G' = -A/(2nt^2)$ (from $dt/dx = -2n\,x^{2n-1}t^2$), $G(0) = 0$.
    /// `Ok(None)` when another part $x^s$, $0 < s < 2n - 1$, is present: its antiderivative is
    /// hypergeometric, outside the class.
    pub fn decaying_antiderivative_in_class(&self) -> Result<Option<Self>, DegenerateError> {
        let top = 2 * self.n as usize - 1;
        if (1..top).any(|s| !self.parts[s].is_zero()) {
            return Ok(None);
        }
        let mut even = DegenerateFn::zero(self.n);
        even.parts[0] = self.parts[0].clone();
        let mut out = even.antiderivative_of_even()?;
        let a = &self.parts[top];
        if let Some(deg) = a.degree() {
            if !a.coeff(0).is_zero() || !a.coeff(1).is_zero() {
                return Err(DegenerateError::Class(
                    "the x^(2n−1) part decays no faster than 1/x: no decaying antiderivative",
                ));
            }
            let two_n = Rational::from(2 * self.n as i64);
            let g: Vec<Rational> = (0..deg)
                .map(|m| {
                    if m == 0 {
                        Rational::zero()
                    } else {
                        -(&a.coeff(m + 1) / &(&two_n * &Rational::from(m as i64)))
                    }
                })
                .collect();
            out.parts[0] = out.parts[0].add(&Poly::from_coeffs(&g));
        }
        Ok(Some(out))
    }

    /// $h_0 f = f/t$ (every part must carry a factor $t$).
    pub fn over_t(&self) -> Result<Self, DegenerateError> {
        let parts = self
            .parts
            .iter()
            .map(|a| a.shift_down(1))
            .collect::<Option<Vec<_>>>()
            .ok_or(DegenerateError::Class("h₀ f: a part has no factor t"))?;
        Ok(DegenerateFn { n: self.n, parts })
    }

    /// $x f$.
    pub fn times_x(&self) -> Result<Self, DegenerateError> {
        self.mul(&DegenerateFn::monomial(self.n, Rational::one(), 1, 0))
    }

    /// $\int_{\mathbb{R}} f\,dx$ as $\sum_r q_r\,\pi\csc(r\pi)$, grouped by canonical constant.
    ///
    /// Odd parts integrate to zero; even parts use
    /// $\int x^{s} t^m dx = \frac1n \frac{\prod_{i=1}^{m-1}(i-a)}{(m-1)!}\pi\csc(\pi a)$,
    /// $a = \frac{s+1}{2n}$, which needs $0 < a < m$ (decay faster than $1/|x|$).
    pub fn integral(&self) -> Result<Vec<PiCsc>, DegenerateError> {
        Ok(self
            .integral_raw()?
            .into_iter()
            .map(|(r, q)| PiCsc::new(q, &r))
            .collect())
    }

    /// The integral as pairs $(a, q)$ meaning $q\,\pi\csc(a\pi)$ with $a = (s+1)/2n$ as it
    /// arises, before the constants are brought to canonical form (for formulas in $n$).
    pub fn integral_raw(&self) -> Result<Vec<(Rational, Rational)>, DegenerateError> {
        let n = self.n as i64;
        let mut by_arg: Vec<(Rational, Rational)> = Vec::new();
        for (s, part) in self.parts.iter().enumerate() {
            if s % 2 == 1 {
                continue;
            }
            for m in 0..part.len() {
                let c = part.coeff(m);
                if c.is_zero() {
                    continue;
                }
                let a = Rational::ratio(s as i64 + 1, 2 * n);
                if m == 0 || a >= Rational::from(m as i64) {
                    return Err(DegenerateError::Class(
                        "an integrand does not decay fast enough",
                    ));
                }
                // (1/n) Π_{i=1}^{m−1} (i − a) / (m−1)!
                let mut w = Rational::ratio(1, n);
                for i in 1..m as i64 {
                    w = &w * &(&(&Rational::from(i) - &a) / &Rational::from(i));
                }
                let term = &c * &w;
                match by_arg.iter_mut().find(|(r, _)| *r == a) {
                    Some((_, q)) => *q = &*q + &term,
                    None => by_arg.push((a, term)),
                }
            }
        }
        by_arg.retain(|(_, q)| !q.is_zero());
        Ok(by_arg)
    }

    /// The antiderivative vanishing at $\pm\infty$ of an even $E(t)$ (the only case the first
    /// order needs): $F = x\sum_m f_m t^m$ with $(1-2nm) f_m + 2n(m-1) f_{m-1} = e_m$.
    pub fn antiderivative_of_even(&self) -> Result<Self, DegenerateError> {
        if self.parts.iter().skip(1).any(|p| !p.is_zero()) {
            return Err(DegenerateError::Class(
                "only even functions E(t) are integrated here",
            ));
        }
        let e = &self.parts[0];
        let two_n = 2 * self.n as i64;
        let Some(deg) = e.degree() else {
            return Ok(DegenerateFn::zero(self.n));
        };
        if !e.coeff(0).is_zero() || deg < 2 {
            return Err(DegenerateError::Class(
                "the integrand does not decay or has a nonzero integral",
            ));
        }
        let mut f = vec![Rational::zero(); deg + 1];
        for m in (2..=deg).rev() {
            // f_{m−1} = (e_m − (1 − 2nm) f_m) / (2n(m − 1))
            let lhs = &e.coeff(m) - &(&Rational::from(1 - two_n * m as i64) * &f[m]);
            f[m - 1] = &lhs / &Rational::from(two_n * (m as i64 - 1));
        }
        if &Rational::from(1 - two_n) * &f[1] != e.coeff(1) {
            return Err(DegenerateError::Class(
                "nonzero integral: no decaying antiderivative",
            ));
        }
        let mut out = DegenerateFn::zero(self.n);
        out.parts[1] = Poly::from_coeffs(&f[..deg]);
        Ok(out)
    }
}

/// The exact first-order results for $h_0 = 1 + x^{2n}$.
#[derive(Clone, Debug)]
pub struct DegenerateFirstOrder {
    pub n: u32,
    /// The contact $1 + x^{2n}$ it was derived for (what the grid engine continues with).
    pub contact: crate::contact::DegenerateContact,
    /// $C_0$, $C_1$.
    pub flux_constant: [Rational; 2],
    /// $p_0$ and $p_1'$ ($p_1$ is not in the class for $n \ge 2$).
    pub pressure: DegenerateFn,
    pub pressure_slope_1: DegenerateFn,
    /// $L_0 = \int p_0$, $L_1 = \int p_1$.
    pub lift: [Vec<PiCsc>; 2],
    /// $\Gamma_0 = \int x p_0$, $\Gamma_1 = \int x p_1 = -\tfrac12\int x^2 p_1'$.
    pub torque: [Vec<PiCsc>; 2],
    /// $L_1$ and $\Gamma_0$ as $q\,\pi\csc(a\pi)$ with $a$ as it arises ($a = 3/2n$), before
    /// canonical reduction: the input of the closed forms in $n$.
    pub lift1_raw: Vec<(Rational, Rational)>,
    pub torque0_raw: Vec<(Rational, Rational)>,
    /// The drag $D_0$, $D_1$ on the body (sliding, $\omega = 0$), from the tractions directly:
    /// [`DegenerateForces`].
    pub forces: DegenerateForces,
}

/// The tangential force and the shear torque on a sliding degenerate body, orders 0 and 1,
/// each as $\sum q\,\pi\csc(a\pi)$.
///
/// With the shear stress on the body $\tau = 1/h + h\,p'/2$ (pure sliding: the wall at $-V$,
/// the body at rest) the drag is $D = -\int (p\,h_0' + \tau)\,dx$ and the shear torque
/// $T = \int\tau\,dx$, each integrand built order by order from $p_0$ and $p_1'$ and integrated
/// once; $p_1$ itself is out of the class for $n \ge 2$, so $\int h_0'p_1 = -\int h_0\,p_1'$:
/// $$ D_0 = -\!\int\! \big(h_0'p_0 + t + \tfrac{p_0'}{2t}\big),\quad
///    D_1 = -\!\int\! \big(-\tfrac12 h_0p_1' - t^2p_0 + \tfrac12 p_0p_0'\big), $$
/// $T_0 = \int (t + p_0'/(2t))$, $T_1 = \int(-t^2p_0 + \frac12 h_0p_1' + \frac12p_0p_0')$.
/// No identity of the moments ($\int h\,p' = -\int h'p$, …) is used: these are a check of the
/// moment formulas of [`crate::forces`] as much as a result.
#[derive(Clone, Debug, PartialEq)]
pub struct DegenerateForces {
    pub drag: [Vec<PiCsc>; 2],
    pub shear_torque: [Vec<PiCsc>; 2],
}

impl DegenerateForces {
    fn derive(
        p0: &DegenerateFn,
        dp0: &DegenerateFn,
        dp1: &DegenerateFn,
    ) -> Result<Self, DegenerateError> {
        let n = p0.n();
        let half = Rational::ratio(1, 2);
        let t = |m: usize| DegenerateFn::monomial(n, Rational::one(), 0, m);
        let slope = DegenerateFn::monomial(n, Rational::from(2 * n as i64), 2 * n as usize - 1, 0);
        // τ₀ = t + h₀p₀′/2, τ₁ = −t²p₀ + (h₀p₁′ + p₀p₀′)/2 (p₀ is h₁: the Winkler layer).
        let tau0 = t(1).add(&dp0.over_t()?.scale(&half));
        let tau1 = t(2)
            .mul(p0)?
            .scale(&Rational::from(-1))
            .add(&dp1.over_t()?.add(&p0.mul(dp0)?).scale(&half));
        let drag0 = slope.mul(p0)?.add(&tau0).scale(&Rational::from(-1));
        // ∫h₀′p₁ = −∫h₀p₁′.
        let drag1 = dp1
            .over_t()?
            .scale(&Rational::from(-1))
            .add(&tau1)
            .scale(&Rational::from(-1));
        Ok(DegenerateForces {
            drag: [drag0.integral()?, drag1.integral()?],
            shear_torque: [tau0.integral()?, tau1.integral()?],
        })
    }
}

impl DegenerateFirstOrder {
    /// The first order by the one recursion ([`crate::perturb::recursion`]) on
    /// [`crate::contact::DegenerateContact`] with the Winkler response.
    pub fn derive(n: i64) -> Result<Self, DegenerateError> {
        let contact = crate::contact::DegenerateContact::new(n).map_err(|e| match e {
            crate::contact::ContactError::OutOfRange(d) => DegenerateError::OutOfRange(d),
        })?;
        let n = contact.n();
        let s = crate::perturb::recursion::derive(&contact, &crate::response::Winkler, 1, |_| {})?;
        let p0 = s.pressure[0].clone();
        let dp1 = s.pressure_slope[1].clone();
        let canonical = |v: &[(Rational, Rational)]| -> Vec<PiCsc> {
            v.iter().map(|(a, q)| PiCsc::new(q.clone(), a)).collect()
        };
        // L₁ = −∫x p₁′ as it arises (a = 3/2n for n ≥ 2): the input of the closed forms in n.
        let lift1_raw: Vec<(Rational, Rational)> = dp1
            .times_x()?
            .integral_raw()?
            .into_iter()
            .map(|(a, q)| (a, -q))
            .collect();
        let torque0_raw = s.torque[0].clone();
        let forces = DegenerateForces::derive(&p0, &s.pressure_slope[0], &dp1)?;
        Ok(DegenerateFirstOrder {
            forces,
            n,
            contact,
            flux_constant: [s.flux_constant[0].clone(), s.flux_constant[1].clone()],
            lift: [canonical(&s.lift[0]), canonical(&s.lift[1])],
            torque: [canonical(&s.torque[0]), canonical(&s.torque[1])],
            lift1_raw,
            torque0_raw,
            pressure: p0,
            pressure_slope_1: dp1,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_values_section_4() {
        let d2 = DegenerateFirstOrder::derive(2).unwrap();
        assert_eq!(d2.flux_constant[0], Rational::ratio(48, 7));
        // L = 351π/(784√2) η = 351√2π/1568 η.
        assert_eq!(
            d2.lift[1],
            vec![PiCsc::new(
                Rational::ratio(351, 1568),
                &Rational::ratio(1, 4)
            )]
        );
        assert_eq!(d2.lift[1][0].to_text(), "351√2·π/1568");
        // Γ = 3π/(14√2) = 3√2π/28.
        assert_eq!(
            d2.torque[0],
            vec![PiCsc::new(Rational::ratio(3, 28), &Rational::ratio(1, 4))]
        );
        let d3 = DegenerateFirstOrder::derive(3).unwrap();
        assert_eq!(d3.lift[1][0].to_text(), "273π/968");
        assert_eq!(d3.torque[0][0].to_text(), "π/11");
        assert!(d3.lift[0].is_empty() && d3.torque[1].is_empty() && d3.flux_constant[1].is_zero());
    }
}

/// Formulas in $n$, recovered exactly from the per-$n$ results.
///
/// Every first-order coefficient is a rational function of $n$: $\alpha = 6/(4n-1)$, the
/// factors $2nm$ of $d/dx$, and the Beta ratios $\prod_i (i - a)/(m-1)!$ with $a = 3/2n$ are
/// all rational in $n$, with numerator and denominator degrees below 12 for the terms that
/// occur ($m \le 6$). [`RationalFunction::reconstruct`] finds the lowest-degree function
/// through the exact values at `SAMPLES` consecutive $n \ge 2$ and checks it against every one of them;
/// with 60 samples and degrees below 12 the agreement proves the identity.
#[derive(Clone, Debug)]
pub struct DegenerateGeneral {
    /// $C_0(n)$.
    pub load0: RationalFunction,
    /// $c(n)$ in $p_0 = c(n)\,x\,t^2$.
    pub pressure0: RationalFunction,
    /// $R(n)$ in $L_1 = R(n)\,\pi\csc\frac{3\pi}{2n}$.
    pub lift1: RationalFunction,
    /// $G(n)$ in $\Gamma_0 = G(n)\,\pi\csc\frac{3\pi}{2n}$.
    pub torque0: RationalFunction,
    pub samples: u32,
}

impl DegenerateGeneral {
    pub const SAMPLES: u32 = 60;

    pub fn derive() -> Result<Self, DegenerateError> {
        let mut c0 = Vec::new();
        let mut pc = Vec::new();
        let mut l1 = Vec::new();
        let mut g0 = Vec::new();
        // n = 1 is left out: there x·x wraps to (1 − t)/t and the same numbers arise through
        // csc(π/2) instead of csc(3π/2); the formulas are checked at n = 1 by evaluation.
        for n in 2..=Self::SAMPLES as i64 + 1 {
            let d = DegenerateFirstOrder::derive(n)?;
            let x = Rational::from(n);
            let arg = Rational::ratio(3, 2 * n);
            let single_at = |v: &[(Rational, Rational)], what: &'static str| match v {
                [(a, q)] if *a == arg => Ok(q.clone()),
                _ => Err(DegenerateError::Class(what)),
            };
            l1.push((
                x.clone(),
                single_at(&d.lift1_raw, "L₁ is not a multiple of π csc(3π/2n)")?,
            ));
            g0.push((
                x.clone(),
                single_at(&d.torque0_raw, "Γ₀ is not a multiple of π csc(3π/2n)")?,
            ));
            c0.push((x.clone(), d.flux_constant[0].clone()));
            let parts: Vec<(u32, &Poly)> = d.pressure.parts().collect();
            match parts.as_slice() {
                [(1, p)] if p.degree() == Some(2) && p.valuation() == Some(2) => {
                    pc.push((x, p.coeff(2)));
                }
                _ => return Err(DegenerateError::Class("p₀ is not c(n)·x·t²")),
            }
        }
        let fit = |v: &[(Rational, Rational)], what: &'static str| {
            RationalFunction::reconstruct(v, 24).ok_or(DegenerateError::Class(what))
        };
        Ok(DegenerateGeneral {
            load0: fit(&c0, "no rational function of n fits C₀")?,
            pressure0: fit(&pc, "no rational function of n fits p₀")?,
            lift1: fit(&l1, "no rational function of n fits L₁")?,
            torque0: fit(&g0, "no rational function of n fits Γ₀")?,
            samples: Self::SAMPLES,
        })
    }
}
