//! `asym solve`: the full nonlinear solution at one softness, with its refinement study.

use crate::export::{Cell, Column, Record, Report, Table};
use crate::numeric::nonlinear::{Refined, RefinedParams, RefinedSolution};
use crate::numeric::RigidGap;

// Seam with the solver: its refined values are estimates (refinement ladders, not proofs).
fn estimate(r: &Refined) -> Cell {
    Cell::Estimate(crate::value::Estimate::estimate(
        r.value(),
        r.error(),
        "full solver on a ladder of grids (error: refinement estimate from the last grids)",
    ))
}

/// The model equations of the thin layer with rigid gap $1 + x^{2n}$.
pub(crate) fn model(gap: RigidGap) -> Vec<(String, String)> {
    use crate::scene::model::{rigid_gap, winkler};
    winkler(rigid_gap(crate::notation::Expr::int(i64::from(
        gap.exponent(),
    ))))
}

/// The method, shared by `solve` and `sweep`.
pub(crate) fn method(params: &RefinedParams) -> Vec<String> {
    vec![
        "Fourier collocation in $\\theta$ with $x = b + a\\tan\\theta$ (the whole line, both ends \
         at $\\theta = \\pm\\pi/2$; $a = \\max(1, 0.8\\,\\eta^{1/5})$, $b = -0.6\\,\\eta^{1/5}$ for \
         $\\eta > 0.3$, else $a = 1$, $b = 0$; for $1 + x^{2n}$ the spread $\\eta^{1/(6n-1)}$ \
         replaces $\\eta^{1/5}$, for $\\eta > 1$), unknowns the deviation from the rigid solution \
         $p_0 = 2x/(1+x^2)^2$, $C_0 = 8$ (for $1 + x^{2n}$: $p_0 = \\alpha x/h_0^2$, \
         $C_0 = 24n/(4n-1)$), so that no term cancels at small $\\eta$; Newton's method with a \
         dense LU factorisation (faer)."
            .into(),
        "The lift is $L = -\\int (x-b)\\,(p - p_0)'\\,dx$, a quadrature of a term that is \
         $O(\\eta)$ by construction: full relative accuracy down to $\\eta \\to 0$."
            .into(),
        "Continuation from the rigid solution where Newton alone would not converge (a tangent \
         predictor from implicit differentiation; steps linear in $\\eta$ up to 1, geometric \
         beyond), with checks that reject spurious discrete branches: the residual must contract \
         at every step and the gap must stay positive at every node."
            .into(),
        format!(
            "Refinement study: grids $N = {}, {}, {}, \\dots$ (each started from the previous \
             one); with differences $d_k$ between successive grids the error of the finest is \
             estimated as $d_k^2/d_{{k-1}}$ (exponential convergence), never below the finest \
             grid's spectral tail nor the rounding floor $\\varepsilon(N|L| + \\sqrt N M)$ \
             ($M$: the summed magnitude of the lift quadrature's terms; an \
             estimate, not a bound). Grids are added until the lift's estimated relative error is \
             below {:e} (at most {} nodes).",
            params.coarsest_nodes,
            2 * params.coarsest_nodes - 1,
            4 * params.coarsest_nodes - 3,
            params.relative_tolerance,
            params.max_nodes
        ),
    ]
}

/// The refinement study as a table.
pub(crate) fn levels_table(s: &RefinedSolution) -> Table {
    Table {
        key: "levels",
        title: "Refinement study (grids coarse to fine)".into(),
        columns: vec![
            Column::new("nodes", "N", "N"),
            Column::new("lift", "L", "L"),
            Column::new("flux_constant", "C", "C"),
            Column::new("minimum_gap", "h_min", "h_{\\min}"),
            Column::new("spectral_tail", "spectral tail", "\\text{tail}"),
            Column::new("newton_steps", "Newton steps", "\\text{Newton}"),
            Column::new("continuation_steps", "continuation", "\\text{cont.}"),
        ],
        rows: s
            .levels
            .iter()
            .map(|l| {
                vec![
                    Cell::Count(l.nodes as u64),
                    Cell::Value(l.lift),
                    Cell::Value(l.load_constant),
                    Cell::Value(l.gap_minimum.gap),
                    Cell::Value(l.spectral_tail),
                    Cell::Count(l.iterations as u64),
                    Cell::Count(l.continuation_steps as u64),
                ]
            })
            .collect(),
    }
}

