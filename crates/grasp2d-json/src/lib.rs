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
pub mod commands;
pub mod contacts;
pub mod fields;
pub mod fourth_finger;
pub mod gripper;
pub mod outline;
pub mod parse;
pub mod polygon;
pub mod regions;
pub mod robust;
pub mod synthesize;
pub mod units;

use grasp2d::cancel;
use grasp2d::error::{Error, Result};
use grasp2d::synthesis::progress::{Progress, IGNORED};
use std::sync::atomic::AtomicBool;

/// Longest field path of an error, in characters (each key in it is already cut to
/// [`fields::SHOWN_CHARS`]); longer ones end in `…`.
pub const MAX_FIELD_CHARS: usize = 300;

/// Longest reason of an error, in characters; longer ones end in `…`.
pub const MAX_REASON_CHARS: usize = 500;

/// Largest document accepted, in bytes (documented in the README).
pub const MAX_DOCUMENT_BYTES: usize = 64 * 1024 * 1024;

pub use commands::COMMANDS;

/// Largest answer written, in bytes (issue 8, item 4): an array's answers are written one by
/// one into the answer text (each problem's `Value` dropped once written) and the document
/// is refused, naming the problem that crosses the limit, rather than growing without bound.
/// Every single answer the other limits allow is below it: a document of
/// [`fourth_finger::MAX_DOCUMENT_SAMPLES`] profile points (about 200 MB), one `regions`
/// problem at [`grasp2d::regions::MAX_GRASPS`] with 64 contacts (about 60 MB). Arrays are
/// what it bounds: a 64 MiB array of small fourth-finger problems answers with about 640 MB
/// and is refused at its problem 217 709 (split it: the answers are independent); an array
/// of `regions` problems near the grasp limit, after about ten of them (a minute of work).
pub const MAX_ANSWER_BYTES: usize = 256 * 1024 * 1024;

/// Run `command` on the JSON text `input` and return the JSON answer.
///
/// An error is always printable: its field and reason have their control characters
/// escaped and are cut to [`MAX_FIELD_CHARS`] and [`MAX_REASON_CHARS`] characters.
pub fn run(command: &str, input: &str) -> Result<String> {
    run_cancellable(command, input, &grasp2d::cancel::NEVER)
}

/// [`run`], stopping with [`Error::Interrupted`] once `cancel` is set ([`grasp2d::cancel`]):
/// it is polled between the problems of an array and between the grasps of `regions`. The
/// Python bindings set it on Ctrl-C.
pub fn run_cancellable(command: &str, input: &str, cancel: &AtomicBool) -> Result<String> {
    run_limited(command, input, cancel, MAX_ANSWER_BYTES)
}

