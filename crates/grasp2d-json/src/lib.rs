//! The JSON front end: one document in, one document out, for every CLI command.
//!
//! The CLI (`grasp2d COMMAND FILE`) and the Python bindings both call [`run`], so a
//! document means the same thing everywhere and the parser can be fuzzed on its own.
//! A document is either one problem (an object) or an array of problems; an array gives
//! an array of answers. Errors name the field (`[3].fingers[1].alpha: …`) and nothing is
//! returned for a document with any error (no partial output).

pub mod check;
pub mod contacts;
pub mod fields;
pub mod fourth_finger;
pub mod regions;

use grasp2d::error::{Error, Result};
use serde_json::Value;

/// Largest document accepted, in bytes (documented in the README).
pub const MAX_DOCUMENT_BYTES: usize = 64 * 1024 * 1024;

/// The commands that take a document.
pub const COMMANDS: &[&str] = &["fourth-finger", "regions", "check"];

/// Run `command` on the JSON text `input` and return the JSON answer.
pub fn run(command: &str, input: &str) -> Result<String> {
    if input.len() > MAX_DOCUMENT_BYTES {
        return Err(Error::invalid(
            "document",
            format!(
                "is {} bytes, above the limit of {} bytes",
                input.len(),
                MAX_DOCUMENT_BYTES
            ),
        ));
    }
    let doc: Value = serde_json::from_str(input)
        .map_err(|e| Error::invalid("document", format!("is not valid JSON: {e}")))?;
    let solve: fn(&Value) -> Result<Value> = match command {
        "fourth-finger" => fourth_finger::solve_document,
        "regions" => regions::solve_document,
        "check" => check::solve_document,
        other => {
            return Err(Error::invalid(
                "command",
                format!("unknown command {other:?}; expected one of {COMMANDS:?}"),
            ))
        }
    };
    let answer = match &doc {
        Value::Array(items) => {
            if items.is_empty() {
                return Err(Error::invalid("document", "is an empty array of problems"));
            }
            let answers = items
                .iter()
                .enumerate()
                .map(|(i, item)| solve(item).map_err(|e| e.within(format!("[{i}]"))))
                .collect::<Result<Vec<_>>>()?;
            Value::Array(answers)
        }
        other => solve(other)?,
    };
    serde_json::to_string_pretty(&answer).map_err(|e| Error::Solver(e.to_string()))
}
