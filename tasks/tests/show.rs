//! `deft show` and the diagram library: every shipped task and every scenario's task
//! draws to well-formed SVG and to dot with one box per node and one arrow per
//! transition, parameters as written, outcomes as written, and bad input located.

mod common;

use std::path::{Path, PathBuf};

use common::*;
use deft_framework::form::Seg;
use deft_tasks::build::build_task_counting;
use deft_tasks::diagram::Diagram;
use deft_tasks::load::{Parsed, load};
use deft_tasks::scenario::{check_task, load_scenario};
use deft_tasks::spec::{NodeSpec, ScenarioSpec, TaskSource, TaskSpec};

fn library() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("library")
}

/// Every file under `dir` whose name ends in `suffix`, sorted.
fn files(dir: &Path, suffix: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(files(&path, suffix));
        } else if path.to_string_lossy().ends_with(suffix) {
            out.push(path);
        }
    }
    out.sort();
    out
}

/// Phases and transitions (phase transitions and guards) of every phase machine in a
/// node, from the spec's own types.
fn machine_counts(node: &NodeSpec) -> (usize, usize) {
    let sum = |nodes: &mut dyn Iterator<Item = &NodeSpec>| {
        nodes
            .map(machine_counts)
            .fold((0, 0), |(p, t), (p2, t2)| (p + p2, t + t2))
    };
    match node {
        NodeSpec::Phases(m) => {
            let (p, t) = sum(&mut m.phases.iter().map(|p| &p.run));
            let own: usize = m.phases.iter().map(|p| p.on.len()).sum::<usize>() + m.guards.len();
            (p + m.phases.len(), t + own)
        }
        NodeSpec::Serial(f) => sum(&mut f.0.iter()),
        NodeSpec::Orthogonal(f) => sum(&mut f.0.iter()),
        NodeSpec::Fallback(f) => sum(&mut f.0.iter()),
        NodeSpec::Prioritized(f) => sum(&mut f.levels.iter()),
        NodeSpec::Retry(f) => machine_counts(&f.node),
        NodeSpec::Timeout(f) => machine_counts(&f.node),
        _ => (0, 0),
    }
}

/// A task to draw, what its file says, and how many nodes the task builder built.
struct Case {
    what: String,
    task: TaskSpec,
    diagram: Diagram,
    nodes: usize,
}

fn task_case(path: &Path) -> Case {
    let checked = check_task(path, None).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    Case {
        what: path.display().to_string(),
        diagram: Diagram::read(&checked.task.spec, &checked.task.checker()),
        task: checked.task.spec,
        nodes: checked.nodes,
    }
}

fn scenario_case(path: &Path) -> Case {
    load_scenario(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let scenario: Parsed<ScenarioSpec> = load(path).unwrap();
    match &scenario.spec.task {
        TaskSource::File(file) => task_case(&path.parent().unwrap().join(file)),
        TaskSource::Inline(task) => {
            let mut c = scenario.checker();
            c.push(Seg::Field("task"));
            let diagram = Diagram::read(task, &c);
            let nodes = build_task_counting(task, &mut c, None).1;
            Case {
                what: path.display().to_string(),
                task: (**task).clone(),
                diagram,
                nodes,
            }
        }
    }
}

fn cases() -> Vec<Case> {
    let mut cases: Vec<Case> = files(&library(), ".task.ron")
        .iter()
        .map(|p| task_case(p))
        .collect();
    cases.extend(
        files(&library(), ".scenario.ron")
            .iter()
            .map(|p| scenario_case(p)),
    );
    assert!(
        cases.len() > 30,
        "the shipped tasks and scenarios are found"
    );
    cases
}

/// The `<g>` groups of an SVG whose class is or starts with `class`.
fn groups<'a>(doc: &'a roxmltree::Document, class: &str) -> Vec<roxmltree::Node<'a, 'a>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("g"))
        .filter(|n| {
            n.attribute("class")
                .is_some_and(|c| c.split(' ').next() == Some(class))
        })
        .collect()
}

