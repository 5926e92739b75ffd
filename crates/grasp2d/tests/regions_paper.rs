//! Paper 001's worked example (section 5): the 12-row table, its ranking, and eq. 30–33.

use grasp2d::examples::{
    COMBINATION_4_DELTA, COMBINATION_4_DELTA_TORQUES, COMBINATION_4_EPSILON,
    COMBINATION_4_EPSILON_TORQUES, REGIONS_CONTACTS, REGIONS_MU, REGIONS_TABLE,
};
use grasp2d::geometry::contact::Convention;
use grasp2d::regions::decomposition::decompose;
use grasp2d::regions::{solve, RegionProblem};

fn problem() -> RegionProblem {
    let contacts: Vec<(f64, [f64; 2], f64)> = REGIONS_CONTACTS
        .iter()
        .map(|c| (c.theta, [c.tau_min, c.tau_max], c.tau_t))
        .collect();
    RegionProblem::with_friction(&contacts, REGIONS_MU, Convention::Paper).unwrap()
}

fn sorted(labels: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = labels.iter().map(|s| s.to_string()).collect();
    v.sort();
    v
}

#[test]
fn primitive_directions_match_the_table() {
    let p = problem();
    for (c, row) in REGIONS_CONTACTS.iter().enumerate() {
        let r = p.primitives()[2 * c];
        let l = p.primitives()[2 * c + 1];
        assert!(
            (r.theta - row.theta_r).abs() < 1.5e-3,
            "{c}: {} vs {}",
            r.theta,
            row.theta_r
        );
        assert!(
            (l.theta - row.theta_l).abs() < 1.5e-3,
            "{c}: {} vs {}",
            l.theta,
            row.theta_l
        );
    }
}

#[test]
fn every_row_of_the_table() {
    let p = problem();
    let r = solve(&p).unwrap();
    assert_eq!(r.grasps.len(), 12);
    for row in &REGIONS_TABLE {
        let want = sorted(&row.wrenches);
        let g = r
            .grasps
            .iter()
            .find(|g| sorted(&g.labels) == want)
            .unwrap_or_else(|| panic!("combination {} missing", row.combination));
        assert!(
            (g.min_length - row.min_length).abs() <= 3e-3,
            "combination {}: L = {} vs printed {}",
            row.combination,
            g.min_length,
            row.min_length
        );
        // Contacts the combination does not involve keep their whole edge (e.g. contact 2 in 7).
        for (c, contact) in REGIONS_CONTACTS.iter().enumerate() {
            if !g.contacts.contains(&c) {
                assert_eq!(g.regions[c], [contact.tau_min, contact.tau_max]);
            }
            let [lo, hi] = g.regions[c];
            assert!(lo >= contact.tau_min - 1e-9 && hi <= contact.tau_max + 1e-9 && lo <= hi);
        }
        // The shortest printed region has length L and so has ours.
        let shortest = g
            .contacts
            .iter()
            .map(|&c| g.regions[c][1] - g.regions[c][0])
            .fold(f64::INFINITY, f64::min);
        assert!((shortest - g.min_length).abs() < 1e-9);
    }
}

#[test]
fn same_ranking_and_combination_4_is_best() {
    let r = solve(&problem()).unwrap();
    let ours: Vec<Vec<String>> = r
        .grasps
        .iter()
        .map(|g| {
            let mut v: Vec<String> = g.labels.iter().map(|s| s.to_string()).collect();
            v.sort();
            v
        })
        .collect();
    let printed: Vec<Vec<String>> = REGIONS_TABLE
        .iter()
        .map(|row| sorted(&row.wrenches))
        .collect();
    assert_eq!(
        ours,
        printed,
        "ours: {:?}",
        r.grasps.iter().map(|g| g.min_length).collect::<Vec<_>>()
    );
    let best = r.best.unwrap();
    assert_eq!(sorted(&best.labels), sorted(&["1r", "1l", "2l", "3r"]));
    assert!((best.min_length - 1.172).abs() <= 3e-3);
    // "The smallest region on one edge equal to the edge itself": edge 3, [0.032, 1.204].
    assert!(
        (best.regions[2][0] - 0.032).abs() < 1e-6 && (best.regions[2][1] - 1.204).abs() < 1e-6,
        "{:?}",
        best.regions
    );
}

#[test]
fn eq_30_to_33_for_combination_4() {
    let p = problem();
    let grasps = decompose(p.primitives(), 3).unwrap();
    let g = grasps
        .iter()
        .find(|g| {
            sorted(
                &g.labels(p.primitives())
                    .iter()
                    .map(String::as_str)
                    .collect::<Vec<_>>(),
            ) == sorted(&["1r", "1l", "2l", "3r"])
        })
        .unwrap();
    let label = |w: usize| p.primitives()[w].label();
    // Limited 1r, 3r; Infinite 1l (in δ) and 2l (in ε).
    let mut lim: Vec<String> = g.limited.iter().map(|&w| label(w)).collect();
    lim.sort();
    assert_eq!(lim, ["1r", "3r"]);
    assert_eq!(label(g.infinite[0]), "1l");
    assert_eq!(label(g.infinite[1]), "2l");
    let check = |terms: &[(usize, f64); 3], want: &[(&str, f64); 3]| {
        for &(name, c) in want {
            let got = terms.iter().find(|t| label(t.0) == name).unwrap().1;
            // θ is printed to 3 decimals and the β of eq. 12-13 move by ~0.005 over that rounding
            // (e.g. −1.3630 from θ ∓ φ, −1.3727 from the printed θ_r, θ_l; printed −1.3670).
            assert!((got - c).abs() < 6e-3, "{name}: {got} vs {c}");
        }
    };
    check(&g.delta_torques, &COMBINATION_4_DELTA_TORQUES);
    check(&g.epsilon_torques, &COMBINATION_4_EPSILON_TORQUES);
    for (aff, (coef, constant)) in [
        (&g.delta, COMBINATION_4_DELTA),
        (&g.epsilon, COMBINATION_4_EPSILON),
    ] {
        assert_eq!(aff.coef.len(), 3);
        for (c, (got, want)) in aff.coef.iter().zip(coef).enumerate() {
            assert!((got - want).abs() < 6e-3, "{c}: {got} vs {want}");
        }
        // Same rounding for the constants (printed −0.7536 and −0.2902).
        assert!(
            (aff.constant - constant).abs() < 6e-3,
            "{} vs {constant}",
            aff.constant
        );
    }
}
