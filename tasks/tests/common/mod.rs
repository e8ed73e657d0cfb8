//! What the `deft` program's integration tests share: running the binary, scratch
//! folders, edited copies of shipped files, and `file:line:col` of a spot in a text.

// Each test binary uses a different subset.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The shipped example task.
pub const EXAMPLE_TASK: &str = include_str!("../../library/reach_and_grasp.task.ron");
/// The shipped example scenario.
pub const EXAMPLE_SCENARIO: &str = include_str!("../../library/reach_and_grasp.scenario.ron");

/// What a run of `deft` gave.
pub struct Output {
    /// Exit code.
    pub code: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

/// Runs `deft` with `args` in the tasks crate's folder, with backtraces on (so a panic
/// would show).
pub fn deft(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_deft"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("deft runs");
    Output {
        code: out
            .status
            .code()
            .expect("deft exits normally, not by a signal"),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Exit 2 with `message` at `location`, and no panic.
pub fn assert_error_at(out: &Output, message: &str, location: &str) {
    assert_eq!(out.code, 2, "exit 2 for bad input; stderr:\n{}", out.stderr);
    assert!(
        out.stderr.contains(message),
        "{message:?} in:\n{}",
        out.stderr
    );
    assert!(
        out.stderr.contains(&format!("--> {location}\n")),
        "location {location} in:\n{}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
}

/// A fresh folder for one test's files.
pub fn scratch(test: &str) -> PathBuf {
    let binary = std::env::current_exe()
        .ok()
        .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_default();
    let dir = std::env::temp_dir().join(format!("deft-{binary}-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `text` with one edit, written to `dir/name`.
pub fn write_edited(dir: &Path, name: &str, text: &str, from: &str, to: &str) -> (PathBuf, String) {
    assert!(text.contains(from), "the text contains {from:?}");
    let text = text.replacen(from, to, 1);
    let path = dir.join(name);
    std::fs::write(&path, &text).unwrap();
    (path, text)
}

/// `path:line:col` of the first occurrence of `needle` in `text` (1-based, chars).
pub fn location_of(path: &Path, text: &str, needle: &str) -> String {
    location_at(path, text, text.find(needle).expect("needle in text"))
}

/// `path:line:col` of the byte `offset` of `text`.
pub fn location_at(path: &Path, text: &str, offset: usize) -> String {
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().unwrap().chars().count() + 1;
    format!("{}:{line}:{col}", path.display())
}
