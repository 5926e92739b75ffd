//! The README's Rust example is `examples/readme.rs`, which cargo builds with the tests: this
//! keeps the two identical, so the example in the README always compiles.

#[test]
fn readme_rust_block_is_the_compiled_example() {
    let readme = include_str!("../../../README.md");
    let example = include_str!("../examples/readme.rs");
    let start = readme
        .find("```rust\n")
        .expect("README.md has a ```rust block")
        + "```rust\n".len();
    let len = readme[start..]
        .find("```")
        .expect("the ```rust block is closed");
    assert_eq!(
        &readme[start..start + len],
        example,
        "README.md's Rust example differs from crates/grasp2d-json/examples/readme.rs"
    );
}
