//! `cargo run --release --example run_document -- COMMAND FILE`: one document through
//! `grasp2d_json::run`, the answer on stdout. For measuring time and peak memory of the
//! largest accepted inputs (docs/robustness.md) without Python.
use std::io::Write;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, command, file] = &args[..] else {
        eprintln!("usage: run_document COMMAND FILE");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(file).expect("readable UTF-8 file");
    match grasp2d_json::run(command, &text) {
        Ok(answer) => {
            let mut out = std::io::stdout().lock();
            out.write_all(answer.as_bytes()).expect("stdout");
            out.write_all(b"\n").expect("stdout");
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}
