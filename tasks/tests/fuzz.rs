//! Fuzzing deft's loaders and runner (`deft_tasks::fuzz`): generated and mutated files
//! must never panic, must load in under a second within a memory bound, and accepted
//! scenarios must run without a non-finite command reaching the plant.
//!
//! The CI-sized run is `ci_run_of_100_000_cases_breaks_no_invariant` (about a minute
//! on two cores in the test profile). The long run is ignored by default; its
//! case count comes from `DEFT_FUZZ_CASES` (default 10 million), its first case from
//! `DEFT_FUZZ_FIRST` (default 0, so a long run can be done in slices) and its seed from
//! `DEFT_FUZZ_SEED`; it prints each thread's count every million cases:
//!
//! ```text
//! DEFT_FUZZ_CASES=10000000 cargo test --release -p deft-tasks --test fuzz -- --ignored --nocapture
//! ```
//!
//! Each crash the fuzzer found is a `regression_*` test below holding its minimal input.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::time::Instant;

use deft_tasks::fuzz::invariants::{Limits, MemoryProbe};
use deft_tasks::fuzz::{self, Case, Finding, Harness};

/// Counts, per thread, the bytes allocated and not yet freed, and their peak.
struct Counting;

thread_local! {
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

fn count(delta: isize) {
    let _ = LIVE.try_with(|live| {
        let now = live.get() + delta;
        live.set(now);
        let _ = PEAK.try_with(|peak| peak.set(peak.get().max(now)));
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(layout.size() as isize);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(-(layout.size() as isize));
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(new_size as isize - layout.size() as isize);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn reset_peak() {
    let live = LIVE.with(Cell::get);
    PEAK.with(|p| p.set(live));
}

/// The peak since the last reset, above what was live at the reset... measured from 0:
/// what this thread held at most.
fn peak_bytes() -> usize {
    PEAK.with(Cell::get).max(0) as usize
}

/// The most a case may hold at once: 256 MiB (the input itself is at most 1 MiB).
const MEMORY_LIMIT: usize = 256 << 20;

const PROBE: MemoryProbe = MemoryProbe {
    reset: reset_peak,
    peak: peak_bytes,
    limit: MEMORY_LIMIT,
};

fn library() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("library")
}

/// Where a harness writes its cases: in memory (`/dev/shm`) where the machine has it.
/// Each case is a file write, and on a disk the writes of a long run (hundreds of
/// megabytes) throttle the threads waiting for write-back: the run used 1.15 of 2 cores.
fn scratch_root() -> PathBuf {
    let shm = Path::new("/dev/shm");
    if shm.is_dir() && std::fs::create_dir_all(shm.join("deft-fuzz")).is_ok() {
        shm.join("deft-fuzz")
    } else {
        PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
    }
}

/// A scratch directory that is removed when the run ends.
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn harness(name: &str) -> (Harness, Scratch) {
    let scratch = scratch_root().join(format!("fuzz-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    let harness = Harness::new(&library(), &scratch, Limits::default(), Some(PROBE))
        .expect("scratch library");
    (harness, Scratch(scratch))
}

/// What a run of many cases saw.
#[derive(Default)]
struct Tally {
    cases: u64,
    accepted: u64,
    ran: u64,
    findings: Vec<(u64, String, Finding, Vec<u8>)>,
}

/// Cases a thread takes at once from the shared counter.
const CHUNK: u64 = 64;

/// Checks cases `first..first + count` of `seed` on `threads` threads. Threads take
/// chunks of [`CHUNK`] cases from a shared counter as they finish the last, since cases
/// differ in cost (even cases are generated files, which run more often than mutated
/// ones: a fixed split by index left one of two threads idle for a third of the run);
/// which thread runs a case does not change it. With `progress`, each thread prints its
/// count every million cases, so a long run shows how far it got.
fn fuzz_run(
    name: &str,
    seed: u64,
    (first, count): (u64, u64),
    threads: u64,
    progress: bool,
) -> Tally {
    let end = first + count;
    let next = std::sync::atomic::AtomicU64::new(first);
    let files = fuzz::mutate::library_files(&library()).expect("library");
    let tallies: Vec<Tally> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (files, next) = (&files, &next);
                s.spawn(move || {
                    let (mut h, _scratch) = harness(&format!("{name}-{t}"));
                    let mut tally = Tally::default();
                    let cases = std::iter::from_fn(|| {
                        let start = next.fetch_add(CHUNK, std::sync::atomic::Ordering::Relaxed);
                        (start < end).then(|| start..(start + CHUNK).min(end))
                    });
                    for i in cases.flatten() {
                        let case: Case = fuzz::case(seed, i, files);
                        if std::env::var_os("DEFT_FUZZ_TRACE").is_some() {
                            eprintln!("start {i} {}", case.origin);
                        }
                        let t0 = Instant::now();
                        let verdict = h.check(&case).expect("scratch write");
                        if std::env::var_os("DEFT_FUZZ_SLOW").is_some()
                            && t0.elapsed().as_secs_f64() > 0.05
                        {
                            eprintln!(
                                "slow case {i} {:.3}s ran={} {}",
                                t0.elapsed().as_secs_f64(),
                                verdict.ran,
                                case.origin
                            );
                        }
                        tally.cases += 1;
                        if progress && tally.cases.is_multiple_of(1_000_000) {
                            eprintln!(
                                "thread {t}: {} cases, {} findings, up to case {i}",
                                tally.cases,
                                tally.findings.len()
                            );
                        }
                        tally.accepted += u64::from(verdict.accepted);
                        tally.ran += u64::from(verdict.ran);
                        for f in verdict.findings {
                            if tally.findings.len() < 50 {
                                tally.findings.push((
                                    i,
                                    case.origin.clone(),
                                    f,
                                    case.bytes.clone(),
                                ));
                            }
                        }
                    }
                    tally
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut all = Tally::default();
    for t in tallies {
        all.cases += t.cases;
        all.accepted += t.accepted;
        all.ran += t.ran;
        all.findings.extend(t.findings);
    }
    all.findings.sort_by_key(|f| f.0);
    all
}

fn report(tally: &Tally, elapsed: f64) -> String {
    let mut text = format!(
        "{} cases in {elapsed:.1} s ({:.0}/s): {} accepted, {} run, {} findings",
        tally.cases,
        tally.cases as f64 / elapsed,
        tally.accepted,
        tally.ran,
        tally.findings.len()
    );
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-findings");
    let _ = std::fs::create_dir_all(&dir);
    for (i, origin, f, bytes) in &tally.findings {
        let file = dir.join(format!("case-{i}.ron"));
        let _ = std::fs::write(&file, bytes);
        text += &format!("\ncase {i} ({origin}): {f:?}\n  input: {}", file.display());
    }
    text
}

fn threads() -> u64 {
    std::thread::available_parallelism().map_or(1, |n| n.get() as u64)
}

#[test]
fn ci_run_of_100_000_cases_breaks_no_invariant() {
    let started = Instant::now();
    let tally = fuzz_run("ci", 0xDEF7, (0, 100_000), threads(), false);
    let text = report(&tally, started.elapsed().as_secs_f64());
    eprintln!("{text}");
    assert_eq!(tally.cases, 100_000);
    assert!(tally.findings.is_empty(), "{text}");
    // The run reaches the runner, not only the parser.
    assert!(tally.ran > 100, "{text}");
}

#[test]
#[ignore = "long: DEFT_FUZZ_CASES cases (default 10 million)"]
fn long_run_breaks_no_invariant() {
    let count = std::env::var("DEFT_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000_000);
    let seed = std::env::var("DEFT_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x10_46);
    let first = std::env::var("DEFT_FUZZ_FIRST")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let started = Instant::now();
    let tally = fuzz_run("long", seed, (first, count), threads(), true);
    let text = report(&tally, started.elapsed().as_secs_f64());
    eprintln!("{text}");
    assert!(tally.findings.is_empty(), "{text}");
}

/// Writes `text` as a scenario beside the library's scenarios and loads it.
fn load_scenario_text(name: &str, text: &str) -> Result<(), String> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("regression-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("case.scenario.ron");
    std::fs::write(&path, text).unwrap();
    match deft_tasks::scenario::load_scenario(&path) {
        Ok(_) => Ok(()),
        Err(d) => Err(d.to_string()),
    }
}

/// Found by the fuzzer (a library scenario with `physics_step: 1e-9`): the plant
/// accepted a 1 ns step, and running 3 s of it took 3e9 physics steps, hanging the run.
/// Now a located error at the field.
#[test]
fn regression_a_nanosecond_physics_step_is_a_located_error_not_a_hang() {
    for plant in ["PlanarHand", "Integrator", "FingerRig", "ZebraZero"] {
        let text = format!(
            "Scenario(\n    name: \"s\",\n    plant: {plant}(physics_step: 1e-9),\n    task: Task(name: \"t\", root: Release()),\n    duration: 3.0,\n)"
        );
        let err = load_scenario_text(plant, &text).expect_err(plant);
        assert!(err.contains("shortest physics step"), "{err}");
        assert!(err.contains("case.scenario.ron:3:"), "{err}");
    }
}

/// Found by the fuzzer (a generated scenario, case 17210 of the CI run): an integrator
/// ticked at 0.05 Hz with a huge duration. Its few hundred ticks were six million physics
/// steps, 13.6 s in the test profile; the harness now caps a run at
/// `MAX_PHYSICS_STEPS`, and the case passes every invariant.
#[test]
fn regression_a_plant_ticked_every_20_s_runs_in_bounded_time() {
    let text = r#"Scenario(name: "grasp", plant: Integrator(tool_position: (0.001, 0.01, 3.0), tool_yaw_deg: 1.0, opening: 0.5, max_opening: 0.5, max_grip_speed: 0.01, contact_stiffness: 2.0, control_rate_hz: 0.05, finger_force_resolution: 340282366920938463463374607431768211456), task: Task(name: "grasp", root: StayOnLine(point: (0.001, 45.0, 100.0), direction: (10.0, 1.0, 3.0))), duration: 18446744073709551616, fails_under: [Disturbance, Noise], expect: [])"#;
    let case = Case {
        kind: fuzz::Kind::Scenario,
        dir: String::new(),
        bytes: text.as_bytes().to_vec(),
        origin: "regression".into(),
    };
    let verdict = harness("slow-plant").0.check(&case).expect("scratch write");
    assert!(verdict.accepted && verdict.ran, "{verdict:?}");
    assert!(verdict.findings.is_empty(), "{:?}", verdict.findings);
}

/// Found by the long fuzz run (case 125328 of seed 4166): a finger rig whose stress-rate
/// skin was 5e-324 m thick rang at 7e8 Hz on its foam, and its skin model, stepped at a
/// hundred sub-steps per period, took 200 s for one run. Now a located error at the plant.
#[test]
fn regression_a_skin_too_thin_for_its_foam_is_a_located_error_not_a_hang() {
    let text = "Scenario(\n    name: \"s\",\n    plant: FingerRig(fingertip: StressRateTip, strips: Strips(skin_density: 1e-9, skin_thickness: 5e-324)),\n    task: Task(name: \"t\", root: Measure(what: GraspForce, into: \"f\")),\n    duration: 1.0,\n)";
    let err = load_scenario_text("thin-skin", text).expect_err("refused");
    assert!(err.contains("skin resonance"), "{err}");
    assert!(err.contains("case.scenario.ron:3:"), "{err}");
}

/// Found by the CI-sized run when the Zebra-Zero arrived (case 80462): a Zebra-Zero
/// ticked at 0.2 Hz with a 0.5 s physics step and a floppy disk in a human hand. The
/// world sub-steps its contacts at 0.125 ms whatever the plant's step, so 300 ticks were
/// 12 million sub-steps (25 s). The host's rate is now 10–2000 Hz and the step at most
/// 1 ms (what the arm's drives need anyway); at those bounds the case runs within the
/// harness's limits.
#[test]
fn regression_a_zebra_zero_ticked_at_0_2_hz_is_a_located_error_and_10_hz_runs_in_time() {
    let case_80462 = |rate: &str, step: &str| {
        format!(
            "Scenario(name: \"b\",\n    plant: ZebraZero(arm: Arm(link_friction: (0.0, 0), gear_stiffness: (2.0, 0.005)), control_rate_hz: {rate}, physics_step: {step}, max_angular_speed: 100.0, object: Floppy()),\n    task: Task(name: \"lift\", root: PointToLine(gain: 5e-324, line: (ToolLineStart, EdgeEnd), tolerance: None, rotate: true, max_age: 1000.0)), seed: 2, duration: 4294967296, fails_under: [GripperStall, NanSamples, Latency], plots: [])"
        )
    };
    let err = load_scenario_text("zebra-slow", &case_80462("0.2", "0.0005")).expect_err("rate");
    assert!(err.contains("at least 10 Hz"), "{err}");
    assert!(err.contains("case.scenario.ron:2:"), "{err}");
    let err = load_scenario_text("zebra-step", &case_80462("100.0", "0.5")).expect_err("step");
    assert!(err.contains("at most 0.001"), "{err}");
    let case = Case {
        kind: fuzz::Kind::Scenario,
        dir: String::new(),
        bytes: case_80462("10.0", "0.001").into_bytes(),
        origin: "regression".into(),
    };
    let verdict = harness("zebra-bounds")
        .0
        .check(&case)
        .expect("scratch write");
    assert!(verdict.accepted && verdict.ran, "{verdict:?}");
    assert!(verdict.findings.is_empty(), "{:?}", verdict.findings);
}

/// Found by the long fuzz run (case 80656 of seed 4166): a task whose two stored-value
/// names were 137,632 and 134,878 characters long. Loading it suggested the one for the
/// other ("did you mean"), an edit distance over 1.8e10 character pairs: 205 s. Names
/// longer than any deft knows are no longer compared.
#[test]
fn regression_stored_value_names_of_135_000_characters_load_in_under_a_second() {
    let (a, b) = ("x".repeat(137_632), "x".repeat(134_878));
    let text = format!(
        r#"Task(name: "approach", root: Serial([Measure(what: ToolYaw, into: "{a}"), LineYaw(from: "lift", to: "{b}", into: "approach"), Timeout(seconds: 45.0, node: LineYaw(from: "lift", to: "approach", into: "x"))]))"#
    );
    let case = Case {
        kind: fuzz::Kind::Task,
        dir: String::new(),
        bytes: text.into_bytes(),
        origin: "regression".into(),
    };
    let verdict = harness("long-names").0.check(&case).expect("scratch write");
    assert!(!verdict.accepted, "{verdict:?}");
    assert!(verdict.findings.is_empty(), "{:?}", verdict.findings);
}

/// Found by the long fuzz run (case 443397 of seed 4166): the incipient-slip scenario
/// with its stage started at y = -1e308 m. The task's position error overflowed and the
/// runner stopped a non-finite command. A start beyond the stage's travel is now a
/// located error.
#[test]
fn regression_a_stage_started_beyond_its_travel_is_a_located_error() {
    let text = "Scenario(\n    name: \"s\",\n    plant: FingerRig(start: (0.0015, -1e308)),\n    task: Task(name: \"t\", root: Release()),\n    duration: 1.0,\n)";
    let err = load_scenario_text("stage-start", text).expect_err("refused");
    assert!(err.contains("within the stage's travel"), "{err}");
    assert!(err.contains("case.scenario.ron:3:"), "{err}");
}

/// Found by the long fuzz run (cases 643420 and 662364 of seed 4166): node tests of
/// 200,000 and 450,000 ticks held 380 MB and 840 MB, each tick's record carrying the
/// percepts it saw. Records now leave them out (a trace plays the script again).
#[test]
fn regression_a_node_test_of_450_000_ticks_stays_within_the_memory_bound() {
    let text = r#"NodeTest(name: "a", node: MakeTwoFingerContact(force: 340282366920938463463374607431768211456, gain: 0.005, tolerance: 18446744073709551616), period: 0.0001, duration: 45.0, seed: 3, expect: [])"#;
    let case = Case {
        kind: fuzz::Kind::NodeTest,
        dir: String::new(),
        bytes: text.as_bytes().to_vec(),
        origin: "regression".into(),
    };
    let verdict = harness("long-node-test")
        .0
        .check(&case)
        .expect("scratch write");
    assert!(verdict.accepted && verdict.ran, "{verdict:?}");
    assert!(verdict.findings.is_empty(), "{:?}", verdict.findings);
}

/// Found by the long fuzz run (cases 1401094, 1995988 and 2193058 of seed 4166): node
/// tests of a million ticks held 320–340 MB even without percepts (a tick's record is
/// about 330 bytes). A node test now runs at most 500,000 ticks; more is a located error.
#[test]
fn regression_a_node_test_of_a_million_ticks_is_a_located_error() {
    let text = "NodeTest(\n    name: \"x\",\n    event: Done,\n    period: 0.001,\n    duration: 1000.0,\n    expect: [],\n)";
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("regression-million-ticks");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("case.test.ron");
    std::fs::write(&path, text).unwrap();
    let err = match deft_tasks::node_test::load_node_test(&path) {
        Ok(_) => panic!("a million ticks loaded"),
        Err(d) => d.to_string(),
    };
    assert!(err.contains("more than a node test runs (500000)"), "{err}");
    assert!(err.contains("case.test.ron:5:"), "{err}");
}

/// The harness catches a panic inside a case and reports its message, rather than
/// dying or passing it (the detector the invariants rest on can fail).
#[test]
fn the_panic_detector_catches_a_deliberate_panic() {
    let caught = deft_tasks::fuzz::invariants::guarded(|| -> u32 { panic!("deliberate {}", 42) });
    let message = caught.expect_err("the panic is caught");
    assert!(message.contains("deliberate 42"), "{message}");
    assert!(message.contains("fuzz.rs"), "{message}");
    assert_eq!(deft_tasks::fuzz::invariants::guarded(|| 7), Ok(7));
}

/// The memory probe sees what a case holds at its peak: a 64 MiB buffer held and freed
/// shows as a peak of at least 64 MiB, and a reset starts afresh.
#[test]
fn the_memory_probe_measures_the_peak_of_this_thread() {
    reset_peak();
    let before = peak_bytes();
    let big = vec![1u8; 64 << 20];
    drop(std::hint::black_box(big));
    assert!(peak_bytes() >= before + (64 << 20));
    reset_peak();
    assert!(peak_bytes() < before + (1 << 20));
}

/// Inputs over the size cap (1 MiB) are refused before they are parsed: the memory a
/// load holds is bounded by the cap, not by the file.
#[test]
fn a_file_over_the_size_cap_is_refused_with_an_error() {
    let huge = format!("Scenario(name: \"{}\")", "x".repeat(2 << 20));
    let err = load_scenario_text("huge", &huge).expect_err("too big");
    assert!(
        err.contains("MiB") || err.contains("bytes") || err.contains("large"),
        "{err}"
    );
}

/// Every node, event, plant and expectation the registry lists appears in the
/// generated files: the generator reads the registry, so a new kind is covered.
#[test]
fn the_generator_names_every_kind_the_registry_lists() {
    use deft_tasks::registry::{EventSpec, NodeSpec, PlantChoice};
    let mut text = String::new();
    for i in 0..4000 {
        let case = fuzz::case(1, 2 * i, &[]);
        text += &String::from_utf8_lossy(&case.bytes);
    }
    let kinds = [
        NodeSpec::docs(),
        EventSpec::docs(),
        PlantChoice::docs(),
        deft_tasks::docs::expectations(),
        deft_tasks::docs::metrics(),
    ]
    .concat();
    for item in kinds {
        assert!(text.contains(item.name), "{} is never generated", item.name);
    }
}

/// Found by the fuzzer (a library node test with `period: 18446744073709551615`): the
/// tick bound was checked in seconds, but the run counted in nanoseconds, where the
/// period overflowed to 1 ns; the run then reserved room for 1e9 ticks and the process
/// aborted. Now a located error at `duration`.
#[test]
fn regression_a_period_too_long_for_nanoseconds_is_an_error_not_an_abort() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("regression-period");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("case.test.ron");
    let text = "NodeTest(\n    name: \"t\",\n    node: Release(),\n    period: 18446744073709551615,\n    duration: 1.0,\n    expect: [],\n)";
    std::fs::write(&path, text).unwrap();
    let err = match deft_tasks::node_test::load_node_test(&path) {
        Ok(_) => panic!("accepted"),
        Err(d) => d.to_string(),
    };
    assert!(err.contains("more than a node test runs"), "{err}");
    assert!(err.contains("case.test.ron:5:"), "{err}");
}

/// Found by the fuzzer (a generated integrator with a huge `finger_force_latency`): the
/// sensor channel reserved room for every sample in flight up front, latency / period
/// of them, and the process aborted asking for terabytes. Now the reservation is capped
/// and the scenario loads (and runs: the harness checks both).
#[test]
fn regression_a_latency_of_a_million_periods_does_not_abort_the_load() {
    let text = "Scenario(name: \"s\", plant: Integrator(finger_force_latency: 1e6), task: Task(name: \"t\", root: Release()), duration: 1.0)";
    let (mut h, _scratch) = harness("latency");
    let case = Case {
        kind: fuzz::Kind::Scenario,
        dir: String::new(),
        bytes: text.as_bytes().to_vec(),
        origin: "regression".into(),
    };
    let verdict = h.check(&case).unwrap();
    assert!(verdict.accepted && verdict.ran, "{verdict:?}");
    assert_eq!(verdict.findings, []);
}

/// Checks `text` as a scenario case in the library's top folder.
fn check_scenario_case(name: &str, text: &str) -> deft_tasks::fuzz::Verdict {
    let case = Case {
        kind: fuzz::Kind::Scenario,
        dir: String::new(),
        bytes: text.as_bytes().to_vec(),
        origin: "regression".into(),
    };
    harness(name).0.check(&case).unwrap()
}

/// Found by the fuzzer (generated case 38308 of the CI seed): an integrator tool
/// starting at 1e308 m reached parry's box-box query and tripped its assertion. Now a
/// located error at `tool_position`.
#[test]
fn regression_a_tool_position_of_1e308_is_an_error_not_a_parry_panic() {
    let text = "Scenario(name: \"x\", plant: Integrator(tool_position: (0.0, -0.03, 1e308)), task: Task(name: \"t\", root: Release()), duration: 0.5)";
    let verdict = check_scenario_case("tool-position", text);
    assert_eq!(verdict.findings, []);
    assert!(!verdict.accepted);
    let err = load_scenario_text("tool-position", text).unwrap_err();
    assert!(err.contains("tool_position"), "{err}");
}

/// Found by the fuzzer (generated case 42192): a `StayOnLine` direction with a 1e308
/// component passed the non-zero check, normalised to zero, and the runner stopped the
/// run for a non-finite command. Now a located error at `direction`.
#[test]
fn regression_a_direction_too_long_to_normalise_is_an_error_not_a_nan_command() {
    let text = "Scenario(name: \"b\", plant: Integrator(), task: Task(name: \"t\", root: StayOnLine(point: (0.2, 0.0, 0.0), direction: (0.05, 0.2, -1e308))), duration: 0.5)";
    let verdict = check_scenario_case("direction", text);
    assert_eq!(verdict.findings, []);
    assert!(!verdict.accepted);
    let err = load_scenario_text("direction", text).unwrap_err();
    assert!(err.contains("direction"), "{err}");
}

/// Found by the CI-sized run once the chapter-4 forms arrived (case 74039): the
/// integrator's box placed at x = 1e308 m tripped parry's cuboid–cuboid separation
/// assertion in the start-overlap query (a panic in a debug build). The box's position
/// is now held within 100 m of the base, as the tool's is, at the field.
#[test]
fn regression_a_box_at_1e308_m_is_a_located_error_not_a_parry_panic() {
    let text = "Scenario(\n    name: \"s\",\n    plant: Integrator(\n        object: Box(position: (1e308, 0.0)),\n    ),\n    task: Task(name: \"t\", root: MakeContact(speed: 0.01)),\n    duration: 1.0,\n)";
    let err = load_scenario_text("far-box", text).expect_err("refused");
    assert!(err.contains("`position` must lie within 100 m"), "{err}");
    assert!(err.contains("case.scenario.ron:4:"), "{err}");
}
