//! Fuzzing deft's file loaders and runner on stable Rust.
//!
//! * [`generate`]: a structure-aware generator of task, scenario, node-test and
//!   analysis files. It reads the same documentation data `deft list` prints
//!   ([`crate::docs::sections`]): every node, event, plant, part, expectation and metric
//!   the registry lists, with its field names and the syntax of each field's value, so a
//!   kind added to the registry is generated without editing the fuzzer.
//! * [`mutate`]: a mutator of the shipped library files (byte flips, token deletion and
//!   duplication, numbers replaced by extremes, names swapped for other registry names,
//!   deep nesting, huge strings, invalid UTF-8).
//! * [`invariants`]: what must hold for every case: loading never panics and takes
//!   under a second, and every accepted scenario (and node test) runs a few hundred ticks
//!   without a panic and without a non-finite command reaching the plant. Its time
//!   limits are the thread's processor time ([`cpu_time`]), so a busy machine fails no
//!   case.
//!
//! Cases come from a seeded [`rand_chacha::ChaCha8Rng`] rather than `proptest`: a
//! case is a pure function of `(seed, index)` ([`case`]), so a CI run is deterministic,
//! a finding is replayed from its index alone, cases split across threads without
//! coordination, and a ten-million-case run costs no strategy-tree overhead. Shrinking
//! is done by hand: each crash found becomes a named regression test holding its
//! minimal input.

pub mod cpu_time;
pub mod generate;
pub mod invariants;
pub mod mutate;
pub mod values;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub use invariants::{Finding, Harness, Verdict};

/// What kind of file a case is, which decides its file name's suffix and its loader.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `*.task.ron`.
    Task,
    /// `*.scenario.ron`.
    Scenario,
    /// `*.test.ron` (a node test).
    NodeTest,
    /// `*.analysis.ron`.
    Analysis,
}

impl Kind {
    /// The file name suffix a file of this kind carries.
    pub fn suffix(self) -> &'static str {
        match self {
            Kind::Task => ".task.ron",
            Kind::Scenario => ".scenario.ron",
            Kind::NodeTest => ".test.ron",
            Kind::Analysis => ".analysis.ron",
        }
    }

    /// The kind of a file, from its name (`None`: not a deft file).
    pub fn of_path(name: &str) -> Option<Kind> {
        [Kind::Analysis, Kind::NodeTest, Kind::Scenario, Kind::Task]
            .into_iter()
            .find(|k| name.ends_with(k.suffix()))
    }
}

/// One fuzz case: the bytes of a file and where it is written.
#[derive(Clone, Debug)]
pub struct Case {
    /// Its kind.
    pub kind: Kind,
    /// The library directory it is written in (relative, `""` for the top), so that a
    /// scenario's relative task path finds the library's task files.
    pub dir: String,
    /// Its contents (not necessarily UTF-8).
    pub bytes: Vec<u8>,
    /// How it was made, for a finding's report.
    pub origin: String,
}

/// Case `index` of the run seeded `seed`: a generated file for an even index, a mutated
/// library file for an odd one (or a generated one if `library` is empty).
pub fn case(seed: u64, index: u64, library: &[mutate::LibraryFile]) -> Case {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    if index.is_multiple_of(2) || library.is_empty() {
        generate::file(&mut rng)
    } else {
        mutate::mutate(&mut rng, library)
    }
}
