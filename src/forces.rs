//! The whole load on the body, beyond lift: the drag, the torque about the body's axis, and the
//! rate at which a body free to spin rotates.
//!
//! **Motion.** The body translates at $V$ parallel to the wall and spins at $\Omega$ about its
//! axis; $\omega = \Omega R/V$ is positive in the rolling sense ($\omega = 1$: the body's point
//! nearest the wall is at rest, rolling without slip). In the body's frame the wall moves at
//! $-V$ and the body's surface at $-\Omega R$, so the flux is
//! $q = \tfrac12(u_w + u_b)h - h^3p'/12 $ with $u_w + u_b = -(1+\omega)$ (speeds by $V$), and
//! the Reynolds equation is
//! $$ h^3p' = C - 6(1+\omega)\,h,\qquad h = h_b(x) + \eta\,K[p]. $$
//! (The paper, eqs. fscale–Ssystem, scales $p$ by $V - \omega R$ and says $\omega$ scales away;
//! the entrainment is $V + \omega R$.)
//!
//! **Rotation is a rescaling.** For every linear response that does not involve the body's
//! spin, $p(x;\eta,\omega) = (1+\omega)\,P(x;\zeta)$ with $\zeta = (1+\omega)\eta$ and $P$ the
//! solution at $\omega = 0$: every coefficient at $\omega$ is one at $\omega = 0$ times a power of
//! $1+\omega$ ([`lift_at`]).
//!
//! **Tractions.** With $x$ by $\ell = \sqrt{2Rh_0}$, $h$ by $h_0$ and $p$ by $\mu V\ell/h_0^2$, the
//! shear stress on the body is $\tau = (1-\omega)/h + hp'/2$ (units $\mu V/h_0$). The force on
//! the body along the wall, per unit length, is
//! $$ D = -\int (p\,h_b' + \tau)\,dx \quad\text{in units of } \mu V\sqrt{2R/h_0}, $$
//! the pressure on the tilted surface plus the shear; the torque about the axis, positive in
//! the rolling sense, is
//! $$ T = \int \tau\,dx \quad\text{in units of } \mu V R\sqrt{2R/h_0}, $$
//! since on a circle the pressure acts through the axis (its moment $x\,p$ cancels
//! $R\,p\,h_b'$ exactly).
//!
//! **Moments.** Both follow from three moments of the $\omega = 0$ solution ([`LoadMoments`]):
//! $F = \int h_b'P\,dx$, $I = \int dx/h$ and $A = \eta\int K[P]'P\,dx$ (zero for the Winkler
//! layer and every symmetric kernel: $\int (KP)'P = 0$ when $K$ is self-adjoint and commutes
//! with $d/dx$). Integrating $\tfrac12\int hp'$ by parts,
//! $$ T = (1-\omega)\,I(\zeta) - (1+\omega)\,\tfrac12\bigl(F(\zeta) + A(\zeta)\bigr),\qquad
//!    D = -(1+\omega)\,F(\zeta) - T . $$
//!
//! **Free rotation.** A body free to spin turns at the $\omega$ where $T = 0$: at fixed
//! $\zeta$ that is $\omega = (I - B)/(I + B)$, $B = \tfrac12(F + A)$, and with
//! $\eta = \zeta/(1+\omega(\zeta))$ Lagrange's inversion gives the coefficients in $\eta$,
//! $$ \omega^*_k = \frac1k\,[\zeta^{k-1}]\;\omega'(\zeta)\,\bigl(1+\omega(\zeta)\bigr)^k . $$

use crate::exact::modular::Prime;
use crate::exact::Rational;
use crate::value::Estimate;

/// $\omega = \Omega R/V$, the body's spin over its sliding, positive in the rolling sense.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rotation {
    omega: Rational,
}

/// Where a load could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ForcesError {
    #[error(transparent)]
    OutOfRange(#[from] crate::domain::DomainError),
    /// $I_0 + B_0 = 0$: the rigid torque does not depend on $\omega$, so no spin makes it vanish.
    #[error(
        "the rigid torque does not depend on the spin (I₀ + B₀ = 0), so no rate makes it vanish"
    )]
    NoFreeRotation,
    /// The three moment series differ in length.
    #[error(
        "the moment series have {form}, {inverse_gap} and {asymmetry} orders; they must agree"
    )]
    Ragged {
        form: usize,
        inverse_gap: usize,
        asymmetry: usize,
    },
}

