//! The JSON front end: one document in, one document out, for every CLI command.
//!
//! The CLI (`grasp2d COMMAND FILE`) and the Python bindings both call [`run`], so a
//! document means the same thing everywhere and the parser can be fuzzed on its own.
//! A document is either one problem (an object) or an array of problems; an array gives
//! an array of answers. Errors name the field (`[3].fingers[1].alpha: …`) and nothing is
//! returned for a document with any error (no partial output). A repeated key in an object
//! is an error ([`parse`]); a leading UTF-8 byte order mark is skipped. Error messages are
//! safe to print: control characters escaped, keys and values cut ([`fields::printable`]).

pub mod check;
pub mod contacts;
pub mod fields;
pub mod fourth_finger;
pub mod parse;
pub mod regions;
pub mod synthesize;

use grasp2d::error::{Error, Result};
use serde_json::Value;

/// Longest field path of an error, in characters (each key in it is already cut to
/// [`fields::SHOWN_CHARS`]); longer ones end in `…`.
pub const MAX_FIELD_CHARS: usize = 300;

/// Longest reason of an error, in characters; longer ones end in `…`.
pub const MAX_REASON_CHARS: usize = 500;

/// Largest document accepted, in bytes (documented in the README).
pub const MAX_DOCUMENT_BYTES: usize = 64 * 1024 * 1024;

/// The commands that take a document.
pub const COMMANDS: &[&str] = &["fourth-finger", "regions", "check", "synthesize"];

/// Run `command` on the JSON text `input` and return the JSON answer.
///
/// An error is always printable: its field and reason have their control characters
/// escaped and are cut to [`MAX_FIELD_CHARS`] and [`MAX_REASON_CHARS`] characters.
pub fn run(command: &str, input: &str) -> Result<String> {
    run_unchecked(command, input).map_err(printable_error)
}

/// An error with its field and reason made [`fields::printable`].
fn printable_error(e: Error) -> Error {
    match e {
        Error::InvalidInput { field, reason } => Error::InvalidInput {
            field: fields::printable(&field, MAX_FIELD_CHARS),
            reason: fields::printable(&reason, MAX_REASON_CHARS),
        },
        Error::Solver(reason) => Error::Solver(fields::printable(&reason, MAX_REASON_CHARS)),
    }
}

fn run_unchecked(command: &str, input: &str) -> Result<String> {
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
    let doc = parse::document(input)?;
    let solve: fn(&Value) -> Result<Value> = match command {
        "fourth-finger" => fourth_finger::solve_document,
        "regions" => regions::solve_document,
        "check" => check::solve_document,
        "synthesize" => synthesize::solve_document,
        other => {
            return Err(Error::invalid(
                "command",
                format!(
                    "unknown command {:?}; expected one of {COMMANDS:?}",
                    fields::printable(other, fields::SHOWN_CHARS)
                ),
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
