//! The small linear program of the facet bound's certificate ([`crate::synthesis::facets`],
//! docs/synthesis.md, "The facet bound"): weights on at most 12 triples minimising the box
//! maximum of their combination, by the primal simplex on a dense tableau. Any nonnegative
//! weights certify a bound, so the solver's rounding costs only tightness; the caller checks
//! that the weights it returns are a certificate at all.

/// Most contacts of a box (its torque dimensions).
pub(crate) const K: usize = 4;

/// Most triples used (a hull of eight points has at most twelve faces).
pub(crate) const MAX_TRIPLES: usize = 12;

/// The LP min over w ≥ 0 with Σ w = 1 of a·w + Σ_r h_r |g_r·w|: `m` weights, `d` rows.
pub(crate) struct Dual {
    pub m: usize,
    pub d: usize,
    pub a: [f64; MAX_TRIPLES],
    pub g: [[f64; MAX_TRIPLES]; K],
    pub h: [f64; K],
}

/// Tableau rows (1 + 2d) and columns (m + 3d, then the right-hand side).
const ROWS: usize = 1 + 2 * K;
const WIDTH: usize = MAX_TRIPLES + 3 * K + 1;

/// [`Dual`] by the primal simplex on a dense tableau: variables w, s_r ≥ |g_r·w| and the
/// surplus p_r, n_r of s_r − g_r·w ≥ 0 and s_r + g_r·w ≥ 0; Bland's rule. The start is the
/// single best weight w_s = 1 with each s_r at |g_rs| and basic the surplus that is not 0
/// (n_r when g_rs ≥ 0, else p_r), written at once in canonical form: with δ_j = g_rj − g_rs,
/// w_s + Σ_{j≠s} w_j = 1, and for g_rs ≥ 0 s_r − Σδ_j w_j − p_r = g_rs, n_r − 2Σδ_j w_j − p_r =
/// 2g_rs; for g_rs < 0 s_r + Σδ_j w_j − n_r = −g_rs, p_r + 2Σδ_j w_j − n_r = −2g_rs.
pub(crate) fn simplex(lp: &Dual) -> Option<[f64; MAX_TRIPLES]> {
    let (m, d) = (lp.m, lp.d);
    if m == 0 {
        return None;
    }
    let (rows, cols) = (1 + 2 * d, m + 3 * d);
    let mut t = [[0.0_f64; WIDTH]; ROWS];
    let rhs = WIDTH - 1;
    let mut cost = [0.0; WIDTH];
    cost[..m].copy_from_slice(&lp.a[..m]);
    cost[m..m + d].copy_from_slice(&lp.h[..d]);
    let value = |j: usize| lp.a[j] + (0..d).map(|r| lp.h[r] * lp.g[r][j].abs()).sum::<f64>();
    let start = (0..m).min_by(|&x, &y| value(x).total_cmp(&value(y)))?;
    let mut basis = [0usize; ROWS];
    basis[0] = start;
    t[0][..m].fill(1.0);
    t[0][rhs] = 1.0;
    for r in 0..d {
        let gs = lp.g[r][start];
        let (rs, rx) = (1 + r, 1 + d + r);
        let (p, n) = (m + d + r, m + 2 * d + r);
        // sign: −1 for g_rs ≥ 0 (the rows with −Σδ), +1 otherwise.
        let sign = if gs >= 0.0 { -1.0 } else { 1.0 };
        for (j, &g) in lp.g[r][..m].iter().enumerate() {
            if j != start {
                t[rs][j] = sign * (g - gs);
                t[rx][j] = 2.0 * sign * (g - gs);
            }
        }
        t[rs][m + r] = 1.0;
        basis[rs] = m + r;
        if gs >= 0.0 {
            t[rs][p] = -1.0;
            t[rs][rhs] = gs;
            t[rx][n] = 1.0;
            t[rx][p] = -1.0;
            t[rx][rhs] = 2.0 * gs;
            basis[rx] = n;
        } else {
            t[rs][n] = -1.0;
            t[rs][rhs] = -gs;
            t[rx][p] = 1.0;
            t[rx][n] = -1.0;
            t[rx][rhs] = -2.0 * gs;
            basis[rx] = p;
        }
    }
    // Only the columns in use (and the right-hand side) are touched.
    let pivot = |t: &mut [[f64; WIDTH]; ROWS], r: usize, c: usize| -> bool {
        let p = t[r][c];
        if p.abs() < 1e-300 || !p.is_finite() {
            return false;
        }
        for x in t[r][..cols].iter_mut() {
            *x /= p;
        }
        t[r][rhs] /= p;
        let row = t[r];
        for (q, tq) in t.iter_mut().enumerate().take(rows) {
            let f = tq[c];
            if q != r && f != 0.0 {
                for (x, y) in tq[..cols].iter_mut().zip(&row[..cols]) {
                    *x -= f * y;
                }
                tq[rhs] -= f * row[rhs];
            }
        }
        true
    };
    for _ in 0..64 {
        // Reduced costs; Bland: the first improving column.
        let entering = (0..cols).find(|&j| {
            if basis[..rows].contains(&j) {
                return false;
            }
            let reduced = cost[j] - (0..rows).map(|q| cost[basis[q]] * t[q][j]).sum::<f64>();
            reduced < -1e-13 * (1.0 + cost[j].abs())
        });
        let Some(c) = entering else { break };
        // Ratio test (Bland: the smallest basic index among ties).
        let mut leave: Option<(usize, f64)> = None;
        for q in 0..rows {
            let x = t[q][c];
            if x > 1e-13 {
                let ratio = t[q][rhs].max(0.0) / x;
                if leave.is_none_or(|(l, b)| ratio < b || (ratio == b && basis[q] < basis[l])) {
                    leave = Some((q, ratio));
                }
            }
        }
        let (r, _) = leave?;
        if !pivot(&mut t, r, c) {
            return None;
        }
        basis[r] = c;
    }
    let mut w = [0.0; MAX_TRIPLES];
    for q in 0..rows {
        if basis[q] < m {
            w[basis[q]] = t[q][rhs];
        }
    }
    Some(w)
}