impl Rotation {
    /// Refuses $\omega$ outside [`Rotation::OMEGA`].
    pub fn new(omega: Rational) -> Result<Rotation, ForcesError> {
        Self::OMEGA.check(omega.to_f64())?;
        Ok(Rotation { omega })
    }
    /// A body that does not spin, $\omega = 0$.
    pub fn none() -> Rotation {
        Rotation {
            omega: Rational::zero(),
        }
    }
    pub fn omega(&self) -> &Rational {
        &self.omega
    }
    pub fn to_f64(&self) -> f64 {
        self.omega.to_f64()
    }
    /// $1 + \omega$: the entrainment over the sliding speed.
    pub fn entrainment(&self) -> Rational {
        &Rational::one() + &self.omega
    }
    /// $1 - \omega$: the Couette shear over the sliding speed.
    pub fn slip(&self) -> Rational {
        &Rational::one() - &self.omega
    }
}

/// What the load formulas need of a coefficient: a vector space over the rationals.
pub trait Coefficient: Clone {
    fn zero() -> Self;
    fn add(&self, other: &Self) -> Self;
    fn scale(&self, c: &Rational) -> Self;
    fn sub(&self, other: &Self) -> Self {
        self.add(&other.scale(&Rational::from(-1)))
    }
}

impl Coefficient for Rational {
    fn zero() -> Self {
        Rational::zero()
    }
    fn add(&self, other: &Self) -> Self {
        self + other
    }
    fn scale(&self, c: &Rational) -> Self {
        self * c
    }
    fn sub(&self, other: &Self) -> Self {
        self - other
    }
}

impl Coefficient for f64 {
    fn zero() -> Self {
        0.0
    }
    fn add(&self, other: &Self) -> Self {
        self + other
    }
    fn scale(&self, c: &Rational) -> Self {
        self * c.to_f64()
    }
}

impl Coefficient for Estimate {
    fn zero() -> Self {
        Estimate::bound(0.0, 0.0, "exact zero")
    }
    fn add(&self, other: &Self) -> Self {
        self.plus(other)
    }
    fn scale(&self, c: &Rational) -> Self {
        self.scaled(c.to_f64())
    }
}

/// The three moments of the non-spinning solution $P$, order by order in $\eta$, from which the
/// drag and the torque follow at every spin (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadMoments<T> {
    /// $F_k = [\eta^k]\int h_b'\,P\,dx$ (the cylinder's $2\Gamma_k$).
    pub form: Vec<T>,
    /// $I_k = [\eta^k]\int dx/h$.
    pub inverse_gap: Vec<T>,
    /// $A_k = [\eta^k]\;\eta\int K[P]'\,P\,dx$.
    pub asymmetry: Vec<T>,
}

/// $L_k(\omega) = (1+\omega)^{k+1}L_k$: any series of $\int w\,p\,dx$ at spin $\omega$ from its
/// coefficients at $\omega = 0$.
pub fn lift_at<T: Coefficient>(lift: &[T], rotation: &Rotation) -> Vec<T> {
    let e = rotation.entrainment();
    lift.iter()
        .enumerate()
        .map(|(k, l)| l.scale(&e.pow(k as u32 + 1)))
        .collect()
}

impl<T: Coefficient> LoadMoments<T> {
    /// Checks that the three series have the same length.
    pub fn new(form: Vec<T>, inverse_gap: Vec<T>, asymmetry: Vec<T>) -> Result<Self, ForcesError> {
        if form.len() != inverse_gap.len() || form.len() != asymmetry.len() {
            return Err(ForcesError::Ragged {
                form: form.len(),
                inverse_gap: inverse_gap.len(),
                asymmetry: asymmetry.len(),
            });
        }
        Ok(LoadMoments {
            form,
            inverse_gap,
            asymmetry,
        })
    }

    /// The highest order held.
    pub fn orders(&self) -> usize {
        self.form.len().saturating_sub(1)
    }

    /// $B_k = \tfrac12(F_k + A_k)$: the pressure-gradient part of $-\int \tfrac12 hp'$.
    fn couple(&self, k: usize) -> T {
        self.form[k]
            .add(&self.asymmetry[k])
            .scale(&Rational::ratio(1, 2))
    }

