//! Synthesis: bad input names its field, a margin without room and a time limit are answers.

use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::{Error, Polygon};
use std::f64::consts::PI;

fn square() -> Polygon {
    Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None).unwrap()
}

fn field_of(r: Rules) -> String {
    match synthesize(&square(), &r) {
        Err(Error::InvalidInput { field, .. }) => field,
        other => panic!("expected an input error, got {other:?}"),
    }
}

#[test]
fn bad_rules_name_their_field() {
    let d = Rules::default();
    for t in [0.0, 1.0, -0.1, 2.0, f64::NAN, f64::INFINITY] {
        assert_eq!(
            field_of(Rules {
                tolerance: t,
                ..d.clone()
            }),
            "tolerance"
        );
    }
    for m in [-1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(
            field_of(Rules {
                margin: m,
                ..d.clone()
            }),
            "margin"
        );
    }
    for l in [0.0, -1.0, f64::NAN, 1e10] {
        assert_eq!(
            field_of(Rules {
                lambda: l,
                ..d.clone()
            }),
            "lambda"
        );
    }
    assert_eq!(
        field_of(Rules {
            top: 0,
            ..d.clone()
        }),
        "top"
    );
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(
            field_of(Rules {
                time_limit: Some(t),
                ..d.clone()
            }),
            "time_limit"
        );
    }
}

#[test]
fn a_margin_without_room_is_an_answer() {
    let a = synthesize(
        &square(),
        &Rules {
            margin: 0.5,
            ..Rules::default()
        },
    )
    .unwrap();
    assert_eq!(a.quality, 0.0);
    assert_eq!(a.upper_bound, 0.0);
    assert!(a.best.is_none() && a.grasps.is_empty());
    assert!(a.reason.unwrap().contains("margin"));
}

#[test]
fn a_time_limit_gives_an_honest_bound() {
    // A 40-edge star cannot be certified to 1e-9 in a microsecond.
    let v: Vec<[f64; 2]> = (0..40)
        .map(|i| {
            let r = if i % 2 == 0 { 1.0 } else { 0.55 };
            let a = std::f64::consts::PI * i as f64 / 20.0;
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let p = Polygon::new(v, Some([0.0, 0.0])).unwrap();
    let r = Rules {
        margin: 0.02,
        tolerance: 1e-9,
        time_limit: Some(1e-6),
        ..Rules::default()
    };
    let a = synthesize(&p, &r).unwrap();
    assert!(a.timed_out && !a.certified);
    assert!(a.upper_bound >= a.quality);
    // The early bound is still a bound: the full search cannot certify more than it.
    let full = synthesize(
        &p,
        &Rules {
            margin: 0.02,
            ..Rules::default()
        },
    )
    .unwrap();
    assert!(full.certified);
    assert!(a.upper_bound >= full.quality);
}

#[test]
fn top_k_on_distinct_edge_sets() {
    let a = synthesize(
        &square(),
        &Rules {
            top: 4,
            tolerance: 1e-4,
            ..Rules::default()
        },
    )
    .unwrap();
    assert!(a.certified);
    assert!(!a.grasps.is_empty() && a.grasps.len() <= 4);
    let sets: Vec<Vec<usize>> = a
        .grasps
        .iter()
        .map(|g| g.contacts.iter().map(|c| c.edge).collect())
        .collect();
    for i in 0..sets.len() {
        for j in i + 1..sets.len() {
            assert_ne!(sets[i], sets[j]);
        }
        if i > 0 {
            assert!(a.grasps[i].quality <= a.grasps[i - 1].quality);
        }
    }
    // The square's best grasp: one finger near each corner's end of every edge, Q = 1/(2√2).
    assert!((a.quality - 0.5_f64.sqrt() / 2.0).abs() < 1e-3);
}

#[test]
fn fingers_and_mu_are_checked() {
    let d = Rules::default();
    for f in [0, 1, 5, 100] {
        assert_eq!(
            field_of(Rules {
                fingers: f,
                ..d.clone()
            }),
            "fingers"
        );
    }
    for mu in [-0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(field_of(Rules { mu, ..d.clone() }), "mu");
    }
}

#[test]
fn fewer_than_four_frictionless_fingers_is_an_answer() {
    for fingers in [2, 3] {
        let a = synthesize(
            &square(),
            &Rules {
                fingers,
                ..Rules::default()
            },
        )
        .unwrap();
        assert_eq!((a.quality, a.upper_bound), (0.0, 0.0));
        assert!(a.certified && a.best.is_none() && a.grasps.is_empty());
        let reason = a.reason.unwrap();
        assert!(
            reason.contains("frictionless") && reason.contains("at least 4"),
            "{reason}"
        );
    }
}

#[test]
fn friction_with_no_room_and_a_time_limit() {
    let a = synthesize(
        &square(),
        &Rules {
            fingers: 2,
            mu: 0.5,
            margin: 0.5,
            ..Rules::default()
        },
    )
    .unwrap();
    assert_eq!((a.quality, a.upper_bound), (0.0, 0.0));
    assert!(a.reason.unwrap().contains("margin"));
    // Two fingers with a cone too narrow for the triangle's edges: no force closure, proved.
    let tri = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [0.5, 0.9]], None).unwrap();
    let a = synthesize(
        &tri,
        &Rules {
            fingers: 2,
            mu: 0.05,
            ..Rules::default()
        },
    )
    .unwrap();
    assert_eq!(a.quality, 0.0);
    assert!(a.certified, "{a:?}");
    assert!(a.reason.is_some());
    let r = Rules {
        fingers: 4,
        mu: 0.4,
        tolerance: 1e-9,
        time_limit: Some(1e-6),
        ..Rules::default()
    };
    // A 16-edge star: the square certifies 10⁻⁹ within the first 32 boxes, before the clock
    // is read.
    let star = Polygon::new(
        (0..16)
            .map(|k| {
                let (r, a) = (if k % 2 == 0 { 1.0 } else { 0.55 }, k as f64 * PI / 8.0);
                [r * a.cos(), r * a.sin()]
            })
            .collect(),
        None,
    )
    .unwrap();
    let t = synthesize(&star, &r).unwrap();
    assert!(t.timed_out && !t.certified && t.upper_bound >= t.quality);
    let full = synthesize(
        &star,
        &Rules {
            time_limit: None,
            tolerance: 1e-3,
            ..r
        },
    )
    .unwrap();
    assert!(full.certified && t.upper_bound >= full.quality);
}

