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
pub mod robust_synthesis;
pub mod synthesize;
pub mod units;

use grasp2d::cancel;
use grasp2d::error::{Error, Result};
use grasp2d::synthesis::progress::{Progress, IGNORED};
use serde_json::Value;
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

/// The row of `command` in the command table ([`commands::TABLE`]), or the error naming an
/// unknown command.
fn solver(command: &str) -> Result<&'static commands::Command> {
    commands::find(command).ok_or_else(|| {
        Error::invalid(
            "command",
            format!(
                "unknown command {:?}; expected one of {COMMANDS:?}",
                fields::printable(command, fields::SHOWN_CHARS)
            ),
        )
    })
}

/// The answer of one problem (`problem` an object, not an array) of `command`, with no answer
/// budget and no cancellation: what [`run_value`] does for each problem, for benchmarks that
/// time the front end and the core without the document's text or Python.
pub fn solve_problem(command: &str, problem: &Value) -> Result<Value> {
    (solver(command)?.solve)(problem, &cancel::NEVER, &IGNORED).map_err(printable_error)
}

/// Where the answers of a document go: the JSON text ([`Answer`]) or the answers themselves
/// ([`Values`]); both refuse a document whose answer text would pass the budget.
trait Sink {
    fn push(&mut self, answer: Value, array: bool) -> Result<()>;
}

/// The problems of a document: each one, with its index when the document is an array, to
/// `each`; the number of problems.
type Problems<'a> =
    dyn FnMut(&mut dyn FnMut(Option<usize>, &Value) -> Result<()>) -> Result<usize> + 'a;
fn run_unchecked(
    command: &str,
    input: &str,
    cancel: &AtomicBool,
    progress: &Progress,
    max_answer_bytes: usize,
) -> Result<String> {
    let (command, recount) = text_command(command, input)?;
    let mut out = Answer {
        limit: max_answer_bytes,
        ..Answer::default()
    };
    solve_problems(
        command,
        &mut |each| parse::each_problem(input, |i, v| each(i, &v)),
        recount,
        cancel,
        progress,
        &mut out,
    )?;
    Ok(out.finish())
}

/// The command of a document given as text, its size checked, and whether its samples are
/// counted before anything is solved (one more reading of the text, only when it mentions
/// them; the solving pass counts again, for a key written with escapes). The document's own
/// errors come before an unknown command's, as they always have.
fn text_command(command: &str, input: &str) -> Result<(&'static commands::Command, bool)> {
    check_size(input)?;
    let command = match solver(command) {
        Ok(command) => command,
        Err(e) => {
            parse::each_problem(input, |_, _| Ok(()))?;
            return Err(e);
        }
    };
    let recount = command.samples.is_some() && input.contains("\"samples\"");
    Ok((command, recount))
}

/// The document refused when its text is above [`MAX_DOCUMENT_BYTES`].
fn check_size(input: &str) -> Result<()> {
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
    Ok(())
}

/// Every problem of a document solved in turn, its answer given to `out`: the one loop of
/// [`run`] and [`run_value`]. `recount`: count the samples of the whole document first (for
/// the commands that count them: [`commands::Command::samples`]).
fn solve_problems(
    command: &commands::Command,
    problems: &mut Problems<'_>,
    recount: bool,
    cancel: &AtomicBool,
    progress: &Progress,
    out: &mut dyn Sink,
) -> Result<()> {
    let within = |index: Option<usize>, e: Error| match index {
        Some(i) => e.within(format!("[{i}]")),
        None => e,
    };
    if let (true, Some(requested)) = (recount, command.samples) {
        let mut samples = 0u64;
        problems(&mut |index, item| {
            samples += requested(item);
            sample_budget(samples).map_err(|e| within(index, e))
        })?;
    }
    let mut samples = 0u64;
    let n = problems(&mut |index, item| {
        cancel::check(cancel)?;
        let within = |e: Error| within(index, e);
        if let Some(requested) = command.samples {
            samples += requested(item);
            sample_budget(samples).map_err(within)?;
        }
        let answer = (command.solve)(item, cancel, progress).map_err(within)?;
        out.push(answer, index.is_some()).map_err(within)
    })?;
    if n == 0 {
        return Err(Error::invalid("document", "is an empty array of problems"));
    }
    Ok(())
}

