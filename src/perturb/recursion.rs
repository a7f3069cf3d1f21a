//! The one exact order-by-order recursion, generic over the contact and the response.
//!
//! Integrated once, the Reynolds equation is $h^3p' = C - 6h$ with $h = h_0 + \eta\,K[p]$. With
//! $t = 1/h_0$ and $h = g/t$, $g = 1 + \eta\,t\,K[p]$, it reads
//! $$ g^3\,p' = t^3C - 6t^2g , $$
//! whatever $h_0$ is. With $p = \sum_k\eta^kp_k$, $C = \sum_k\eta^kC_k$ and $G = g^3 = \sum_k\eta^kG_k$
//! ($G_0 = 1$), order $k$ is
//! $$ p_k' = C_kt^3 - 6t^2g_k - \sum_{j=1}^{k}G_j\,p_{k-j}',\qquad g_0 = 1,\; g_k = t\,K[p_{k-1}], $$
//! linear in the unknowns with a right side known from lower orders. $C_k$ is fixed by
//! solvability, $\int p_k'\,dx = 0$, and $p_k$ is the decaying antiderivative. The powers come
//! from J.C.P. Miller's recurrence for $g^3$, $kG_k = \sum_{j=1}^k(4j-k)\,g_jG_{k-j}$, so each order
//! costs $2k$ products of class functions rather than the $O(k^2)$ of re-expanding $h^3$; the
//! products are the class's dot products ([`ClassFunction::dot`], with the cylinder's cached
//! transforms).
//!
//! **Powers of π.** A response acts on the class as $K[f] = \pi^a A[f]$ with $A$ rational
//! ([`ClassResponse`]); then $g_k$, $G_k$, $p_k$ and $C_k$ all carry exactly $\pi^{ka}$ (each $g_j$
//! brings $\pi^{ja}$ and every product in $G_k$ has total weight $k$), and the recursion runs on
//! the rational parts with $A$ in place of $K$.
//!
//! **When $p_k$ leaves the class** (for $1 + x^{2n}$, $n \ge 2$, already at $k = 1$), the recursion
//! stops there, and the lift and torque of that last order come from $p_k'$ by parts:
//! $L_k = -\int x\,p_k'\,dx$, $\Gamma_k = -\frac12\int x^2p_k'\,dx$.
//!
//! **Loads** ([`Questions::loads`], for [`crate::forces`]): with $1/h = t/g$ and
//! $u = 1/g = \sum_k\eta^ku_k$, $u_0 = 1$, $u_k = -\sum_{j=1}^k g_ju_{k-j}$ (from $ug = 1$), the
//! inverse gap is $I_k = \int t\,u_k\,dx$; the form moment is $F_k = \int h_0'p_k\,dx$ (or
//! $-\int h_0p_k'$ when $p_k$ left the class); the asymmetry is
//! $A_k = \sum_{a+b=k-1}\int K[p_a]'p_b = -\int\sum_{a+b=k-1}K[p_a]\,p_b'$, zero by identity for
//! a symmetric response ([`ClassResponse::is_symmetric`]). They cost $k$ more products per
//! order, so only a caller that asks pays for them.
//!
//! The same recursion runs modulo word-size primes in [`super::modular_lift`] (for the cylinder's
//! scalars at high order): an independent implementation, kept as a check and a fast path.

use crate::contact::ExactContact;
use crate::exact::{ClassError, ClassFunction, Rational};
use crate::response::ClassResponse;

/// The exact expansion through some order, in the class of a contact, for one response.
#[derive(Clone, Debug)]
pub struct ClassSeries<F: ClassFunction> {
    /// $a$: order $k$ carries $\pi^{ka}$ (the response's [`ClassResponse::pi_power`]); every
    /// field below is the rational part, divided by it.
    pub pi_power: u32,
    /// $p_k$ for the orders whose antiderivative stayed in the class (all but possibly the last).
    pub pressure: Vec<F>,
    /// $p_k'$, every order.
    pub pressure_slope: Vec<F>,
    /// $g_k = t\,K[p_{k-1}]$ ($g_0 = 1$): the deformation over the rigid gap.
    pub gap_ratio: Vec<F>,
    /// $C_k$, the flux constant of $h^3p' = C - 6h$.
    pub flux_constant: Vec<Rational>,
    /// $L_k = \int p_k\,dx$.
    pub lift: Vec<F::Integral>,
    /// $\Gamma_k = \int x\,p_k\,dx$.
    pub torque: Vec<F::Integral>,
    /// The load moments, when asked for ([`Questions::loads`]).
    pub loads: Option<ClassLoads<F>>,
}

/// What a caller wants of the recursion beyond the pressure, the lift and the torque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Questions {
    /// The three moments behind the drag and the axial torque ([`crate::forces::LoadMoments`]).
    pub loads: bool,
}