/// The report for `asym solve thin-layer --eta E` (or `degenerate --n N`).
pub fn report(s: &RefinedSolution, params: &RefinedParams) -> Report {
    let gap = params.rigid_gap;
    let (scene, title) = match gap.exponent() {
        1 => (
            "thin-layer",
            format!(
                "Thin compressible layer: full nonlinear solution at η = {}",
                crate::export::number(s.softness)
            ),
        ),
        n => (
            "degenerate",
            format!(
                "Degenerate contact h₀ = 1 + x^{}: full nonlinear solution at η = {}",
                2 * n,
                crate::export::number(s.softness)
            ),
        ),
    };
    let mut r = Report::new(scene, title);
    r.command = "solve";
    r.parameters.push(("eta", serde_json::json!(s.softness)));
    if gap.exponent() != 1 {
        r.parameters.push(("n", serde_json::json!(gap.exponent())));
    }
    r.parameters
        .push(("tolerance", serde_json::json!(params.relative_tolerance)));
    r.model = model(gap);
    r.method = method(params);
    let m = s.mapping();
    r.records.push(Record {
        key: "solution",
        title: "Result (value ± estimated error, from the refinement study)".into(),
        fields: vec![
            (Column::new("eta", "η", "\\eta"), Cell::Value(s.softness)),
            (Column::new("lift", "lift L", "L"), estimate(&s.lift)),
            (
                Column::new("flux_constant", "flux constant C", "C"),
                estimate(&s.load_constant),
            ),
            (
                Column::new("minimum_gap", "minimum gap h_min", "h_{\\min}"),
                estimate(&s.minimum_gap),
            ),
            (
                Column::new("minimum_gap_position", "at x", "x_{\\min}"),
                estimate(&s.minimum_gap_position),
            ),
            (
                Column::new("error", "lift error (absolute)", "\\Delta L"),
                Cell::Value(s.lift.error()),
            ),
            (
                Column::new("nodes", "finest grid N", "N"),
                Cell::Count(s.nodes() as u64),
            ),
            (
                Column::new("map_scale", "map scale a", "a"),
                Cell::Value(m.scale),
            ),
            (
                Column::new("map_shift", "map shift b", "b"),
                Cell::Value(m.shift),
            ),
        ],
    });
    r.tables.push(levels_table(s));
    if let Some(eta_s) = s.scaled_from {
        r.notes.push(format!(
            "|η| < {}: solved at η_s = {} and scaled (η p would be subnormal): L and x_min \
             are odd in η, C − C₀ and h_min − 1 even, each a power series, so L = (η/η_s) L(η_s) \
             (1 + O(η_s²)) with η_s² = {:e}, far below rounding; the refinement study below is \
             the one at η_s, and the errors include the final rounding of the results.",
            crate::export::number(crate::numeric::nonlinear::LINEAR_BELOW),
            crate::export::number(eta_s),
            eta_s * eta_s
        ));
    }
    if gap.exponent() == 1 && s.softness > 0.0 && s.softness < 0.1 {
        let (l1, l3) = (
            crate::scene::thin_layer_lift(1),
            crate::scene::thin_layer_lift(3),
        );
        let one_term = l1.to_f64() * s.softness;
        r.notes.push(format!(
            "small η: the one-term lift {} η = {one_term:e} differs from the full solution \
             by {:.2e} relative (the next term is ({}) η³).",
            l1.to_text(),
            (s.lift.value() / one_term - 1.0).abs(),
            l3.to_text()
        ));
    }
    r
}
