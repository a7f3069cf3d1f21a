//! `asym solve`: the full nonlinear solution at one softness, with its refinement study.

use crate::export::{Cell, Column, Record, Report, Table};
use crate::numeric::nonlinear::{
    solve_refined, FreeRotation, NonlinearError, Refined, RefinedParams, RefinedSolution,
};
use crate::numeric::RigidGap;
use crate::value::{Check, Claim, Estimate};

/// Units of the drag per unit length (the dimensional form).
pub const DRAG_UNIT: &str = "μV√(2R/h₀) per unit length";
/// Units of the axial torque per unit length.
pub const TORQUE_UNIT: &str = "μVR√(2R/h₀) per unit length";
/// Units of the rotation rate ω = ΩR/V.
pub const ROTATION_UNIT: &str = "dimensionless (ΩR/V)";

/// What `asym solve` reports besides the lift: the loads (`--forces`), the torque-free
/// rotation (`--free-rotation`) and, for a rotating body, the paper's scaling as a check.
#[derive(Default)]
pub struct Forces {
    pub forces: bool,
    pub free_rotation: Option<FreeRotation>,
    pub scaling_check: Option<Check>,
}

/// The softness at which [`rotation_scaling_check`] compares the lift: small enough that
/// $L(\eta, \omega)/L(\eta, 0) = (1+\omega)^2 (1 + (L_3/L_1)((1+\omega)^2 - 1)\eta^2 + \dots)$ is
/// $(1+\omega)^2$ to $10^{-11}$ ($|L_3/L_1| = 2283/768 < 3$).
pub const SCALING_CHECK_SOFTNESS: f64 = 1e-6;

