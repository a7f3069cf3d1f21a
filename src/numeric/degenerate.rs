//! Higher orders of the degenerate-contact expansion ($h_0 = 1 + x^{2n}$), numerically.
//!
//! Beyond first order the pressure terms leave the exact class (their antiderivatives are
//! hypergeometric), so $L_2$, $L_3$ and $C_2$ come from the grid engine
//! ([`super::grid_series`]) on the thin compressible layer ($K[p] = p$) with
//! $h_0 = 1 + x^{2n}$: spectrally accurate in $\theta = \arctan x$. The error is an estimate,
//! the change between $N$ and $2N$ nodes (the finer value is reported) plus a rounding floor.

use super::grid_series::{series_on, GridKernel, SpectralGrid};
use crate::contact::DegenerateContact;
use crate::value::Estimate;

/// $L_2$, $L_3$ and $C_2$ for $h_0 = 1 + x^{2n}$ (not the journal's
/// [`crate::perturb::journal::HigherOrders`]).
#[derive(Clone, Debug)]
pub struct DegenerateHigherOrders {
    pub lift2: Estimate,
    pub lift3: Estimate,
    pub load2: Estimate,
}

/// $(L_2, L_3, C_2)$ on one grid of `nodes` nodes.
fn orders(contact: DegenerateContact, nodes: usize) -> [f64; 3] {
    let s = series_on(&SpectralGrid::new(nodes), &contact, &GridKernel::Winkler, 3);
    [s.lift[2], s.lift[3], s.load[2]]
}

/// The most nodes [`higher_orders_adaptive`] doubles to. Measured, every accepted $n \le 200$
/// reaches the $10^{-10}$ target by $N = 8192$ (the knee of $h_0$ at $|x| = 1$ sharpens with $n$:
/// $n = 200$ needs $8192$, $n \le 12$ at most $1024$); the cap only bounds the work.
pub const MAX_NODES: usize = 1 << 16;

fn estimate(coarse: [f64; 3], fine: [f64; 3], nodes: usize) -> DegenerateHigherOrders {
    let method = format!(
        "Fourier spectral in θ = arctan x, N = {} (error: change from N = {nodes})",
        2 * nodes
    );
    // Rounding floor: the sums run over O(N) terms of size O(|value| + 1).
    let floor = |v: f64| 1e-13 * (1.0 + v.abs());
    let est = |i: usize| {
        Estimate::estimate(
            fine[i],
            (coarse[i] - fine[i]).abs() + floor(fine[i]),
            method.clone(),
        )
    };
    DegenerateHigherOrders {
        lift2: est(0),
        lift3: est(1),
        load2: est(2),
    }
}

/// $L_2$, $L_3$, $C_2$ with nodes doubled from 64 until the estimated error of $L_3$ falls below
/// $10^{-10}|L_3|$ (or [`MAX_NODES`] are reached; the error then says what was achieved).
pub fn higher_orders_adaptive(contact: DegenerateContact) -> DegenerateHigherOrders {
    let mut nodes = 64;
    let mut coarse = orders(contact, nodes);
    loop {
        let fine = orders(contact, 2 * nodes);
        let h = estimate(coarse, fine, nodes);
        if h.lift3.error() <= 1e-10 * h.lift3.value().abs() || 2 * nodes >= MAX_NODES {
            return h;
        }
        coarse = fine;
        nodes *= 2;
    }
}

/// $L_2$, $L_3$, $C_2$ with estimated errors from $N = $ `nodes` (a power of 2) against $2N$.
pub fn higher_orders(contact: DegenerateContact, nodes: usize) -> DegenerateHigherOrders {
    estimate(orders(contact, nodes), orders(contact, 2 * nodes), nodes)
}
