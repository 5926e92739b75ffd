//! Issue 8, items 8 and 10, at the front end: duplicate keys are refused with their path, a
//! leading byte order mark is skipped, and error messages are printable (control characters
//! escaped) and bounded (keys and values cut to `SHOWN_CHARS`).

use grasp2d::Error;
use grasp2d_json::fields::{printable, shown, SHOWN_CHARS};
use grasp2d_json::{run, MAX_FIELD_CHARS, MAX_REASON_CHARS};
use serde_json::{json, Value};

const CASE3: &str = r#"{"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
    {"alpha": 1.5708, "tau": 0.4}], "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}"#;

fn error(command: &str, text: &str) -> (String, String) {
    match run(command, text) {
        Err(Error::InvalidInput { field, reason }) => (field, reason),
        other => panic!("expected an invalid-input error, got {other:?}"),
    }
}

fn no_control_characters(text: &str) -> bool {
    !text.chars().any(char::is_control)
}

#[test]
fn duplicate_keys_are_refused_with_their_path() {
    // serde_json's Value keeps the last: λ would silently be 5.
    let (field, reason) = error(
        "fourth-finger",
        &format!(r#"{CASE3}, "lambda": 1, "lambda": 5}}"#),
    );
    assert_eq!(field, "lambda");
    assert!(
        reason.starts_with("is a duplicate key (line 2, column"),
        "{reason}"
    );
    let (field, _) = error(
        "fourth-finger",
        r#"{"fingers": [{"alpha": 0, "alpha": 1}], "fourth": {}}"#,
    );
    assert_eq!(field, "fingers[0].alpha");
    let (field, _) = error(
        "check",
        r#"[{"contacts": []}, {"contacts": [], "contacts": []}]"#,
    );
    assert_eq!(field, "[1].contacts");
    let (field, _) = error(
        "regions",
        r#"{"a": {"b": [0, {"c\u001b": 1, "c\u001b": 2}]}}"#,
    );
    assert_eq!(field, r"a.b[1].c\u001b");
    // Equal values, other objects and other depths are not duplicates.
    assert!(run("fourth-finger", &format!(r#"{CASE3}, "margin": 0}}"#)).is_ok());
}

#[test]
fn a_leading_byte_order_mark_is_skipped() {
    let plain = run("fourth-finger", &format!("{CASE3}}}")).unwrap();
    assert_eq!(
        run("fourth-finger", &format!("\u{feff}{CASE3}}}")).unwrap(),
        plain
    );
    // Only one, and only in front.
    let (field, reason) = error("fourth-finger", &format!("\u{feff}\u{feff}{CASE3}}}"));
    assert_eq!(field, "document");
    assert!(reason.starts_with("is not valid JSON"), "{reason}");
    assert!(run("fourth-finger", &format!("{CASE3}}}\u{feff}")).is_err());
}

#[test]
fn control_characters_in_keys_are_escaped() {
    let (field, reason) = error("check", "{\"\\u001b[31m\\u0007\\u0000\\u009b\\u202e\": 1}");
    assert_eq!(field, r"\u001b[31m\u0007\u0000\u009b\u202e");
    assert!(reason.starts_with("unknown field"), "{reason}");
    let (field, _) = error("check", "{\"contacts\": [{\"\\u001b\": 1}]}");
    assert_eq!(field, r"contacts[0].\u001b");
    // Values quoted in a reason: serde_json escapes control characters, the bidi ones too now.
    let (_, reason) = error("regions", r#"{"contacts": [], "convention": ["\u202e"]}"#);
    assert!(
        no_control_characters(&reason) && !reason.contains('\u{202e}'),
        "{reason}"
    );
    // A command name as well.
    let Err(e) = run("\u{1b}[2J", "{}") else {
        panic!()
    };
    assert!(no_control_characters(&e.to_string()), "{e}");
}

#[test]
fn long_keys_and_values_are_cut() {
    let key = "k".repeat(100_000);
    let (field, _) = error("check", &json!({ key.clone(): 1 }).to_string());
    assert_eq!(field, format!("{}…", "k".repeat(SHOWN_CHARS)));
    let mut doc: Value = serde_json::from_str(&format!("{CASE3}}}")).unwrap();
    doc["fourth"][key.as_str()] = json!(1);
    let (field, _) = error("fourth-finger", &json!([doc]).to_string());
    assert_eq!(field, format!("[0].fourth.{}…", "k".repeat(SHOWN_CHARS)));
    // A 26 MB document gave a 22.9 MB error line: the whole array, echoed.
    let big: Vec<u32> = (0..3_000_000).collect();
    let doc = json!({"polygon": [[0, 0], [1, 0], big], "contacts": []}).to_string();
    assert!(doc.len() > 20_000_000);
    let (field, reason) = error("check", &doc);
    assert_eq!(field, "polygon[2]");
    assert!(
        reason.starts_with("must be a point [x, y], got [0,1,2,3,"),
        "{reason}"
    );
    assert!(
        reason.ends_with('…') && reason.chars().count() < 120,
        "{reason}"
    );
    // Strings too, in any command.
    let long = "x".repeat(1_000_000);
    for (command, doc) in [
        (
            "regions",
            json!({"contacts": [], "convention": [long.clone()]}),
        ),
        ("fourth-finger", json!({"samples": long.clone()})),
        (
            "check",
            json!({"polygon": [[0, 0], [1, 0], long.clone()], "contacts": []}),
        ),
    ] {
        let (field, reason) = error(command, &doc.to_string());
        assert!(
            field.chars().count() <= MAX_FIELD_CHARS + 1
                && reason.chars().count() <= MAX_REASON_CHARS + 1,
            "{command}: {field}: {reason}"
        );
    }
}

#[test]
fn printable_and_shown() {
    assert_eq!(
        printable("a\u{1b}b\u{7f}c\u{200f}", 64),
        r"a\u001bb\u007fc\u200f"
    );
    assert_eq!(printable("τ".repeat(10).as_str(), 3), "τττ…");
    assert_eq!(printable("abc", 3), "abc");
    assert_eq!(shown(&json!({"a": [1, 2]})), r#"{"a":[1,2]}"#);
    let v = Value::from("é".repeat(1000));
    assert_eq!(shown(&v), format!("\"{}…", "é".repeat(SHOWN_CHARS - 1)));
}
