//! The command table: every command that takes a document, in one row each — its name, its
//! one-line summary, the file that answers it and what is counted over the whole document
//! before any problem is solved. [`crate::run`] dispatches through it and [`COMMANDS`] lists
//! its names (the CLI's, the bindings' and the playground's), so a new command is its own
//! file and one row here.

use crate::{check, fourth_finger, polygon, regions, synthesize};
use grasp2d::error::Result;
use grasp2d::synthesis::progress::Progress;
use serde_json::Value;
use std::sync::atomic::AtomicBool;

/// One problem of a document to its answer; the cancellation flag and the progress record
/// are there for the commands that use them.
pub type Solve = fn(&Value, &AtomicBool, &Progress) -> Result<Value>;

/// A command of the front end.
#[derive(Debug, Clone, Copy)]
pub struct Command {
    /// Its name, as the CLI spells it (`grasp2d NAME FILE`).
    pub name: &'static str,
    /// What it answers, in one line (the CLI's help).
    pub summary: &'static str,
    /// One problem to its answer.
    pub solve: Solve,
    /// The profile points a problem asks for, held to
    /// [`fourth_finger::MAX_DOCUMENT_SAMPLES`] over the document before anything is solved;
    /// `None` for the commands without profiles.
    pub samples: Option<fn(&Value) -> u64>,
}

/// Every command, in the order the CLI lists them.
pub const TABLE: [Command; 5] = [
    Command {
        name: "fourth-finger",
        summary: "optimal position of a fourth frictionless finger (paper 000)",
        solve: |v, _, _| fourth_finger::solve_document(v),
        samples: Some(fourth_finger::requested_samples),
    },
    Command {
        name: "regions",
        summary: "maximal force-closure independent regions of friction contacts (paper 001)",
        solve: |v, cancel, _| regions::solve_document_cancellable(v, cancel),
        samples: None,
    },
    Command {
        name: "check",
        summary: "force-closure test and Ferrari-Canny quality of a grasp",
        solve: |v, _, _| check::solve_document(v),
        samples: None,
    },
    Command {
        name: "polygon",
        summary: "import and clean a polygon: its edges, normals, centre of mass and area",
        solve: |v, _, _| polygon::solve_document(v),
        samples: None,
    },
    Command {
        name: "synthesize",
        summary: "the certified best grasp of a polygon: 2-4 fingers, with or without friction",
        solve: synthesize::solve_document_observed,
        samples: None,
    },
];

/// The names of [`TABLE`]'s commands, in its order.
pub const COMMANDS: &[&str] = &names();

const fn names() -> [&'static str; TABLE.len()] {
    let mut out = [""; TABLE.len()];
    let mut i = 0;
    while i < TABLE.len() {
        out[i] = TABLE[i].name;
        i += 1;
    }
    out
}

/// The row of the command named `name`.
pub fn find(name: &str) -> Option<&'static Command> {
    TABLE.iter().find(|c| c.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_table_s_and_distinct() {
        assert_eq!(COMMANDS.len(), TABLE.len());
        for (i, c) in TABLE.iter().enumerate() {
            assert_eq!(COMMANDS[i], c.name);
            assert_eq!(find(c.name).map(|f| f.name), Some(c.name));
            assert!(TABLE[..i].iter().all(|d| d.name != c.name), "{}", c.name);
            assert!(!c.summary.is_empty());
        }
        assert!(find("fourth_finger").is_none());
    }
}