/// [`run_cancellable`], writing the state of a `synthesize` search to `progress` as it runs
/// ([`grasp2d::synthesis::progress`]: boxes, lower and upper bound, seconds), for a progress
/// bar read from another thread. The other commands leave it untouched.
pub fn run_observed(
    command: &str,
    input: &str,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<String> {
    run_unchecked(command, input, cancel, progress, MAX_ANSWER_BYTES).map_err(printable_error)
}

/// [`run_cancellable`] with another answer budget than [`MAX_ANSWER_BYTES`] (for an embedder
/// with less memory to spare, and the tests).
pub fn run_limited(
    command: &str,
    input: &str,
    cancel: &AtomicBool,
    max_answer_bytes: usize,
) -> Result<String> {
    run_unchecked(command, input, cancel, &IGNORED, max_answer_bytes).map_err(printable_error)
}

/// An error with its field and reason made [`fields::printable`].
fn printable_error(e: Error) -> Error {
    match e {
        Error::InvalidInput { field, reason } => Error::InvalidInput {
            field: fields::printable(&field, MAX_FIELD_CHARS),
            reason: fields::printable(&reason, MAX_REASON_CHARS),
        },
        Error::Solver(reason) => Error::Solver(fields::printable(&reason, MAX_REASON_CHARS)),
        Error::Interrupted => Error::Interrupted,
    }
}

fn run_unchecked(
    command: &str,
    input: &str,
    cancel: &AtomicBool,
    progress: &Progress,
    max_answer_bytes: usize,
) -> Result<String> {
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
    let Some(command) = commands::find(command) else {
        // The document's own errors come first, as they always have.
        parse::each_problem(input, |_, _| Ok(()))?;
        return Err(Error::invalid(
            "command",
            format!(
                "unknown command {:?}; expected one of {COMMANDS:?}",
                fields::printable(command, fields::SHOWN_CHARS)
            ),
        ));
    };
    let within = |index: Option<usize>, e: Error| match index {
        Some(i) => e.within(format!("[{i}]")),
        None => e,
    };
    // The samples of the whole document are counted before anything is solved (one more
    // reading of the text, only when it mentions them); the solving pass counts again, for
    // a key written with escapes.
    if let Some(requested) = command.samples {
        if input.contains("\"samples\"") {
            let mut samples = 0u64;
            parse::each_problem(input, |index, item| {
                samples += requested(&item);
                sample_budget(samples).map_err(|e| within(index, e))
            })?;
        }
    }
    let mut out = Answer {
        limit: max_answer_bytes,
        ..Answer::default()
    };
    let mut samples = 0u64;
    let n = parse::each_problem(input, |index, item| {
        cancel::check(cancel)?;
        let within = |e: Error| within(index, e);
        if let Some(requested) = command.samples {
            samples += requested(&item);
            sample_budget(samples).map_err(within)?;
        }
        let answer = (command.solve)(&item, cancel, progress).map_err(within)?;
        drop(item);
        let text =
            serde_json::to_string_pretty(&answer).map_err(|e| Error::Solver(e.to_string()))?;
        drop(answer);
        out.push(&text, index.is_some()).map_err(within)
    })?;
    if n == 0 {
        return Err(Error::invalid("document", "is an empty array of problems"));
    }
    Ok(out.finish())
}

/// The running total of `samples` of a fourth-finger document within
/// [`fourth_finger::MAX_DOCUMENT_SAMPLES`]; the error names the problem that crosses it
/// (before it is solved).
fn sample_budget(total: u64) -> Result<()> {
    if total > fourth_finger::MAX_DOCUMENT_SAMPLES {
        return Err(Error::invalid(
            "samples",
            format!(
                "brings the document's profile points to {total}, above the limit of {} per \
                 document (grasp2d_json::fourth_finger::MAX_DOCUMENT_SAMPLES); ask for fewer \
                 samples or split the document",
                fourth_finger::MAX_DOCUMENT_SAMPLES
            ),
        ));
    }
    Ok(())
}

/// The answer text, written problem by problem, as `serde_json::to_string_pretty` would
/// write the whole array (each answer indented by two spaces), within [`MAX_ANSWER_BYTES`].
#[derive(Default)]
struct Answer {
    text: String,
    array: bool,
    limit: usize,
}

impl Answer {
    fn push(&mut self, text: &str, array: bool) -> Result<()> {
        let lines = text.bytes().filter(|&b| b == b'\n').count() + 1;
        let needed = if array {
            text.len() + 2 * lines + 4
        } else {
            text.len()
        };
        self.array = array;
        if self.text.len() + needed > self.limit {
            return Err(Error::invalid(
                "document",
                format!(
                    "its answer exceeds the limit of {} bytes (grasp2d_json::MAX_ANSWER_BYTES) \
                     at this problem; split the document",
                    self.limit
                ),
            ));
        }
        self.text.try_reserve(needed).map_err(|_| {
            Error::invalid(
                "document",
                format!(
                    "its answer of more than {} bytes cannot be allocated; split the document",
                    self.text.len() + needed
                ),
            )
        })?;
        if !array {
            self.text.push_str(text);
            return Ok(());
        }
        self.text
            .push_str(if self.text.is_empty() { "[\n" } else { ",\n" });
        for (n, line) in text.split('\n').enumerate() {
            if n > 0 {
                self.text.push('\n');
            }
            self.text.push_str("  ");
            self.text.push_str(line);
        }
        Ok(())
    }

    fn finish(mut self) -> String {
        if self.array {
            self.text.push_str("\n]");
        }
        self.text
    }
}
