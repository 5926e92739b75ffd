//! The work a document may ask for, and cancellation (issue 8, items 4 and 5), with the
//! issue's reproducers.
//!
//! - `samples` over a document: [`MAX_DOCUMENT_SAMPLES`] (100 copies of example 3 with
//!   `"samples": 100000` asked for 2 GB at once and aborted);
//! - non-redundant grasps of a `regions` problem: [`MAX_GRASPS`], counted before solving
//!   (64 contacts, the contact limit, aborted at 3.8 GB; 24 friction contacts took 35 s,
//!   1 GB and printed 274 MB);
//! - the answer: at most [`MAX_ANSWER_BYTES`], written problem by problem (a 64 MiB array
//!   of 450 000 problems peaked at 4.9 GB); the streamed text is the one
//!   `serde_json::to_string_pretty` writes for the whole array;
//! - a set cancellation flag stops `run_cancellable` and `regions::solve_cancellable` with
//!   `Error::Interrupted`, also when set from another thread during the work.
//!
//! No assertion on time: a test that runs into the limit would take too long in a debug
//! build, so the limits are met where they are checked (before solving) or with a smaller
//! budget ([`run_limited`]).

use grasp2d::cancel::NEVER;
use grasp2d::geometry::contact::Primitive;
use grasp2d::regions::decomposition::{decompose, decompose_at_most};
use grasp2d::regions::{solve_cancellable, RegionProblem, MAX_GRASPS};
use grasp2d::Error;
use grasp2d_json::fourth_finger::MAX_DOCUMENT_SAMPLES;
use grasp2d_json::{run, run_cancellable, run_limited, MAX_ANSWER_BYTES};
use serde_json::{json, Value};
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicBool, Ordering};