    // T_k(ω) = (1+ω)^k [(1−ω) I_k − (1+ω) B_k].
    /// $T_k(\omega)$, the torque about the axis (rolling sense positive), per order.
    pub fn axial_torque(&self, rotation: &Rotation) -> Vec<T> {
        let (e, s) = (rotation.entrainment(), rotation.slip());
        (0..self.form.len())
            .map(|k| {
                let shear = self.inverse_gap[k].scale(&s).sub(&self.couple(k).scale(&e));
                shear.scale(&e.pow(k as u32))
            })
            .collect()
    }

    // D_k(ω) = −(1+ω)^{k+1} F_k − T_k(ω).
    /// $D_k(\omega)$, the force along the wall (positive in the sliding direction), per order.
    pub fn drag(&self, rotation: &Rotation) -> Vec<T> {
        let e = rotation.entrainment();
        self.axial_torque(rotation)
            .into_iter()
            .enumerate()
            .map(|(k, t)| {
                let form = self.form[k].scale(&e.pow(k as u32 + 1));
                form.add(&t).scale(&Rational::from(-1))
            })
            .collect()
    }
}

/// The arithmetic of the free-rotation balance: a field, whose constants come from a value
/// (a residue's constants depend on its prime).
trait Field: Clone {
    fn zero_like(&self) -> Self;
    fn one_like(&self) -> Self;
    fn add(&self, other: &Self) -> Self;
    fn sub(&self, other: &Self) -> Self;
    fn mul(&self, other: &Self) -> Self;
    fn div(&self, other: &Self) -> Self;
    fn is_zero(&self) -> bool;
}

/// The exact and the floating field share one implementation: their operators.
macro_rules! field_by_operators {
    ($t:ty, $zero:expr, $one:expr) => {
        impl Field for $t {
            fn zero_like(&self) -> Self {
                $zero
            }
            fn one_like(&self) -> Self {
                $one
            }
            fn add(&self, other: &Self) -> Self {
                self + other
            }
            fn sub(&self, other: &Self) -> Self {
                self - other
            }
            fn mul(&self, other: &Self) -> Self {
                self * other
            }
            fn div(&self, other: &Self) -> Self {
                self / other
            }
            fn is_zero(&self) -> bool {
                *self == $zero
            }
        }
    };
}

field_by_operators!(Rational, Rational::zero(), Rational::one());
field_by_operators!(f64, 0.0, 1.0);

/// A residue modulo one of the word-size primes, in Montgomery form.
#[derive(Clone, Copy)]
struct Residue {
    v: u64,
    q: Prime,
}

impl Field for Residue {
    fn zero_like(&self) -> Self {
        Residue { v: 0, q: self.q }
    }
    fn one_like(&self) -> Self {
        Residue {
            v: self.q.enter(1),
            q: self.q,
        }
    }
    fn add(&self, other: &Self) -> Self {
        Residue {
            v: self.q.add(self.v, other.v),
            q: self.q,
        }
    }
    fn sub(&self, other: &Self) -> Self {
        Residue {
            v: self.q.sub(self.v, other.v),
            q: self.q,
        }
    }
    fn mul(&self, other: &Self) -> Self {
        Residue {
            v: self.q.mul(self.v, other.v),
            q: self.q,
        }
    }
    fn div(&self, other: &Self) -> Self {
        Residue {
            v: self.q.mul(self.v, self.q.inverse(other.v)),
            q: self.q,
        }
    }
    fn is_zero(&self) -> bool {
        self.v == 0
    }
}

