//! Documents of the `regions` and `check` commands never panic: random JSON values from a
//! small grammar, and nearly valid documents with numbers of every size (fixed seeds).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A JSON value from a small grammar: numbers of every size, wrong types, nesting.
fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::Value;
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        (-1e12..1e12f64).prop_map(Value::from),
        (-3i64..10).prop_map(Value::from),
        Just(Value::from(f64::MAX)),
        "[a-z_]{0,6}".prop_map(Value::from),
    ];
    leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(serde_json::Value::Array),
            prop::collection::vec(
                (
                    prop::sample::select(vec![
                        "mu",
                        "contacts",
                        "lambda",
                        "convention",
                        "theta",
                        "tau_min",
                        "tau_max",
                        "tau_t",
                        "tau",
                        "polygon",
                        "edges",
                        "edge",
                        "t",
                        "center_of_mass",
                    ]),
                    inner
                ),
                0..6
            )
            .prop_map(|kv| serde_json::Value::Object(
                kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
            )),
        ]
    })
}

proptest! {
    #![proptest_config(config(300, 0x5eed_0004))]
    /// Any document gives an answer or an error naming a field, never a panic.
    #[test]
    fn json_documents_never_panic(doc in json_value()) {
        let text = doc.to_string();
        for command in ["regions", "check"] {
            if let Err(e) = grasp2d_json::run(command, &text) {
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0..3.0f64,
        1 => -1e9..1e9f64,
        1 => Just(0.0),
        1 => Just(1e300),
    ]
}

proptest! {
    #![proptest_config(config(120, 0x5eed_0005))]
    /// Nearly valid documents (random numbers, some out of range) never panic either.
    #[test]
    fn nearly_valid_documents_never_panic(
        mu in prop_oneof![Just(0.0), -0.5..2.0f64, Just(1e300)],
        contacts in prop::collection::vec((number(), number(), number(), number()), 1..7),
        edges in prop::collection::vec(-2i64..7, 1..7),
        square in (0.5..3.0f64, 0.5..3.0f64),
        t in -0.2..1.2f64,
    ) {
        let wl: Vec<String> = contacts
            .iter()
            .map(|(a, b, c, d)| format!(r#"{{"theta": {a}, "tau_min": {b}, "tau_max": {c}, "tau_t": {d}}}"#))
            .collect();
        let regions = format!(r#"{{"mu": {mu}, "contacts": [{}]}}"#, wl.join(","));
        let _ = grasp2d_json::run("regions", &regions);
        let ck: Vec<String> = contacts
            .iter()
            .map(|(a, b, _, d)| format!(r#"{{"theta": {a}, "tau": {b}, "tau_t": {d}}}"#))
            .collect();
        let _ = grasp2d_json::run("check", &format!(r#"{{"mu": {mu}, "contacts": [{}]}}"#, ck.join(",")));
        let poly = format!(r#"[[0,0],[{w},0],[{w},{h}],[0,{h}]]"#, w = square.0, h = square.1);
        let e: Vec<String> = edges.iter().map(|e| e.to_string()).collect();
        let _ = grasp2d_json::run("regions", &format!(r#"{{"polygon": {poly}, "mu": {mu}, "edges": [{}]}}"#, e.join(",")));
        let cc: Vec<String> = edges.iter().map(|e| format!(r#"{{"edge": {e}, "t": {t}}}"#)).collect();
        let _ = grasp2d_json::run("check", &format!(r#"{{"polygon": {poly}, "mu": {mu}, "contacts": [{}]}}"#, cc.join(",")));
    }
}