/// The exact load moments of [`crate::forces::LoadMoments`], order by order, in the class's
/// integrals (divided by $\pi^{ka}$ like every field of [`ClassSeries`]).
#[derive(Clone, Debug)]
pub struct ClassLoads<F: ClassFunction> {
    /// $F_k = \int h_0'\,p_k\,dx$.
    pub form: Vec<F::Integral>,
    /// $I_k = [\eta^k]\int dx/h$.
    pub inverse_gap: Vec<F::Integral>,
    /// $A_k = [\eta^k]\;\eta\int K[p]'p\,dx$.
    pub asymmetry: Vec<F::Integral>,
}

/// Where the recursion failed: a class operation refused (which for a closed class is a bug), or
/// $p_k$ left the class before the last order asked for.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RecursionError {
    #[error("at order {order}, {stage}: {source}")]
    Class {
        order: usize,
        stage: &'static str,
        source: ClassError,
    },
    #[error("at order {order}, the pressure p_{order} leaves the exact class, so order {} cannot be derived exactly", order + 1)]
    LeftClass { order: usize },
}

impl<F: ClassFunction> ClassSeries<F> {
    /// The highest order computed.
    pub fn orders(&self) -> usize {
        self.pressure_slope.len() - 1
    }
}

/// Runs the recursion for `contact` and `response` through order `orders`, calling
/// `progress(k)` after each completed order.
pub fn derive<C, R>(
    contact: &C,
    response: &R,
    orders: usize,
    progress: impl FnMut(usize),
) -> Result<ClassSeries<C::Class>, RecursionError>
where
    C: ExactContact,
    R: ClassResponse + ?Sized,
{
    derive_with(contact, response, orders, Questions::default(), progress)
}

