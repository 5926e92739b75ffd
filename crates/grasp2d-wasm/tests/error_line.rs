//! The playground's answers and error lines are the CLI's: the answer text is
//! `grasp2d_json::run`'s, and a refused document gives the line `python/grasp2d/cli.py`
//! prints (the browser test, web/test/, compares both with the real CLI).
use grasp2d::Error;
use grasp2d_wasm::{answer, failure, printable, MAX_ERROR_CHARS};

const CASE3: &str = r#"{"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
    {"alpha": 1.5708, "tau": 0.4}], "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}}"#;

#[test]
fn answers_are_the_front_end_text() {
    for (command, doc) in [
        ("fourth-finger", CASE3),
        (
            "polygon",
            r#"{"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}"#,
        ),
        (
            "check",
            r#"{"wrenches": [[1, 0, 0.2], [-0.9, 0.4, 1], [0, 1, 0.4], [-0.6, -0.8, -0.9]]}"#,
        ),
    ] {
        assert_eq!(
            answer(command, doc).unwrap(),
            grasp2d_json::run(command, doc).unwrap()
        );
    }
}

#[test]
fn bad_input_is_the_cli_line_with_status_2() {
    let doc = r#"{"fingers": [{"alpha": 0, "tau": 0}], "fourth": {"alpha": 1, "tau_min": 0, "tau_max": 1}}"#;
    let f = answer("fourth-finger", doc).unwrap_err();
    assert_eq!(
        f.line,
        "grasp2d: error: fingers: needs exactly 3 known fingers, got 1"
    );
    assert_eq!((f.field.as_str(), f.status), ("fingers", 2));
    assert_eq!(f.reason, "needs exactly 3 known fingers, got 1");
    // Truncated JSON, an unknown command: errors too, never a panic.
    assert_eq!(answer("check", "{\"contacts\": ").unwrap_err().status, 2);
    assert_eq!(answer("demo", "{}").unwrap_err().status, 2);
}

#[test]
fn solver_failures_ask_for_a_report_with_status_1() {
    let f = failure(&Error::Solver("the LP did not converge".into()));
    assert_eq!(
        f.line,
        "grasp2d: error: solver failure: the LP did not converge (please report this with the input)"
    );
    assert_eq!((f.field.as_str(), f.status), ("", 1));
}

#[test]
fn lines_are_printable_as_the_cli_makes_them() {
    // Runs of whitespace (Python's: U+001C–U+001F and U+0085 too) become one space, leading
    // and trailing ones go.
    assert_eq!(printable(" a \n\t b\u{1c}c\u{85}d  ", 100), "a b c d");
    // Controls, DEL, C1 and bidirectional controls are escaped, other text kept.
    assert_eq!(
        printable("x\u{1b}[31m\u{7f}\u{9b}\u{202e}é\u{2066}", 100),
        "x\\u001b[31m\\u007f\\u009b\\u202eé\\u2066"
    );
    assert_eq!(printable("\u{0}", 100), "\\u0000");
    // Cut after `limit` characters (counted before escaping), with an ellipsis.
    let long = "é".repeat(MAX_ERROR_CHARS + 5);
    let cut = printable(&long, MAX_ERROR_CHARS);
    assert_eq!(cut.chars().count(), MAX_ERROR_CHARS + 1);
    assert!(cut.ends_with('…'));
    assert_eq!(
        printable(&"é".repeat(MAX_ERROR_CHARS), MAX_ERROR_CHARS)
            .chars()
            .count(),
        MAX_ERROR_CHARS
    );
    assert_eq!(printable("", 10), "");
}
