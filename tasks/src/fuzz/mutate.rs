//! A mutator of the shipped library files: byte flips, token deletion and duplication,
//! numbers replaced by extremes, names replaced by other registry names, deep nesting,
//! huge strings and invalid UTF-8.

use std::path::Path;

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use super::generate::Catalogue;
use super::values::{EXTREME_NUMBERS, pick};
use super::{Case, Kind};

/// A shipped file to mutate.
#[derive(Clone, Debug)]
pub struct LibraryFile {
    /// Its directory, relative to the library (`""` for the top).
    pub dir: String,
    /// Its kind.
    pub kind: Kind,
    /// Its file name, for a finding's report.
    pub name: String,
    /// Its contents.
    pub bytes: Vec<u8>,
}

/// Every deft file under `library` (`tasks/library`), in a fixed order.
pub fn library_files(library: &Path) -> std::io::Result<Vec<LibraryFile>> {
    let mut found = Vec::new();
    let mut dirs = vec![library.to_owned()];
    while let Some(dir) = dirs.pop() {
        let mut entries: Vec<_> = std::fs::read_dir(&dir)?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<_, _>>()?;
        entries.sort();
        for path in entries {
            if path.is_dir() {
                dirs.push(path);
                continue;
            }
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
            let Some((name, kind)) = name.and_then(|n| Kind::of_path(&n).map(|k| (n, k))) else {
                continue;
            };
            let dir = path
                .parent()
                .and_then(|p| p.strip_prefix(library).ok())
                .map_or(String::new(), |p| p.to_string_lossy().into_owned());
            found.push(LibraryFile {
                dir,
                kind,
                name,
                bytes: std::fs::read(&path)?,
            });
        }
    }
    found.sort_by(|a, b| (&a.dir, &a.name).cmp(&(&b.dir, &b.name)));
    Ok(found)
}

/// The kinds of mutation, one of which is applied one to three times per case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mutation {
    /// Flip one bit of one byte.
    FlipBit,
    /// Delete one token (a word, a number or one punctuation byte).
    DeleteToken,
    /// Write one token twice.
    DuplicateToken,
    /// Replace a number by an extreme one (`1e308`, `NaN`, `-0.0`, ...).
    ExtremeNumber,
    /// Replace a capitalised name by another name the registry knows.
    SwapName,
    /// Insert thousands of opening brackets (`[[[[...`) or nested nodes.
    DeepNesting,
    /// Insert a huge string.
    HugeString,
    /// Insert bytes that are not UTF-8.
    InvalidUtf8,
    /// Cut the file short.
    Truncate,
}

/// Every mutation.
pub const MUTATIONS: &[Mutation] = &[
    Mutation::FlipBit,
    Mutation::DeleteToken,
    Mutation::DuplicateToken,
    Mutation::ExtremeNumber,
    Mutation::ExtremeNumber,
    Mutation::SwapName,
    Mutation::SwapName,
    Mutation::DeepNesting,
    Mutation::HugeString,
    Mutation::InvalidUtf8,
    Mutation::Truncate,
];

/// The token around byte `at`: its start and end.
fn token_at(bytes: &[u8], at: usize) -> (usize, usize) {
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b == b'.' || b == b'-';
    if !word(bytes[at]) {
        return (at, at + 1);
    }
    let start = (0..at)
        .rev()
        .find(|&i| !word(bytes[i]))
        .map_or(0, |i| i + 1);
    let end = (at..bytes.len())
        .find(|&i| !word(bytes[i]))
        .unwrap_or(bytes.len());
    (start, end)
}

/// The starts and ends of every token satisfying `want`.
fn tokens(bytes: &[u8], want: impl Fn(&[u8]) -> bool) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let (start, end) = token_at(bytes, i);
        if want(&bytes[start..end]) {
            found.push((start, end));
        }
        i = end.max(i + 1);
    }
    found
}

/// Replaces `range` of `bytes` by `with`, copying slices (`Vec::splice` moves a
/// megabyte-long insertion byte by byte).
fn replace(bytes: &mut Vec<u8>, range: std::ops::Range<usize>, with: &[u8]) {
    let mut out = Vec::with_capacity(bytes.len() - range.len() + with.len());
    out.extend_from_slice(&bytes[..range.start]);
    out.extend_from_slice(with);
    out.extend_from_slice(&bytes[range.end..]);
    *bytes = out;
}

/// Applies `mutation` to `bytes`.
pub fn apply(rng: &mut ChaCha8Rng, mutation: Mutation, bytes: &mut Vec<u8>) {
    if bytes.is_empty() {
        bytes.extend_from_slice(b"Task(");
    }
    let at = rng.random_range(0..bytes.len());
    match mutation {
        Mutation::FlipBit => bytes[at] ^= 1 << rng.random_range(0..8u32),
        Mutation::DeleteToken => {
            let (start, end) = token_at(bytes, at);
            bytes.drain(start..end);
        }
        Mutation::DuplicateToken => {
            let (start, end) = token_at(bytes, at);
            let token = bytes[start..end].to_vec();
            replace(bytes, end..end, &token);
        }
        Mutation::ExtremeNumber => {
            let numbers = tokens(bytes, |t| t[0].is_ascii_digit() || t.starts_with(b"-"));
            if !numbers.is_empty() {
                let (start, end) = *pick(rng, &numbers);
                let extreme = (*pick(rng, EXTREME_NUMBERS)).as_bytes().to_vec();
                replace(bytes, start..end, &extreme);
            }
        }
        Mutation::SwapName => {
            let names = tokens(bytes, |t| t[0].is_ascii_uppercase());
            if !names.is_empty() {
                let (start, end) = *pick(rng, &names);
                let catalogue = Catalogue::get();
                let mut all: Vec<&str> = catalogue.by_name.keys().copied().collect();
                all.sort_unstable();
                let name = pick(rng, &all).as_bytes().to_vec();
                replace(bytes, start..end, &name);
            }
        }
        Mutation::DeepNesting => {
            let depth = *pick(rng, &[129, 1000, 5000, 50_000]);
            let units: [&[u8]; 4] = [b"[", b"(", b"Serial([", b"Some("];
            let unit = *pick(rng, &units);
            let nest = unit.repeat(depth);
            replace(bytes, at..at, &nest);
        }
        Mutation::HugeString => {
            let len = *pick(rng, &[10_000, 500_000, (1 << 20) + 1]);
            let mut s = vec![b'"'];
            s.extend(std::iter::repeat_n(b'a', len));
            s.push(b'"');
            let (start, end) = token_at(bytes, at);
            replace(bytes, start..end, &s);
        }
        Mutation::InvalidUtf8 => {
            let bads: [&[u8]; 4] = [&[0xff], &[0xc3], &[0xed, 0xa0, 0x80], &[0xf8]];
            let bad = *pick(rng, &bads);
            replace(bytes, at..at, bad);
        }
        Mutation::Truncate => bytes.truncate(at),
    }
}

/// A library file with one to three mutations applied.
pub fn mutate(rng: &mut ChaCha8Rng, library: &[LibraryFile]) -> Case {
    let file = pick(rng, library);
    let mut bytes = file.bytes.clone();
    let mut applied = Vec::new();
    for _ in 0..rng.random_range(1..4u32) {
        let mutation = *pick(rng, MUTATIONS);
        apply(rng, mutation, &mut bytes);
        applied.push(format!("{mutation:?}"));
    }
    Case {
        kind: file.kind,
        dir: file.dir.clone(),
        bytes,
        origin: format!("{}/{} with {}", file.dir, file.name, applied.join(", ")),
    }
}
