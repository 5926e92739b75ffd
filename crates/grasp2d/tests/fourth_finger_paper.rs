//! Acceptance: the five worked examples of paper 000 (section 4), to the printed precision.

use grasp2d::examples::{fourth_finger_examples, FourthFingerExample, PAPER_EDGES};
use grasp2d::fourth_finger::{solve, Problem, RangeType, Solution};

/// The paper truncates rather than rounds in places (docs/conventions.md): compare to ±0.001.
const TOL: f64 = 1e-3;
/// R_fc4 ends move by up to 0.0025 with the 3-decimal rounding of the printed α.
const RANGE_TOL: f64 = 3e-3;

fn problem(e: &FourthFingerExample) -> Problem {
    let f = |k: usize| (PAPER_EDGES[e.finger_edges[k]].alpha, e.tau[k]);
    let edge = PAPER_EDGES[e.fourth_edge];
    Problem::new([f(0), f(1), f(2)], edge.alpha, [edge.tau_min, edge.tau_max])
}

fn solved(e: &FourthFingerExample) -> Solution {
    solve(&problem(e)).expect("valid example")
}

#[test]
fn optimum_quality_case_and_flags() {
    for e in fourth_finger_examples() {
        let s = solved(&e);
        assert!(s.feasible, "{}", e.name);
        let tau = s.tau_opt.unwrap();
        assert!(
            (tau - e.tau_opt).abs() < TOL,
            "{}: τ_opt {tau} vs {}",
            e.name,
            e.tau_opt
        );
        assert!(
            (s.quality - e.quality).abs() < TOL,
            "{}: Q {} vs {}",
            e.name,
            s.quality,
            e.quality
        );
        assert_eq!(s.case, e.case, "{}", e.name);
        assert_eq!(s.degenerate, e.degenerate, "{}", e.name);
        assert!(
            s.candidates.len() <= 4,
            "{}: {} candidates",
            e.name,
            s.candidates.len()
        );
    }
}

#[test]
fn force_closure_ranges() {
    for e in fourth_finger_examples() {
        let s = solved(&e);
        let [lo, hi] = s.fc_range.unwrap();
        let expect_type = if e.fc_range.iter().all(|x| x.is_some()) {
            RangeType::Limited
        } else {
            RangeType::Infinite
        };
        assert_eq!(s.fc_range_type, expect_type, "{}", e.name);
        for (got, want) in [(lo, e.fc_range[0]), (hi, e.fc_range[1])] {
            match want {
                None => assert!(got.is_infinite(), "{}: {got}", e.name),
                Some(w) => assert!((got - w).abs() < RANGE_TOL, "{}: {got} vs {w}", e.name),
            }
        }
    }
}

#[test]
fn bounds() {
    for e in fourth_finger_examples() {
        let s = solved(&e);
        assert!(
            (s.q_f - e.q_f).abs() < TOL,
            "{}: Q_f {} vs {}",
            e.name,
            s.q_f,
            e.q_f
        );
        let (label, value) = e.internal_bound;
        let digits: Vec<usize> = label[1..]
            .chars()
            .map(|c| c.to_digit(10).unwrap() as usize)
            .collect();
        let found = s.internal_bounds.iter().any(|b| {
            let (i, j) = b.fingers;
            ((i, j) == (digits[0], digits[1]) || (j, i) == (digits[0], digits[1]) || e.degenerate)
                && (b.value - value).abs() < TOL
        });
        assert!(
            found,
            "{}: {label} = {value} not in {:?}",
            e.name, s.internal_bounds
        );
        // Lemma 1.
        assert!(s.quality <= s.q_f + 1e-12);
    }
}

#[test]
fn intermediate_values_printed_in_the_procedures() {
    let ex = fourth_finger_examples();
    // Case 2: D1(τ') = 0.093, D2 = 0.854, D3 = 0.135 at the edge end −0.743.
    let d = solved(&ex[1]).face_distances.unwrap();
    for (got, want) in d.iter().zip([0.093, 0.854, 0.135]) {
        assert!((got - want).abs() < TOL, "case 2: {d:?}");
    }
    // Case 3: D1(τ') = 0.368, D2 = D3 = 0.167 at τ' = −0.938.
    let d = solved(&ex[2]).face_distances.unwrap();
    for (got, want) in d.iter().zip([0.368, 0.167, 0.167]) {
        assert!((got - want).abs() < TOL, "case 3: {d:?}");
    }
    // Case 4: D1 = 0.305, D2 = 0.9453, D3 = 0.099 at the edge end −0.603.
    let d = solved(&ex[3]).face_distances.unwrap();
    for (got, want) in d.iter().zip([0.305, 0.9453, 0.099]) {
        assert!((got - want).abs() < TOL, "case 4: {d:?}");
    }
    // Degenerate: D1(τ') = D3(τ') = 0.189, D2 = 0.122 (constant).
    let d = solved(&ex[4]).face_distances.unwrap();
    for (got, want) in d.iter().zip([0.189, 0.122, 0.189]) {
        assert!((got - want).abs() < TOL, "degenerate: {d:?}");
    }
}