/// [`run_observed`] for a front end that holds the document as data already (the Python
/// bindings: a dict built by the caller, not text): `document` is one problem, or an array of
/// problems (answered by an array). The same checks, errors and answers as [`run`] on the
/// document's JSON text, without writing or reading any text; the size limit of the text
/// ([`MAX_DOCUMENT_BYTES`]) is the caller's to apply, the answer budget
/// ([`MAX_ANSWER_BYTES`], counted as the text would be) is applied here.
pub fn run_value(
    command: &str,
    document: Value,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Value> {
    run_value_limited(command, document, cancel, progress, MAX_ANSWER_BYTES)
}

/// [`run_value`] with another answer budget than [`MAX_ANSWER_BYTES`] (as [`run_limited`]).
pub fn run_value_limited(
    command: &str,
    document: Value,
    cancel: &AtomicBool,
    progress: &Progress,
    max_answer_bytes: usize,
) -> Result<Value> {
    let command = solver(command).map_err(printable_error)?;
    let recount = command.samples.is_some() && document.is_array();
    let mut problems = |each: &mut dyn FnMut(Option<usize>, &Value) -> Result<()>| match &document {
        Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                each(Some(i), item)?;
            }
            Ok(items.len())
        }
        one => each(None, one).map(|()| 1),
    };
    let mut out = Values::new(max_answer_bytes);
    solve_problems(command, &mut problems, recount, cancel, progress, &mut out)
        .map_err(printable_error)?;
    Ok(out.finish())
}

/// [`run_observed`] with the answers given back as data rather than text (the Python
/// bindings on a JSON text document): the same reading of the text, problem by problem, the
/// same checks, errors and answers.
pub fn run_text_value(
    command: &str,
    input: &str,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Value> {
    let run = || {
        let (command, recount) = text_command(command, input)?;
        let mut out = Values::new(MAX_ANSWER_BYTES);
        solve_problems(
            command,
            &mut |each| parse::each_problem(input, |i, v| each(i, &v)),
            recount,
            cancel,
            progress,
            &mut out,
        )?;
        Ok(out.finish())
    };
    run().map_err(printable_error)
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

/// The bytes the answer text `text` (of `lines` lines) takes in the document's answer: itself
/// alone, or indented as an item of the array; refused beyond `limit` with `written` already.
fn answer_budget(
    written: usize,
    len: usize,
    lines: usize,
    array: bool,
    limit: usize,
) -> Result<usize> {
    let needed = if array { len + 2 * lines + 4 } else { len };
    if written + needed > limit {
        return Err(Error::invalid(
            "document",
            format!(
                "its answer exceeds the limit of {limit} bytes (grasp2d_json::MAX_ANSWER_BYTES) \
                 at this problem; split the document"
            ),
        ));
    }
    Ok(needed)
}

impl Sink for Answer {
    fn push(&mut self, answer: Value, array: bool) -> Result<()> {
        let text =
            serde_json::to_string_pretty(&answer).map_err(|e| Error::Solver(e.to_string()))?;
        drop(answer);
        let lines = text.bytes().filter(|&b| b == b'\n').count() + 1;
        let needed = answer_budget(self.text.len(), text.len(), lines, array, self.limit)?;
        self.array = array;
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
            self.text.push_str(&text);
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
}

impl Answer {
    fn finish(mut self) -> String {
        if self.array {
            self.text.push_str("\n]");
        }
        self.text
    }
}

/// The answers of [`run_value`], with the bytes their text would take counted (an array's
/// answers only: a single answer the other limits allow is always within the budget, see
/// [`MAX_ANSWER_BYTES`]).
struct Values {
    answers: Vec<Value>,
    array: bool,
    text_bytes: usize,
    limit: usize,
}

impl Values {
    fn new(limit: usize) -> Self {
        Values {
            answers: Vec::new(),
            array: false,
            text_bytes: 0,
            limit,
        }
    }

    /// The answer, or the array of answers.
    fn finish(mut self) -> Value {
        if self.array {
            Value::Array(self.answers)
        } else {
            self.answers.pop().unwrap_or(Value::Null)
        }
    }
}

/// A writer that only counts the bytes and lines written.
#[derive(Default)]
struct Count {
    bytes: usize,
    lines: usize,
}

impl std::io::Write for Count {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        self.bytes += bytes.len();
        self.lines += bytes.iter().filter(|&&b| b == b'\n').count();
        Ok(bytes.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Sink for Values {
    fn push(&mut self, answer: Value, array: bool) -> Result<()> {
        self.array = array;
        if array {
            let mut count = Count::default();
            serde_json::to_writer_pretty(&mut count, &answer)
                .map_err(|e| Error::Solver(e.to_string()))?;
            let lines = count.lines + 1;
            answer_budget(self.text_bytes, count.bytes, lines, array, self.limit)?;
            // What `Answer` writes of it: "[\n" or ",\n", the text, two spaces per line.
            self.text_bytes += 2 + count.bytes + 2 * lines;
        }
        self.answers.try_reserve(1).map_err(|_| {
            Error::invalid(
                "document",
                "its answers cannot be allocated; split the document",
            )
        })?;
        self.answers.push(answer);
        Ok(())
    }
}