/// $\omega^*_k$ from $I_k$ and $B_k = \tfrac12(F_k + A_k)$: the spin at which the torque
/// vanishes, order by order.
///
/// With $s = 1 + \omega(\eta)$ and $1 - \omega = 2 - s$, the balance $T = 0$ reads
/// $\sum_j \eta^j\bigl[I_j\,s^j(2 - s) - B_j\,s^{j+1}\bigr] = 0$. At order $\eta^k$ the unknown
/// $s_k$ enters only through $j = 0$, as $-(I_0 + B_0)\,s_k$; every $j \ge 1$ term needs
/// $[s^m]_d$ with $d \le k - 1$. So each order is one division, and the powers' coefficients
/// are each computed once: $O(K^3/6)$ products in all. (Lagrange's formula in the
/// module docs gives the same coefficients; the tests check one against the other.)
fn balance<T: Field>(i: &[T], b: &[T]) -> Result<Vec<T>, ForcesError> {
    let n = i.len() - 1;
    let stiffness = i[0].add(&b[0]);
    if stiffness.is_zero() {
        return Err(ForcesError::NoFreeRotation);
    }
    // Order 0: I₀(2 − s₀) = B₀ s₀.
    let s0 = i[0].add(&i[0]).div(&stiffness);
    // powers[m][d] = [s^m]_d, filled by levels m + d: an entry needs [s^{m−1}]_{d′ ≤ d} (lower
    // levels) and s_{≤ d}. Order k uses levels k and k + 1, which need s_{≤ k−1} only, and
    // adds one entry to every row.
    let mut powers: Vec<Vec<T>> = vec![Vec::new(), vec![s0.clone()], vec![s0.mul(&s0)]];
    for k in 1..=n {
        // Level k + 1: [s^m]_{k+1−m} for m = 2..=k+1 (row m holds k + 1 − m entries so far).
        powers.push(Vec::new());
        for m in 2..=k + 1 {
            let d = k + 1 - m;
            if powers[m].len() > d {
                continue;
            }
            let c = (0..=d).fold(s0.zero_like(), |c, e| {
                c.add(&powers[m - 1][d - e].mul(&powers[1][e]))
            });
            powers[m].push(c);
        }
        let mut sum = s0.zero_like();
        for j in 1..=k {
            let d = k - j;
            let (sj, sj1) = (&powers[j][d], &powers[j + 1][d]);
            let term = i[j].mul(&sj.add(sj).sub(sj1)).sub(&b[j].mul(sj1));
            sum = sum.add(&term);
        }
        powers[1].push(sum.div(&stiffness));
    }
    let mut rates = std::mem::take(&mut powers[1]);
    rates[0] = rates[0].sub(&rates[0].one_like());
    Ok(rates)
}

impl<T: Coefficient> LoadMoments<T> {
    /// $B_k = \tfrac12(F_k + A_k)$, every order.
    fn couples(&self) -> Vec<T> {
        (0..self.form.len()).map(|k| self.couple(k)).collect()
    }
}

/// $\omega^*_k$ by the same balance run modulo word-size primes and rebuilt by Chinese
/// remaindering and rational reconstruction, as the multimodular lift engine rebuilds its
/// scalars (and with its certificate: each value is accepted only when
/// [`crate::perturb::modular_lift::CHECK_PRIMES`] further primes, not used to find it, agree).
/// The rationals of the direct route grow like the moments (thousands of digits at order 100),
/// and its $O(K^3)$ products on them took minutes at $K = 150$; modulo a prime each is one word.
fn rotation_rate_multimodular(
    i: &[Rational],
    b: &[Rational],
) -> Result<Vec<Rational>, ForcesError> {
    use crate::exact::modular::{lazy_primes, LAZY_PRIME_BITS};
    use crate::perturb::modular_lift::{reconstruct_pending, Garner, CHECK_PRIMES};
    let n = i.len() - 1;
    // The direct route decides the one case the residues cannot: I₀ + B₀ = 0.
    if (&i[0] + &b[0]).is_zero() {
        return Err(ForcesError::NoFreeRotation);
    }
    let reduce = |q: &Prime, x: &Rational| -> Option<Residue> {
        let (a, d) = (q.residue_normal(x.numer()), q.residue_normal(x.denom()));
        (d != 0).then(|| Residue {
            v: q.mul(q.enter(a), q.inverse(q.enter(d))),
            q: *q,
        })
    };
    // The residues of ω*_0..=K modulo q, or None when q divides a denominator or I₀ + B₀.
    let modulo = |q: &Prime| -> Option<Vec<u64>> {
        let ri: Option<Vec<Residue>> = i.iter().map(|x| reduce(q, x)).collect();
        let rb: Option<Vec<Residue>> = b.iter().map(|x| reduce(q, x)).collect();
        let rates = balance(&ri?, &rb?).ok()?;
        Some(rates.iter().map(|r| r.v).collect())
    };
    // The spin's coefficients are about the size of the moments they come from (measured:
    // ω*_150 has 27 059 digits against Γ₁₅₀'s 27 816); the reconstruction asks for more
    // primes if they are not.
    let input_bits = i
        .iter()
        .chain(b)
        .map(|x| x.numer().bits() + x.denom().bits())
        .max()
        .unwrap_or(1);
    let mut wanted = (input_bits as f64 * 1.1 / (LAZY_PRIME_BITS as f64 - 0.5)).ceil() as usize
        + 2 * CHECK_PRIMES;
    let (mut tried, mut primes, mut residues) = (0, Vec::new(), Vec::new());
    let mut garner = Garner::default();
    let mut accepted: Vec<Option<Rational>> = vec![None; n + 1];
    loop {
        let fresh: Vec<Prime> = lazy_primes(tried + wanted)
            .into_iter()
            .skip(tried)
            .collect();
        tried += fresh.len();
        let found = crate::parallel::map(&fresh, |q| (*q, modulo(q)));
        for (q, r) in found {
            if let Some(r) = r {
                primes.push(q);
                residues.push(vec![r]);
            }
        }
        garner.extend(&primes);
        if primes.len() > CHECK_PRIMES
            && reconstruct_pending(&garner, &residues, 1, &mut accepted) == 0
        {
            return Ok(accepted
                .into_iter()
                .map(|x| x.expect("every value was accepted"))
                .collect());
        }
        wanted = (primes.len() / 2).max(CHECK_PRIMES + 8);
    }
}

