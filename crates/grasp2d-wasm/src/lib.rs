//! grasp2d in the browser: [`grasp2d_json::run`] compiled to WebAssembly (docs/playground.md).
//!
//! The module exports `run(command, documentText) → answerText`, the one code path of the
//! CLI and the Python bindings, so a document means the same thing on the page. A document the
//! front end refuses does not answer: the export throws a JavaScript `Error` whose `message` is
//! the line the CLI prints on standard error (`grasp2d: error: <field>: <problem>`), with the
//! properties `field`, `reason` and `status` (the CLI's exit status: 2 for bad input, 1 for a
//! solver failure). What the line holds is decided here, natively testable; only the thin
//! `wasm` module is built for `wasm32` alone.
//!
//! It also exports `svgPolygon(text, fileName)` ([`svg`]): an SVG file read by the CLI's
//! reader (crates/grasp2d-svg), so the page imports a drawing as `grasp2d polygon FILE` does.

use grasp2d::Error;

pub mod robust;
pub mod svg;

/// Longest error message, in characters, as the CLI cuts it (`MAX_ERROR_CHARS` of
/// `python/grasp2d/cli.py`).
pub const MAX_ERROR_CHARS: usize = 1000;

/// Exit status of the CLI for bad input.
pub const STATUS_BAD_INPUT: u8 = 2;

/// Exit status of the CLI for a failure that is grasp2d's own fault.
pub const STATUS_FAILURE: u8 = 1;

/// Exit status of the CLI when interrupted (the page never sets the cancellation flag).
pub const STATUS_INTERRUPTED: u8 = 130;

/// A refused document: what the CLI would print and with which exit status.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The CLI's whole line, `grasp2d: error: …`, without the newline.
    pub line: String,
    /// The offending field (empty for a solver failure).
    pub field: String,
    /// What is wrong with it.
    pub reason: String,
    /// The CLI's exit status.
    pub status: u8,
}

/// Run `command` on `document` through the JSON front end: the answer text, or the CLI's
/// error line for a document it refuses.
///
/// ```
/// let doc = r#"{"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
///     {"alpha": 1.5708, "tau": 0.4}], "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}}"#;
/// let answer = grasp2d_wasm::answer("fourth-finger", doc).unwrap();
/// assert!(answer.contains("\"case\": 3"));
/// let bad = grasp2d_wasm::answer("fourth-finger", "{}").unwrap_err();
/// assert!(bad.line.starts_with("grasp2d: error: "));
/// assert_eq!(bad.status, 2);
/// ```
pub fn answer(command: &str, document: &str) -> Result<String, Failure> {
    grasp2d_json::run(command, document).map_err(|e| failure(&e))
}

/// The CLI's report of `e` (`main` in `python/grasp2d/cli.py`).
pub fn failure(e: &Error) -> Failure {
    let (message, field, reason, status) = match e {
        Error::InvalidInput { field, reason } => (
            e.to_string(),
            field.clone(),
            reason.clone(),
            STATUS_BAD_INPUT,
        ),
        Error::Solver(reason) => (
            format!("{e} (please report this with the input)"),
            String::new(),
            reason.clone(),
            STATUS_FAILURE,
        ),
        Error::Interrupted => (
            e.to_string(),
            String::new(),
            e.to_string(),
            STATUS_INTERRUPTED,
        ),
    };
    Failure {
        line: format!("grasp2d: error: {}", printable(&message, MAX_ERROR_CHARS)),
        field,
        reason,
        status,
    }
}

/// Whitespace as Python's `str.split()` sees it: Unicode's, and the four separators
/// U+001C–U+001F.
fn python_space(c: char) -> bool {
    c.is_whitespace() || ('\u{1c}'..='\u{1f}').contains(&c)
}

/// Characters escaped as `\uXXXX`: the C0 and C1 controls, DEL and the bidirectional
/// controls (`_UNSAFE` of the CLI).
fn unsafe_char(c: char) -> bool {
    matches!(c as u32,
        0x00..=0x1F | 0x7F..=0x9F | 0x200E | 0x200F | 0x202A..=0x202E | 0x2066..=0x2069)
}

/// `text` on one line and safe to print, as the CLI's `printable`: runs of whitespace become
/// one space, unsafe characters are escaped, and it is cut after `limit` characters with `…`.
pub fn printable(text: &str, limit: usize) -> String {
    let head: String = text.chars().take(4 * limit).collect();
    let words: Vec<&str> = head.split(python_space).filter(|w| !w.is_empty()).collect();
    let joined = words.join(" ");
    let mut out = String::new();
    for c in joined.chars().take(limit) {
        if unsafe_char(c) {
            // A control character outside the BMP does not exist: four digits suffice.
            out.push_str(&format!("\\u{:04x}", c as u32));
        } else {
            out.push(c);
        }
    }
    if joined.chars().count() > limit {
        out.push('…');
    }
    out
}

/// The JavaScript exports (built for `wasm32` only).
#[cfg(target_arch = "wasm32")]
pub mod wasm {
    use wasm_bindgen::prelude::*;

    /// `run(command, documentText)`: the answer text; throws an `Error` carrying the CLI's
    /// line as `message`, and `field`, `reason`, `status`.
    #[wasm_bindgen]
    pub fn run(command: &str, document: &str) -> Result<String, JsValue> {
        crate::answer(command, document).map_err(js_error)
    }

    /// The `Error` thrown for a refusal: the CLI's line as `message`, and `field`, `reason`,
    /// `status`.
    pub(crate) fn js_error(f: crate::Failure) -> JsValue {
        let e = js_sys::Error::new(&f.line);
        e.set_name("Grasp2dError");
        let obj: &JsValue = e.as_ref();
        // Setting a property of a fresh Error cannot fail; the message alone is the report.
        let _ = js_sys::Reflect::set(obj, &"field".into(), &f.field.into());
        let _ = js_sys::Reflect::set(obj, &"reason".into(), &f.reason.into());
        let _ = js_sys::Reflect::set(obj, &"status".into(), &f.status.into());
        e.into()
    }

    /// The commands that take a document (those of the CLI).
    #[wasm_bindgen]
    pub fn commands() -> Vec<String> {
        grasp2d_json::COMMANDS
            .iter()
            .map(|c| c.to_string())
            .collect()
    }

    /// `robust(documentText, delta, muHalf)`: the `robust` block of `check` on the document
    /// with contact uncertainty δ and μ ± muHalf (`crate::robust`); throws as `run` does.
    #[wasm_bindgen]
    pub fn robust(document: &str, delta: f64, mu_half: f64) -> Result<String, JsValue> {
        crate::robust::robust_block(document, delta, mu_half).map_err(js_error)
    }

    /// The crate version, as `grasp2d --version` prints it.
    #[wasm_bindgen]
    pub fn version() -> String {
        env!("CARGO_PKG_VERSION").to_string()
    }
}