/// The texts of a group, in order.
fn texts(g: &roxmltree::Node) -> Vec<String> {
    g.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().to_owned())
        .collect()
}

/// Left, top, right, bottom of a group's `rect`.
fn rect(g: &roxmltree::Node) -> [f64; 4] {
    let r = g
        .descendants()
        .find(|n| n.has_tag_name("rect"))
        .expect("a box has a rect");
    let a = |name| r.attribute(name).unwrap().parse::<f64>().unwrap();
    [a("x"), a("y"), a("x") + a("width"), a("y") + a("height")]
}

/// The straight pieces of a transition's path (`M x,y L x,y …`).
fn segments(g: &roxmltree::Node) -> Vec<[(f64, f64); 2]> {
    let d = g
        .descendants()
        .find(|n| n.has_tag_name("path"))
        .and_then(|p| p.attribute("d"))
        .unwrap();
    let points: Vec<(f64, f64)> = d
        .split(' ')
        .map(|p| {
            let (x, y) = p[1..].split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    points.windows(2).map(|w| [w[0], w[1]]).collect()
}

/// Whether an axis-aligned segment passes through the inside of a rectangle.
fn crosses(seg: [(f64, f64); 2], r: [f64; 4]) -> bool {
    let [(x0, y0), (x1, y1)] = seg;
    overlap(
        [
            x0.min(x1),
            y0.min(y1),
            x0.max(x1).max(x0.min(x1) + 0.1),
            y0.max(y1).max(y0.min(y1) + 0.1),
        ],
        r,
    )
}

fn overlap(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

#[test]
fn every_task_draws_one_box_per_node_and_one_arrow_per_transition() {
    for case in cases() {
        let what = &case.what;
        let (phases, transitions) = machine_counts(&case.task.root);
        let svg = case.diagram.svg();
        let doc = roxmltree::Document::parse(&svg)
            .unwrap_or_else(|e| panic!("{what}: the SVG is not well-formed XML: {e}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        for attr in ["width", "height", "viewBox"] {
            assert!(root.attribute(attr).is_some(), "{what}: svg has {attr}");
        }
        assert_eq!(root.attribute("font-family"), Some("sans-serif"));
        assert!(
            !svg.contains("href=\"http") && !svg.contains("<script") && !svg.contains("<style"),
            "{what}: self-contained"
        );

        let nodes = groups(&doc, "node");
        assert_eq!(
            nodes.len(),
            case.nodes,
            "{what}: one box per node the builder built"
        );
        for g in &nodes {
            assert!(
                texts(g).first().is_some_and(|t| !t.is_empty()),
                "{what}: every node box is labelled"
            );
        }
        let phase_boxes = groups(&doc, "phase");
        assert_eq!(phase_boxes.len(), phases, "{what}: one box per phase");
        let arrows = groups(&doc, "transition");
        assert_eq!(
            arrows.len(),
            transitions,
            "{what}: one arrow per transition"
        );
        for a in &arrows {
            let path = a.descendants().find(|n| n.has_tag_name("path")).unwrap();
            assert_eq!(path.attribute("marker-end"), Some("url(#arrow)"));
            assert!(!texts(a)[0].is_empty(), "{what}: every arrow is labelled");
        }
        let outcomes = groups(&doc, "outcome");
        for o in &outcomes {
            let t = &texts(o)[0];
            assert!(
                t == "Succeed" || t == "Fail",
                "{what}: outcome {t} named as written"
            );
        }

        // Readable: no two boxes overlap, nor two transition labels.
        let boxes: Vec<[f64; 4]> = nodes
            .iter()
            .chain(&phase_boxes)
            .chain(&outcomes)
            .map(rect)
            .collect();
        let labels: Vec<[f64; 4]> = arrows.iter().map(rect).collect();
        for set in [&boxes, &labels] {
            for (i, a) in set.iter().enumerate() {
                for b in &set[i + 1..] {
                    assert!(!overlap(*a, *b), "{what}: {a:?} and {b:?} overlap");
                }
            }
        }

        // No arrow runs through another's label.
        for (i, a) in arrows.iter().enumerate() {
            for (j, b) in arrows.iter().enumerate() {
                if i != j {
                    for seg in segments(b) {
                        assert!(
                            !crosses(seg, labels[i]),
                            "{what}: an arrow crosses label {:?}",
                            texts(a)
                        );
                    }
                }
            }
        }

        let dot = case.diagram.dot();
        assert!(dot.starts_with("digraph ") && dot.trim_end().ends_with('}'));
        let declared = |prefix: &str| {
            dot.lines()
                .filter(|l| {
                    let l = l.trim_start();
                    l.strip_prefix(prefix)
                        .is_some_and(|rest| rest.starts_with(|c: char| c.is_ascii_digit()))
                        && l.contains(" [")
                        && !l.contains("->")
                })
                .count()
        };
        assert_eq!(declared("node"), case.nodes, "{what}: dot nodes");
        assert_eq!(declared("phase"), phases, "{what}: dot phases");
        assert_eq!(declared("outcome"), outcomes.len(), "{what}: dot outcomes");
        let edges = dot.lines().filter(|l| l.contains(" -> ")).count();
        let svg_edges = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("edge"))
            .count();
        assert_eq!(edges, svg_edges + transitions, "{what}: dot edges");
        let labelled = dot
            .lines()
            .filter(|l| l.contains(" -> ") && l.contains("label="))
            .count();
        assert_eq!(
            labelled, transitions,
            "{what}: one labelled dot edge per transition"
        );
    }
}

#[test]
fn a_box_shows_its_parameters_as_written() {
    let case = task_case(&library().join("touch_yaw_and_grasp.task.ron"));
    let svg = case.diagram.svg();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let boxes: Vec<Vec<String>> = groups(&doc, "node").iter().map(texts).collect();
    // `MoveTo(target: (-0.008, -0.02, 0.025), gain: 3.0, speed: 0.005, tolerance: 0.0005)`;
    // `planar` is not written and is at its default.
    assert!(
        boxes.contains(
            &[
                "MoveTo",
                "target: (-0.008, -0.02, 0.025)",
                "gain: 3",
                "tolerance: 0.0005",
                "speed: 0.005"
            ]
            .map(String::from)
            .to_vec()
        ),
        "{boxes:?}"
    );
    // `MakeContact(speed: 0.01, threshold: 0.05)`: the threshold is the default.
    assert!(boxes.contains(&["MakeContact", "speed: 0.01"].map(String::from).to_vec()));
    let labels: Vec<String> = groups(&doc, "transition")
        .iter()
        .map(|g| texts(g)[0].clone())
        .collect();
    assert!(labels.contains(&"ForceAbove(limit: 0.05, source: AnyFinger)".to_owned()));
    assert!(labels.contains(&"guard: After(seconds: 30)".to_owned()));
    let outcomes: Vec<String> = groups(&doc, "outcome")
        .iter()
        .map(|g| texts(g)[0].clone())
        .collect();
    assert_eq!(outcomes, ["Fail", "Succeed"]);
    assert!(
        case.diagram
            .dot()
            .contains("label=\"MoveTo\\ltarget: (-0.008, -0.02, 0.025)\\l")
    );
}

#[test]
fn text_is_escaped() {
    let file = deft_tasks::source::SourceFile::from_text(
        "x.task.ron",
        r#"Task(name: "a<b & \"c\"", root: Measure(what: ToolPosition, into: "<&>"))"#,
    );
    let task: Parsed<TaskSpec> = deft_tasks::load::parse(file).unwrap();
    let svg = deft_tasks::diagram::svg(&task.spec);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let all: Vec<&str> = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(all.contains(&"Task a<b & \"c\""), "{all:?}");
    assert!(all.contains(&"into: \"<&>\""), "{all:?}");
    let dot = deft_tasks::diagram::dot(&task.spec);
    assert!(dot.starts_with("digraph \"a<b & \\\"c\\\"\" {"), "{dot}");
    assert!(dot.contains("into: \\\"<&>\\\"\\l"), "{dot}");
}

#[test]
fn show_prints_a_text_tree() {
    let out = deft(&["show", "library/touch_yaw_and_grasp.task.ron"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let expected = "touch-yaw-and-grasp
  Phases  start: \"to_a\"
    phase \"to_a\" (start)
      MoveTo  target: (-0.008, 0, 0.025), gain: 3, tolerance: 0.0005
      on Done -> \"touch_a\"
    phase \"touch_a\"
      MoveTo  target: (-0.008, -0.02, 0.025), gain: 3, tolerance: 0.0005, speed: 0.005
      on ForceAbove(limit: 0.05, source: AnyFinger) -> \"store_a\"
      on Done -> Fail
";
    assert!(out.stdout.starts_with(expected), "{}", out.stdout);
    assert!(out.stdout.contains(
        "    phase \"grasp\"
      Serial
        MakeContact  speed: 0.01
        MakeTwoFingerContact
        IncreaseGraspForce  force: 2.2
      on Done -> \"lift\"
"
    ));
    assert!(out.stdout.ends_with(
        "      on Done -> Succeed
    guard ForceAbove(limit: 8) -> Fail
    guard Stale(sensor: FingerForce, max_age: 0.05) -> Fail
    guard After(seconds: 30) -> Fail
"
    ));
}

#[test]
fn show_writes_svg_and_dot_for_a_scenario() {
    let dir = scratch("writes");
    let (svg, dot) = (dir.join("x.svg"), dir.join("x.dot"));
    let out = deft(&[
        "show",
        "library/reach_and_grasp.scenario.ron",
        "--svg",
        svg.to_str().unwrap(),
        "--dot",
        dot.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    roxmltree::Document::parse(&svg_text).unwrap();
    let task = check_task(&library().join("reach_and_grasp.task.ron"), None).unwrap();
    let diagram = Diagram::read(&task.task.spec, &task.task.checker());
    assert_eq!(svg_text, diagram.svg(), "the scenario's task, drawn");
    assert_eq!(std::fs::read_to_string(&dot).unwrap(), diagram.dot());
}

#[test]
fn show_reports_bad_input_located_with_exit_2() {
    let dir = scratch("bad");
    let (path, text) = write_edited(
        &dir,
        "bad.task.ron",
        EXAMPLE_TASK,
        "MakeContact(",
        "MakeContakt(",
    );
    let out = deft(&["show", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "MakeContakt",
        &location_of(&path, &text, "MakeContakt"),
    );
    assert!(out.stdout.is_empty());

    let (path, _) = write_edited(&dir, "broken.task.ron", EXAMPLE_TASK, "root:", "root: (");
    let out = deft(&[
        "show",
        path.to_str().unwrap(),
        "--svg",
        dir.join("x.svg").to_str().unwrap(),
    ]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains(&format!("--> {}:", path.display())),
        "{}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"));
    assert!(!dir.join("x.svg").exists(), "nothing written for bad input");

    let out = deft(&["show", dir.join("missing.task.ron").to_str().unwrap()]);
    assert_eq!(out.code, 2);
    assert!(out.stderr.contains("missing.task.ron"), "{}", out.stderr);
}

#[test]
fn show_reports_an_unwritable_output_with_exit_2() {
    let dir = scratch("unwritable");
    let target = dir.join("no/such/folder/x.svg");
    let out = deft(&[
        "show",
        "library/reach_and_grasp.task.ron",
        "--svg",
        target.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr
            .contains(&format!("error: cannot write {}", target.display())),
        "{}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"));
}