impl LoadMoments<Rational> {
    /// $\omega^*_k$, $k = 0..=K$, the torque-free spin order by order in $\eta$, exact. For a
    /// response with $K = \pi^a A$ (the exact engine's convention: order $k$ divided by
    /// $\pi^{ka}$), the true coefficient is $\pi^{ka}\,\omega^*_k$: the π powers ride along
    /// with $\eta$, and the moments' common factor cancels in $(I - B)/(I + B)$. Computed
    /// modulo primes ([`rotation_rate_multimodular`]); [`LoadMoments::rotation_rate_direct`]
    /// is the same balance on the rationals themselves.
    pub fn rotation_rate(&self) -> Result<Vec<Rational>, ForcesError> {
        rotation_rate_multimodular(&self.inverse_gap, &self.couples())
    }
    /// The balance on the rationals themselves: slow at high order, kept as a second route.
    pub fn rotation_rate_direct(&self) -> Result<Vec<Rational>, ForcesError> {
        balance(&self.inverse_gap, &self.couples())
    }
}

impl LoadMoments<f64> {
    /// $\omega^*_k$ in floating point (moments from quadrature or the grid engine).
    pub fn rotation_rate(&self) -> Result<Vec<f64>, ForcesError> {
        balance(&self.inverse_gap, &self.couples())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::ratio(n, d)
    }

    /// The rigid cylinder over π: F₀ = 2, I₀ = 1, A₀ = 0.
    fn rigid() -> LoadMoments<Rational> {
        LoadMoments::new(vec![q(2, 1)], vec![q(1, 1)], vec![q(0, 1)]).unwrap()
    }

    #[test]
    fn the_rigid_cylinder_drags_two_pi_and_resists_spin() {
        for w in [q(0, 1), q(1, 2), q(1, 1), q(-3, 1)] {
            let r = Rotation::new(w.clone()).unwrap();
            // D₀ = −2π whatever the spin; T₀ = −2πω.
            assert_eq!(rigid().drag(&r), vec![q(-2, 1)]);
            assert_eq!(rigid().axial_torque(&r), vec![&q(-2, 1) * &w]);
        }
    }

    #[test]
    fn spin_outside_its_domain_is_refused() {
        assert!(Rotation::new(q(11, 1)).is_err());
        assert!(Rotation::new(q(-21, 2)).is_err());
        assert!(Rotation::new(q(10, 1)).is_ok());
    }

    #[test]
    fn free_rotation_inverts_the_torque_balance() {
        // Arbitrary moments; ω*(η) must make T(η, ω*(η)) vanish order by order. Check by
        // substituting into T = (1−ω) I(ζ) − (1+ω) B(ζ), ζ = (1+ω)η, in floating point.
        let m = LoadMoments::new(
            vec![2.0, 0.3, -0.7, 0.25, 0.1, -0.05],
            vec![1.0, -0.2, 0.4, 0.15, -0.3, 0.2],
            vec![0.0, 0.1, 0.05, -0.02, 0.0, 0.01],
        )
        .unwrap();
        let w = m.rotation_rate().unwrap();
        let eta: f64 = 1e-2;
        let omega: f64 = w
            .iter()
            .enumerate()
            .map(|(k, c)| c * eta.powi(k as i32))
            .sum();
        let zeta = (1.0 + omega) * eta;
        let at = |s: &[f64]| -> f64 {
            s.iter()
                .enumerate()
                .map(|(k, c)| c * zeta.powi(k as i32))
                .sum()
        };
        let b = 0.5 * (at(&m.form) + at(&m.asymmetry));
        let torque = (1.0 - omega) * at(&m.inverse_gap) - (1.0 + omega) * b;
        // Truncation at order 5 leaves O(η⁶) = 1e-12.
        assert!(torque.abs() < 1e-11, "T = {torque:e}");
        // The same with exact rationals gives the same coefficients.
        let exact = LoadMoments::new(
            m.form
                .iter()
                .map(|&x| Rational::from_f64_exact(x))
                .collect(),
            m.inverse_gap
                .iter()
                .map(|&x| Rational::from_f64_exact(x))
                .collect(),
            m.asymmetry
                .iter()
                .map(|&x| Rational::from_f64_exact(x))
                .collect(),
        )
        .unwrap();
        for (a, b) in exact.rotation_rate().unwrap().iter().zip(&w) {
            assert!((a.to_f64() - b).abs() <= 1e-13 * (1.0 + b.abs()));
        }
    }