/// The paper's scaling of the rotating cylinder (eqs. fscale and Ssystem: the pressure scaled
/// by $\mu(V - \omega R)$, "ω′ is scaled away") against two full solves at $\eta = 10^{-6}$, one
/// at $\omega$ and one at rest: the paper's scaling gives the lift ratio $(1-\omega)^2$ (pressure
/// scale and softness both $\propto V - \omega R$), the equations with both surface speeds
/// $(1+\omega)^2$ (the entrainment is $V + \omega R$). The verdict is computed: a paper slip
/// when ours differs from the paper's and agrees with $(1+\omega)^2$.
pub fn rotation_scaling_check(omega: f64, params: &RefinedParams) -> Result<Check, NonlinearError> {
    let eta = SCALING_CHECK_SOFTNESS;
    let at = |w: f64| {
        solve_refined(
            eta,
            &RefinedParams {
                rotation: w,
                ..params.clone()
            },
        )
    };
    let (moving, resting) = (at(omega)?, at(0.0)?);
    let ratio = moving.lift.value() / resting.lift.value();
    let e2 = (1.0 + omega).powi(2);
    let truncation = 3.0 * eta * eta * e2 * (e2 - 1.0).abs();
    let error =
        ratio.abs() * (moving.lift.relative_error() + resting.lift.relative_error()) + truncation;
    let ours = Estimate::estimate(
        ratio,
        error,
        format!(
            "L(η, ω)/L(η, 0) from two full solves at η = {eta:e} (error: their estimates and the O(η²) term)"
        ),
    );
    let paper = (1.0 - omega).powi(2);
    let claim = Claim::exact(
        "§2, eqs. (fscale) and (Ssystem), and 'Note that ω′ is scaled away'",
        format!(
            "the pressure is scaled by μ(V − ωR) and ω′ is scaled away, so L(η, ω)/L(η, 0) = (1 − ω)² = {}",
            crate::export::number(paper)
        ),
        paper,
    );
    let check = Check::against(claim, ours.clone());
    let ours_law = (ratio - e2).abs() <= error + 4.0 * f64::EPSILON * e2;
    let evidence =
        format!(
        "with both surface speeds the entrainment is V + ωR, not V − ωR: the paper's own boundary \
         conditions (Ssystem), wall −1/(1 − ω′) and body −ω′/(1 − ω′), sum to −(1 + ω′)/(1 − ω′), \
         which multiplies 6h in the Reynolds equation, so ω′ is not scaled away. The solver at \
         ω = {} (solved with both speeds, not rescaled) gives the ratio {} ± {:.1e}, and \
         (1 + ω)² = {}{}",
        crate::export::number(omega),
        crate::export::number(ratio),
        error,
        crate::export::number(e2),
        if ours_law { " (agrees)" } else { " (DOES NOT agree either)" }
    );
    Ok(if ours_law {
        check.explained_as_slip(evidence)
    } else {
        check.with_evidence(evidence)
    })
}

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
pub fn report(s: &RefinedSolution, params: &RefinedParams, forces: &Forces) -> Report {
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
    if s.rotation != 0.0 || forces.forces || forces.free_rotation.is_some() {
        r.parameters.push(("omega", serde_json::json!(s.rotation)));
    }
    if forces.forces || forces.free_rotation.is_some() {
        r.method.push(loads_method());
        r.records.push(loads_record(s));
    }
    if let Some(f) = &forces.free_rotation {
        r.method.push(format!(
            "Torque-free rotation: {}.",
            crate::numeric::nonlinear::rotation::FREE_ROTATION_METHOD
        ));
        r.records.push(free_rotation_record(f));
        r.tables.push(free_rotation_table(f));
    }
    if let Some(c) = &forces.scaling_check {
        r.checks.push(c.clone());
    }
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

/// How the loads are computed, for the report's method section.
pub(crate) fn loads_method() -> String {
    "Loads at the given $\\omega$, by quadrature of the solution at that $\\omega$ (both surface \
     speeds: $h^3 p' = C - 6(1+\\omega)h$; not by the rescaling $p = (1+\\omega)P((1+\\omega)\\eta)$): \
     the shear $\\tau = (1-\\omega)/h + h p'/2$ integrated to the axial torque $T = \\int\\tau\\,dx$, \
     the drag $D = -\\int (p h_0' + \\tau)\\,dx$, and the moments $I = \\int dx/h$, \
     $F = \\int h_0' p\\,dx$, $A = \\eta\\int K[p]' p\\,dx$ ($T = (1-\\omega)I - (F+A)/2$ holds between \
     two independent quadratures). Every shift from the rigid value is integrated directly \
     (its $O(\\eta)$ odd part, zero exactly, dropped), so $T$ keeps its relative accuracy as \
     $\\eta \\to 0$. Errors: the refinement rule over the same grids as the lift."
        .into()
}

fn with_unit(e: &Refined, method: &str) -> Cell {
    Cell::Estimate(Estimate::estimate(e.value(), e.error(), method))
}

/// The loads of one solve as a record (`drag`, `axial_torque`, their units, the moments).
pub(crate) fn loads_record(s: &RefinedSolution) -> Record {
    let method = "full solver at the given ω on a ladder of grids (error: refinement estimate from the last grids)";
    let l = &s.loads;
    Record {
        key: "forces",
        title: format!(
            "Loads on the body at ω = {} (value ± estimated error)",
            crate::export::number(s.rotation)
        ),
        fields: vec![
            (
                Column::new("omega", "rotation ω = ΩR/V", "\\omega"),
                Cell::Value(s.rotation),
            ),
            (
                Column::new("drag", "drag D", "D"),
                with_unit(&l.drag, method),
            ),
            (
                Column::new("drag_unit", "drag unit", "[D]"),
                Cell::Text(DRAG_UNIT.into()),
            ),
            (
                Column::new("axial_torque", "axial torque T", "T"),
                with_unit(&l.axial_torque, method),
            ),
            (
                Column::new("axial_torque_unit", "torque unit", "[T]"),
                Cell::Text(TORQUE_UNIT.into()),
            ),
            (
                Column::new("inverse_gap", "I = ∫dx/h", "I"),
                with_unit(&l.inverse_gap, method),
            ),
            (
                Column::new("form", "F = ∫h₀′p dx", "F"),
                with_unit(&l.form, method),
            ),
            (
                Column::new("asymmetry", "A = η∫K[p]′p dx", "A"),
                with_unit(&l.asymmetry, method),
            ),
        ],
    }
}

/// The torque-free rotation as a record.
pub(crate) fn free_rotation_record(f: &FreeRotation) -> Record {
    Record {
        key: "free_rotation",
        title: "Torque-free rotation (value ± estimated error)".into(),
        fields: vec![
            (
                Column::new("rotation_rate", "rotation rate ω* (T = 0)", "\\omega^*"),
                Cell::Estimate(f.rotation_rate.clone()),
            ),
            (
                Column::new("rotation_rate_unit", "unit", "[\\omega]"),
                Cell::Text(ROTATION_UNIT.into()),
            ),
            (
                Column::new("drag", "drag D at ω*", "D(\\omega^*)"),
                Cell::Estimate(f.drag.clone()),
            ),
            (
                Column::new("lift", "lift L at ω*", "L(\\omega^*)"),
                Cell::Estimate(f.lift.clone()),
            ),
        ],
    }
}

/// The roots of the torque on each grid.
pub(crate) fn free_rotation_table(f: &FreeRotation) -> Table {
    Table {
        key: "free_rotation_levels",
        title: "Torque-free rotation on each grid (secant method on T(ω))".into(),
        columns: vec![
            Column::new("nodes", "N", "N"),
            Column::new("rotation_rate", "ω*", "\\omega^*"),
            Column::new("torque", "T(ω*)", "T(\\omega^*)"),
            Column::new("last_step", "last step", "|\\Delta\\omega|"),
            Column::new("solves", "solves", "\\text{solves}"),
        ],
        rows: f
            .levels
            .iter()
            .map(|l| {
                vec![
                    Cell::Count(l.nodes as u64),
                    Cell::Value(l.rotation_rate),
                    Cell::Value(l.torque),
                    Cell::Value(l.last_step),
                    Cell::Count(l.solves as u64),
                ]
            })
            .collect(),
    }
}