/// [`derive`], answering `questions` as well.
pub fn derive_with<C, R>(
    contact: &C,
    response: &R,
    orders: usize,
    questions: Questions,
    mut progress: impl FnMut(usize),
) -> Result<ClassSeries<C::Class>, RecursionError>
where
    C: ExactContact,
    R: ClassResponse + ?Sized,
{
    let class = |order: usize, stage: &'static str| {
        move |source: ClassError| RecursionError::Class {
            order,
            stage,
            source,
        }
    };
    let t = |c: i64, m: usize| contact.t_power(Rational::from(c), m);
    // ∫ t³ dx: the solvability weight of C_k.
    let t3 = t(1, 3);
    let t3_weight = t3.integral().map_err(class(0, "∫t³"))?;
    let mut g: Vec<(C::Class, <C::Class as ClassFunction>::Spectra)> =
        vec![(t(1, 0), Default::default())];
    let mut cube: Vec<(C::Class, <C::Class as ClassFunction>::Spectra)> =
        vec![(t(1, 0), Default::default())];
    let mut dp: Vec<(C::Class, <C::Class as ClassFunction>::Spectra)> =
        Vec::with_capacity(orders + 1);
    let mut series = ClassSeries {
        pi_power: response.pi_power(),
        pressure: Vec::<C::Class>::with_capacity(orders + 1),
        pressure_slope: Vec::new(),
        gap_ratio: Vec::new(),
        flux_constant: Vec::with_capacity(orders + 1),
        lift: Vec::with_capacity(orders + 1),
        torque: Vec::with_capacity(orders + 1),
        loads: None,
    };
    let mut loads = questions.loads.then(|| ClassLoads::<C::Class> {
        form: Vec::with_capacity(orders + 1),
        inverse_gap: Vec::with_capacity(orders + 1),
        asymmetry: Vec::with_capacity(orders + 1),
    });
    // u_k of 1/g, and K[p_j] (for the asymmetry of a response that is not symmetric).
    let mut inverse: Vec<(C::Class, <C::Class as ClassFunction>::Spectra)> =
        vec![(t(1, 0), Default::default())];
    let mut acted: Vec<C::Class> = Vec::new();
    let zero_integral = C::Class::scale_integral(&t3_weight, &Rational::zero());
    for k in 0..=orders {
        let convolution = if k == 0 {
            t(0, 0)
        } else {
            let p_prev = series
                .pressure
                .get(k - 1)
                .ok_or(RecursionError::LeftClass { order: k - 1 })?;
            let h_k = response
                .act(p_prev)
                .map_err(class(k, "the response K[p]"))?;
            if loads.is_some() && !response.is_symmetric() {
                acted.push(h_k.clone());
            }
            g.push((h_k.times_t_power(1), Default::default()));
            let (cube_k, older) =
                miller_and_older_terms(&g, &cube, &dp, k).map_err(class(k, "convolution"))?;
            let last = cube_k.mul(&dp[0].0).map_err(class(k, "G_k p₀′"))?;
            let convolution = match older {
                Some(o) => o.add(&last),
                None => last,
            };
            cube.push((cube_k, Default::default()));
            convolution
        };
        // Everything in p_k′ but the unknown C_k t³.
        let known = g[k]
            .0
            .times_t_power(2)
            .scale(&Rational::from(-6))
            .sub(&convolution);
        let known_integral = known.integral().map_err(class(k, "solvability"))?;
        let c_k = -C::Class::integral_ratio(&known_integral, &t3_weight)
            .map_err(class(k, "solvability"))?;
        let dp_k = known.add(&t3.scale(&c_k));
        match dp_k
            .decaying_antiderivative()
            .map_err(class(k, "antiderivative"))?
        {
            Some(p_k) => {
                series.lift.push(p_k.integral().map_err(class(k, "lift"))?);
                let xp = p_k.times_x().map_err(class(k, "torque"))?;
                series
                    .torque
                    .push(xp.integral().map_err(class(k, "torque"))?);
                series.pressure.push(p_k);
            }
            None => {
                // L_k = −∫x p_k′, Γ_k = −½∫x² p_k′ (by parts; p_k decays).
                let x_dp = dp_k.times_x().map_err(class(k, "lift by parts"))?;
                let lift = x_dp.integral().map_err(class(k, "lift by parts"))?;
                series
                    .lift
                    .push(C::Class::scale_integral(&lift, &Rational::from(-1)));
                let xx_dp = x_dp.times_x().map_err(class(k, "torque by parts"))?;
                let torque = xx_dp.integral().map_err(class(k, "torque by parts"))?;
                series
                    .torque
                    .push(C::Class::scale_integral(&torque, &Rational::ratio(-1, 2)));
            }
        }
        if let Some(loads) = loads.as_mut() {
            let form = match series.pressure.get(k) {
                Some(p_k) => contact.form_integral(p_k),
                None => contact.form_by_parts(&dp_k),
            };
            loads.form.push(form.map_err(class(k, "form moment"))?);
            if k > 0 {
                let terms: Vec<_> = (1..=k)
                    .map(|j| {
                        (
                            &g[j].0,
                            &g[j].1,
                            &inverse[k - j].0,
                            &inverse[k - j].1,
                            Rational::from(-1),
                        )
                    })
                    .collect();
                let u_k = C::Class::dot(&terms, k).map_err(class(k, "inverse gap"))?;
                inverse.push((u_k, Default::default()));
            }
            let i_k = inverse[k]
                .0
                .times_t_power(1)
                .integral()
                .map_err(class(k, "inverse gap"))?;
            loads.inverse_gap.push(i_k);
            let a_k = if k == 0 || response.is_symmetric() {
                zero_integral.clone()
            } else {
                // −∫ Σ_{a+b=k−1} K[p_a] p_b′.
                let mut sum: Option<C::Class> = None;
                for a in 0..k {
                    let term = acted[a]
                        .mul(&dp[k - 1 - a].0)
                        .map_err(class(k, "asymmetry"))?;
                    sum = Some(match sum {
                        Some(s) => s.add(&term),
                        None => term,
                    });
                }
                let sum = sum.expect("k ≥ 1 terms");
                C::Class::scale_integral(
                    &sum.integral().map_err(class(k, "asymmetry"))?,
                    &Rational::from(-1),
                )
            };
            loads.asymmetry.push(a_k);
        }
        series.flux_constant.push(c_k);
        dp.push((dp_k, Default::default()));
        progress(k);
    }
    series.loads = loads;
    series.pressure_slope = dp.into_iter().map(|(f, _)| f).collect();
    series.gap_ratio = g.into_iter().map(|(f, _)| f).collect();
    Ok(series)
}

type Terms<F> = [(F, <F as ClassFunction>::Spectra)];

/// $G_k$ and $\sum_{j=1}^{k-1}G_j\,p_{k-j}'$ (`None` when empty), the two convolutions of
/// order $k$; the second needs only $G_1, \dots, G_{k-1}$, and the caller adds $G_k\,p_0'$.
fn miller_and_older_terms<F: ClassFunction>(
    g: &Terms<F>,
    cube: &Terms<F>,
    dp: &Terms<F>,
    k: usize,
) -> Result<(F, Option<F>), ClassError> {
    let miller_weight = |j: usize| Rational::ratio(4 * j as i64 - k as i64, k as i64);
    let miller: Vec<_> = (1..=k)
        .map(|j| {
            (
                &g[j].0,
                &g[j].1,
                &cube[k - j].0,
                &cube[k - j].1,
                miller_weight(j),
            )
        })
        .collect();
    let older: Vec<_> = (1..k)
        .map(|j| {
            (
                &cube[j].0,
                &cube[j].1,
                &dp[k - j].0,
                &dp[k - j].1,
                Rational::one(),
            )
        })
        .collect();
    let cube_k = F::dot(&miller, k)?;
    let older = if older.is_empty() {
        None
    } else {
        Some(F::dot(&older, k)?)
    };
    Ok((cube_k, older))
}