    /// Lagrange's inversion, $\omega^*_k = \frac1k[\zeta^{k-1}]\,\omega'(\zeta)(1+\omega(\zeta))^k$ with
    /// $\omega(\zeta) = (I - B)/(I + B)$, computed with full powers: a second route.
    fn lagrange(m: &LoadMoments<Rational>) -> Vec<Rational> {
        let n = m.orders();
        let mul = |a: &[Rational], b: &[Rational]| -> Vec<Rational> {
            (0..=n)
                .map(|k| (0..=k).fold(Rational::zero(), |acc, j| &acc + &(&a[j] * &b[k - j])))
                .collect()
        };
        let b: Vec<Rational> = (0..=n).map(|k| m.couple(k)).collect();
        let minus: Vec<Rational> = (0..=n).map(|k| &m.inverse_gap[k] - &b[k]).collect();
        let plus: Vec<Rational> = (0..=n).map(|k| &m.inverse_gap[k] + &b[k]).collect();
        let mut w: Vec<Rational> = Vec::new();
        for k in 0..=n {
            let known = (0..k).fold(minus[k].clone(), |acc, j| &acc - &(&w[j] * &plus[k - j]));
            w.push(&known / &plus[0]);
        }
        let mut slope: Vec<Rational> = (1..=n).map(|j| &w[j] * &Rational::from(j as i64)).collect();
        slope.push(Rational::zero());
        let mut phi = w.clone();
        phi[0] = &phi[0] + &Rational::one();
        let mut power = vec![Rational::zero(); n + 1];
        power[0] = Rational::one();
        let mut rates = vec![w[0].clone()];
        for k in 1..=n {
            power = mul(&power, &phi);
            rates.push(&mul(&slope, &power)[k - 1] / &Rational::from(k as i64));
        }
        rates
    }

    #[test]
    fn the_order_by_order_balance_agrees_with_lagrange_inversion() {
        let m = LoadMoments::new(
            vec![
                q(2, 1),
                q(0, 1),
                q(-7, 3),
                q(0, 1),
                q(5, 11),
                q(0, 1),
                q(-1, 7),
            ],
            vec![
                q(1, 1),
                q(0, 1),
                q(4, 5),
                q(0, 1),
                q(-3, 2),
                q(0, 1),
                q(2, 9),
            ],
            vec![q(0, 1); 7],
        )
        .unwrap();
        let ours = m.rotation_rate().unwrap();
        assert_eq!(ours, lagrange(&m));
        assert_eq!(ours, m.rotation_rate_direct().unwrap());
        // Even moments give an even spin, and ω*₂ = (I₂ − F₂/2)/(I₀ + F₀/2).
        assert!(ours.iter().skip(1).step_by(2).all(|w| w.is_zero()));
        assert_eq!(ours[2], &(&q(4, 5) - &q(-7, 6)) / &q(2, 1));
    }

    #[test]
    fn a_spin_independent_torque_has_no_free_rotation() {
        let m = LoadMoments::new(vec![q(2, 1)], vec![q(-1, 1)], vec![q(0, 1)]).unwrap();
        assert_eq!(m.rotation_rate(), Err(ForcesError::NoFreeRotation));
    }

    #[test]
    fn ragged_moments_are_refused() {
        assert!(LoadMoments::new(vec![q(1, 1)], vec![], vec![q(0, 1)]).is_err());
    }

    #[test]
    fn lift_scales_with_the_entrainment() {
        let r = Rotation::new(q(1, 1)).unwrap();
        assert_eq!(lift_at(&[q(0, 1), q(3, 8)], &r), vec![q(0, 1), q(3, 2)]);
    }
}
