//! The JSON front end (`grasp2d_json::run`) on arbitrary bytes, for every command.
//!
//! Properties: no panic on any input; no `Error::Solver` on any input (a solver failure on a
//! document is a bug of grasp2d, whatever the document: invalid input must be refused as
//! `InvalidInput` naming the field, valid input answered); an `Ok` answer is valid JSON whose
//! numbers are all finite. (serde_json prints a NaN or inf `f64` as `null`, which this cannot tell from a
//! legitimate `null`; the modules' own property tests cover that.)
#![no_main]

use libfuzzer_sys::fuzz_target;
use serde_json::Value;

fn check_finite(v: &Value) {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().expect("a JSON number converts to f64");
            assert!(x.is_finite(), "non-finite number {n} in the answer");
        }
        Value::Array(items) => items.iter().for_each(check_finite),
        Value::Object(map) => map.values().for_each(check_finite),
        _ => {}
    }
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for &command in grasp2d_json::COMMANDS {
        match grasp2d_json::run(command, &text) {
            Ok(answer) => {
                let parsed: Value = serde_json::from_str(&answer)
                    .unwrap_or_else(|e| panic!("{command}: answer is not JSON ({e}): {answer}"));
                check_finite(&parsed);
            }
            Err(grasp2d::Error::Solver(msg)) => {
                panic!("{command}: solver error on a document: {msg}\n{text}")
            }
            Err(_) => {}
        }
    }
});