/// Example 3 of paper 000 (the README's document; 1.5708 as printed in the paper).
#[allow(clippy::approx_constant)]
fn example3() -> Value {
    json!({"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
                       {"alpha": 1.5708, "tau": 0.4}],
           "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}})
}

fn err(command: &str, doc: &str) -> (String, String) {
    match run(command, doc) {
        Err(Error::InvalidInput { field, reason }) => (field, reason),
        other => panic!("expected an input error, got {other:?}"),
    }
}

/// `n` frictionless contacts with evenly spread normals (about C(n, 4)/2 grasps).
fn spread(n: usize, mu: Option<f64>) -> Value {
    let contacts: Vec<Value> = (0..n)
        .map(|i| {
            let mut c = json!({"theta": TAU * i as f64 / n as f64 + 0.01,
                               "tau_min": -1.0 + 0.01 * i as f64, "tau_max": 0.5});
            if mu.is_some() {
                c["tau_t"] = json!(0.1);
            }
            c
        })
        .collect();
    match mu {
        Some(mu) => json!({"contacts": contacts, "mu": mu}),
        None => json!({"contacts": contacts}),
    }
}

#[test]
fn samples_are_budgeted_per_document_before_anything_is_solved() {
    // The issue's reproducer: 100 copies of example 3 with 100 000 samples (16.6 KB).
    let mut p = example3();
    p["samples"] = json!(100_000);
    let doc = Value::Array(vec![p.clone(); 100]).to_string();
    let (field, reason) = err("fourth-finger", &doc);
    assert_eq!(field, "[10].samples");
    assert!(
        reason.contains(&MAX_DOCUMENT_SAMPLES.to_string())
            && reason.contains("MAX_DOCUMENT_SAMPLES"),
        "{reason}"
    );
    // Within the budget, the profiles are answered (small here: the debug build is slow).
    p["samples"] = json!(1000);
    let doc = Value::Array(vec![p; 3]).to_string();
    let answer: Value = serde_json::from_str(&run("fourth-finger", &doc).unwrap()).unwrap();
    assert_eq!(answer[2]["profile"]["tau"].as_array().unwrap().len(), 1000);
}

#[test]
fn regions_at_the_contact_limit_are_refused_by_their_grasp_count() {
    // 64 contacts (the limit) aborted at 3.8 GB; with friction, 24 took 35 s and 1 GB.
    for (n, mu) in [(64, None), (64, Some(0.3)), (24, Some(0.3)), (28, None)] {
        let (field, reason) = err("regions", &spread(n, mu).to_string());
        assert_eq!(field, "contacts", "{n} contacts, μ {mu:?}");
        assert!(
            reason.contains(&format!("above the limit of {MAX_GRASPS}"))
                && reason.contains("MAX_GRASPS"),
            "{reason}"
        );
    }
    // The paper's example (12 grasps) and a few contacts are unaffected.
    let answer: Value =
        serde_json::from_str(&run("regions", &spread(8, None).to_string()).unwrap()).unwrap();
    assert!(!answer["grasps"].as_array().unwrap().is_empty());
}

#[test]
fn the_grasp_cap_is_the_exact_count() {
    for n in [5, 8, 12, 16] {
        let prims: Vec<Primitive> = (0..n)
            .map(|c| Primitive::frictionless(c, TAU * c as f64 / n as f64 + 0.3))
            .collect();
        let all = decompose(&prims, n).unwrap();
        assert!(!all.is_empty());
        assert_eq!(decompose_at_most(&prims, n, all.len()).unwrap(), all);
        let e = decompose_at_most(&prims, n, all.len() - 1).unwrap_err();
        assert!(e.to_string().starts_with("contacts: give more than"), "{e}");
    }
}

#[test]
fn answers_are_streamed_exactly_as_the_whole_array_and_capped() {
    let mut problems = vec![example3(); 5];
    problems[1]["samples"] = json!(7);
    problems[3]["lambda"] = json!(0.5);
    let doc = Value::Array(problems.clone()).to_string();
    let streamed = run("fourth-finger", &doc).unwrap();
    let singles: Vec<String> = problems
        .iter()
        .map(|p| run("fourth-finger", &p.to_string()).unwrap())
        .collect();
    // The same values (serde_json's reading of floats is not exact, so values are
    // compared as read), and the text of the pretty printer: each answer indented by two.
    let read = |t: &str| serde_json::from_str::<Value>(t).unwrap();
    assert_eq!(
        read(&streamed),
        Value::Array(singles.iter().map(|t| read(t)).collect())
    );
    let indented: Vec<String> = singles
        .iter()
        .map(|t| format!("  {}", t.replace('\n', "\n  ")))
        .collect();
    assert_eq!(streamed, format!("[\n{}\n]", indented.join(",\n")));
    let small = json!([{"a": [1, {"b": []}], "c": {}}, 2]);
    let first = serde_json::to_string_pretty(&small[0])
        .unwrap()
        .replace('\n', "\n  ");
    assert_eq!(
        serde_json::to_string_pretty(&small).unwrap(),
        format!("[\n  {first},\n  2\n]")
    );
    // The budget names the problem that crosses it; within it, the same text.
    let limit = streamed.len() / 2;
    match run_limited("fourth-finger", &doc, &NEVER, limit) {
        Err(Error::InvalidInput { field, reason }) => {
            assert!(field.starts_with('['), "{field}");
            assert!(
                reason.contains(&format!("limit of {limit} bytes"))
                    && reason.contains("MAX_ANSWER_BYTES"),
                "{reason}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        run_limited("fourth-finger", &doc, &NEVER, streamed.len()).unwrap(),
        streamed
    );
    const { assert!(MAX_ANSWER_BYTES >= 200 * 1024 * 1024) };
    // Errors keep their order: malformed JSON anywhere before any problem's own error.
    let (field, _) = err("fourth-finger", r#"[{"fingers": 1}, {"#);
    assert_eq!(field, "document");
    let (field, reason) = err(
        "fourth-finger",
        r#"[{"lambda": 1}, {"lambda": 1, "lambda": 2}]"#,
    );
    assert_eq!(field, "[1].lambda", "{reason}");
    let (field, _) = err("fourth-finger", "[]");
    assert_eq!(field, "document");
}

#[test]
fn a_set_flag_interrupts_documents_and_regions() {
    let set = AtomicBool::new(true);
    let doc = Value::Array(vec![example3(); 3]).to_string();
    assert_eq!(
        run_cancellable("fourth-finger", &doc, &set),
        Err(Error::Interrupted)
    );
    let p = RegionProblem::frictionless(&[
        (0.1, [-1.0, 1.0]),
        (1.7, [-1.0, 1.0]),
        (3.3, [-1.0, 1.0]),
        (4.8, [-1.0, 1.0]),
    ])
    .unwrap();
    assert_eq!(solve_cancellable(&p, &set), Err(Error::Interrupted));
    assert!(solve_cancellable(&p, &NEVER).is_ok());
}

#[test]
fn a_flag_set_from_another_thread_stops_long_work() {
    // A long document: many copies of a regions problem of about 1 000 grasps. The flag is
    // set after 200 ms; the work must stop with Interrupted (liveness only: no time bound).
    let doc = Value::Array(vec![spread(18, None); 400]).to_string();
    let cancel = AtomicBool::new(false);
    let result = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(200));
            cancel.store(true, Ordering::Relaxed);
        });
        run_cancellable("regions", &doc, &cancel)
    });
    assert_eq!(result, Err(Error::Interrupted));
}