#[test]
fn the_trace_brackets_the_answer() {
    let a = synthesize(
        &square(),
        &Rules {
            fingers: 3,
            mu: 0.3,
            ..Rules::default()
        },
    )
    .unwrap();
    assert!(!a.trace.is_empty());
    let last = a.trace.last().unwrap();
    assert_eq!((last.lower, last.upper), (a.quality, a.upper_bound));
    for w in a.trace.windows(2) {
        assert!(w[1].seconds >= w[0].seconds && w[1].lower >= w[0].lower);
        assert!(w[1].upper <= w[0].upper + 1e-12);
    }
    for p in &a.trace {
        assert!(p.lower <= p.upper && p.upper >= a.quality);
    }
}

#[test]
fn a_set_cancel_flag_interrupts() {
    use std::sync::atomic::AtomicBool;
    let stop = AtomicBool::new(true);
    for (fingers, mu) in [(4, 0.0), (3, 0.4)] {
        let r = Rules {
            fingers,
            mu,
            ..Rules::default()
        };
        let got = grasp2d::synthesis::synthesize_cancellable(&square(), &r, &stop);
        assert!(matches!(got, Err(Error::Interrupted)), "{got:?}");
    }
}

#[test]
fn progress_read_from_another_thread_is_monotone_and_ends_at_the_answer() {
    use grasp2d::synthesis::{synthesize_observed, Progress};
    use std::sync::atomic::{AtomicBool, Ordering};
    let star: Vec<[f64; 2]> = (0..20)
        .map(|i| {
            let a = i as f64 * std::f64::consts::PI / 10.0;
            let r = if i % 2 == 0 { 1.0 } else { 0.55 };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let poly = Polygon::new(star, None).unwrap();
    let rules = Rules {
        mu: 0.3,
        tolerance: 1e-4,
        ..Rules::default()
    };
    let progress = Progress::new();
    let done = AtomicBool::new(false);
    let (answer, seen) = std::thread::scope(|s| {
        let reader = s.spawn(|| {
            let mut seen = Vec::new();
            while !done.load(Ordering::Acquire) {
                seen.extend(progress.snapshot());
                std::thread::yield_now();
            }
            seen
        });
        let a = synthesize_observed(&poly, &rules, &grasp2d::cancel::NEVER, &progress);
        done.store(true, Ordering::Release);
        (a.unwrap(), reader.join().unwrap())
    });
    assert!(answer.certified);
    for w in seen.windows(2) {
        assert!(w[1].boxes >= w[0].boxes && w[1].seconds >= w[0].seconds);
        assert!(w[1].lower >= w[0].lower && w[1].upper <= w[0].upper);
    }
    for p in &seen {
        assert!(p.lower <= answer.upper_bound && p.upper >= answer.quality);
    }
    let last = progress.snapshot().unwrap();
    assert_eq!(
        (last.lower, last.upper),
        (answer.quality, answer.upper_bound)
    );
    // Boxes and arc nodes: the bar moves while the hierarchy splits arcs too.
    assert_eq!(last.boxes as usize, answer.stats.boxes + answer.stats.nodes);
    // A search-free answer (three frictionless fingers) writes nothing.
    let none = Rules {
        fingers: 3,
        ..Rules::default()
    };
    synthesize_observed(&square(), &none, &grasp2d::cancel::NEVER, &progress).unwrap();
    assert_eq!(progress.snapshot(), None);
}
