//! Where everything of a diagram goes: each subtree is a [`Block`] of shapes in its own
//! coordinates, children side by side under their parent; a phase machine is a frame
//! around its header, its phases in a row (each with its node's subtree below it) and
//! the outcomes after them, with its transitions as arcs above the row on lanes chosen
//! so that no two arcs or labels on one lane overlap.

use super::model::{Machine, Node, Role, Target};

/// Height of one text line of a box's parameters, px.
pub const LINE: f64 = 14.0;
/// Height of a box's title line, px.
pub const TITLE: f64 = 18.0;
/// Inner margin of a box, px.
pub const PAD: f64 = 7.0;
/// Font size of box titles, px.
pub const TITLE_FONT: f64 = 13.0;
/// Font size of parameters and transition labels, px.
pub const TEXT_FONT: f64 = 11.0;

/// Horizontal space between sibling subtrees, px.
const GAP: f64 = 22.0;
/// Vertical space between a box and its children, px.
const DROP: f64 = 34.0;
/// Vertical space between transition lanes, px.
const LANE: f64 = 24.0;
/// Room inside a machine's frame, px.
const FRAME: f64 = 12.0;

/// A conservative width of `text` at `font` px in a sans-serif face (wide enough for
/// the widest common glyphs, so text stays inside its box whichever face renders it).
pub fn text_width(text: &str, font: f64) -> f64 {
    text.chars()
        .map(|c| match c {
            'i' | 'l' | 'j' | 't' | 'f' | 'r' | '.' | ',' | ':' | ';' | '\'' | '(' | ')' | ' ' => {
                0.36
            }
            'm' | 'w' | 'M' | 'W' => 0.9,
            c if c.is_uppercase() => 0.72,
            _ => 0.56,
        })
        .sum::<f64>()
        * font
}

/// What a box stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoxKind {
    /// A tree node, drawn by its role.
    Node(Role),
    /// A phase of a machine; `true` for the start phase.
    Phase(bool),
    /// An outcome of a machine.
    Outcome,
}

/// A shape of the diagram, in the coordinates of the block that holds it.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A labelled box.
    Box {
        /// What it stands for.
        kind: BoxKind,
        /// Left, top, width, height.
        rect: [f64; 4],
        /// Its bold first line.
        title: String,
        /// Its further lines.
        lines: Vec<String>,
    },
    /// A phase machine's frame.
    Frame {
        /// Left, top, width, height.
        rect: [f64; 4],
    },
    /// A line from a parent's box to a child's.
    Edge {
        /// Start and end.
        points: [(f64, f64); 2],
        /// Dotted (a phase to the node it runs) rather than solid.
        dotted: bool,
    },
    /// A transition: a path with an arrowhead and a label.
    Transition {
        /// The path's corners, first to last.
        points: Vec<(f64, f64)>,
        /// The label and the point its text is centred on.
        label: String,
        /// Centre of the label's baseline.
        at: (f64, f64),
        /// A guard (watched in every phase) rather than a phase's own transition.
        guard: bool,
    },
}

impl Item {
    fn shifted(mut self, dx: f64, dy: f64) -> Item {
        let mv = |p: &mut (f64, f64)| {
            p.0 += dx;
            p.1 += dy;
        };
        match &mut self {
            Item::Box { rect, .. } | Item::Frame { rect } => {
                rect[0] += dx;
                rect[1] += dy;
            }
            Item::Edge { points, .. } => points.iter_mut().for_each(mv),
            Item::Transition { points, at, .. } => {
                points.iter_mut().for_each(mv);
                mv(at);
            }
        }
        self
    }
}

/// A laid-out subtree: its shapes, its size, and where its top box's top centre is
/// (where the edge from its parent ends).
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// Its shapes.
    pub items: Vec<Item>,
    /// Width, px.
    pub width: f64,
    /// Height, px.
    pub height: f64,
    /// The x of its top box's centre.
    pub anchor: f64,
}

impl Block {
    fn place(&self, dx: f64, dy: f64, into: &mut Vec<Item>) {
        into.extend(self.items.iter().map(|i| i.clone().shifted(dx, dy)));
    }
}

/// Size of a box with a title and lines.
fn box_size(title: &str, lines: &[String]) -> (f64, f64) {
    let w = lines
        .iter()
        .map(|l| text_width(l, TEXT_FONT))
        .fold(text_width(title, TITLE_FONT), f64::max);
    (w + 2.0 * PAD, TITLE + LINE * lines.len() as f64 + PAD)
}

/// Lays out `node` and everything below it.
pub fn layout(node: &Node) -> Block {
    match &node.machine {
        Some(m) => machine(node, m),
        None => tree(node),
    }
}

/// A box with its children side by side below it.
fn tree(node: &Node) -> Block {
    let (bw, bh) = box_size(&node.kind, &node.params);
    let kids: Vec<Block> = node.children.iter().map(layout).collect();
    let kids_width =
        kids.iter().map(|k| k.width).sum::<f64>() + GAP * kids.len().saturating_sub(1) as f64;
    let width = bw.max(kids_width);
    let mut items = Vec::new();
    let top = (width / 2.0, 0.0);
    items.push(Item::Box {
        kind: BoxKind::Node(node.role),
        rect: [top.0 - bw / 2.0, 0.0, bw, bh],
        title: node.kind.clone(),
        lines: node.params.clone(),
    });
    let mut x = (width - kids_width) / 2.0;
    let y = bh + DROP;
    let mut height = bh;
    for k in &kids {
        items.push(Item::Edge {
            points: [(top.0, bh), (x + k.anchor, y)],
            dotted: false,
        });
        k.place(x, y, &mut items);
        height = height.max(y + k.height);
        x += k.width + GAP;
    }
    Block {
        items,
        width,
        height,
        anchor: top.0,
    }
}

/// One column of a machine's row: a phase with its subtree, or an outcome.
struct Column {
    title: String,
    kind: BoxKind,
    box_size: (f64, f64),
    below: Option<Block>,
    width: f64,
}

/// A transition to draw: from a column (or the header) to a column.
struct Arc {
    from: Option<usize>,
    to: usize,
    label: String,
}

/// A phase machine: its frame, header, arcs, and row of phases and outcomes.
fn machine(node: &Node, m: &Machine) -> Block {
    let mut outcomes: Vec<String> = Vec::new();
    let mut arcs = Vec::new();
    let column_of = |t: &Target, outcomes: &mut Vec<String>| match t {
        Target::Phase(name) => m
            .phases
            .iter()
            .position(|p| &p.name == name)
            .unwrap_or_else(|| outcome_index(outcomes, name, m.phases.len())),
        Target::Outcome(o) => outcome_index(outcomes, o, m.phases.len()),
    };
    for (i, p) in m.phases.iter().enumerate() {
        for t in &p.on {
            let to = column_of(&t.target, &mut outcomes);
            arcs.push(Arc {
                from: Some(i),
                to,
                label: t.event.clone(),
            });
        }
    }
    for t in &m.guards {
        let to = column_of(&t.target, &mut outcomes);
        arcs.push(Arc {
            from: None,
            to,
            label: format!("guard: {}", t.event),
        });
    }

    let mut columns: Vec<Column> = m
        .phases
        .iter()
        .map(|p| {
            let title = p.name.clone();
            let lines = if p.start {
                vec!["start".to_owned()]
            } else {
                Vec::new()
            };
            let size = box_size(&title, &lines);
            let below = layout(&p.run);
            Column {
                width: size.0.max(below.width),
                title,
                kind: BoxKind::Phase(p.start),
                box_size: size,
                below: Some(below),
            }
        })
        .collect();
    columns.extend(outcomes.iter().map(|o| {
        let size = box_size(o, &[]);
        Column {
            title: o.clone(),
            kind: BoxKind::Outcome,
            box_size: (size.0 + 10.0, size.1),
            below: None,
            width: size.0 + 10.0,
        }
    }));

    // Column lefts, with room between neighbours for the labels of arcs that join them.
    let mut lefts = Vec::with_capacity(columns.len());
    let mut x = FRAME;
    for (i, c) in columns.iter().enumerate() {
        if i > 0 {
            x += GAP * 1.5;
        }
        lefts.push(x);
        x += c.width;
    }
    let row_width = x - FRAME;
    let centre = |i: usize| lefts[i] + columns[i].width / 2.0;

    // Ports: each column's box top is shared by the arc ends that touch it, spread
    // evenly over its middle. Ends are nested as in an arc diagram: those leading left
    // before those leading right, and the longer an arc the nearer the box's centre its
    // end, so a long arc (on a high lane) rises outside the shorter ones and not
    // through their labels.
    let row_centre = FRAME + row_width / 2.0;
    let mut touching: Vec<Vec<(usize, bool)>> = vec![Vec::new(); columns.len()];
    for (a, arc) in arcs.iter().enumerate() {
        if let Some(f) = arc.from {
            touching[f].push((a, false));
        }
        touching[arc.to].push((a, true));
    }
    for (col, ends) in touching.iter_mut().enumerate() {
        let here = centre(col);
        let key = |&(a, is_to): &(usize, bool)| {
            let arc: &Arc = &arcs[a];
            let other = match (is_to, arc.from) {
                (true, Some(f)) => centre(f),
                (true, None) => row_centre,
                (false, _) => centre(arc.to),
            };
            let span = (other - here).abs();
            if other > here { (1, -span) } else { (0, span) }
        };
        ends.sort_by(|a, b| {
            key(a)
                .partial_cmp(&key(b))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
    }
    let port = |col: usize, end: (usize, bool)| -> f64 {
        let k = touching[col].len() as f64;
        let idx = touching[col].iter().position(|&e| e == end).unwrap_or(0) as f64;
        let w = columns[col].box_size.0 * 0.8;
        centre(col) - w / 2.0 + w * (idx + 0.5) / k
    };

    let (hw, hh) = box_size(&node.kind, &node.params);
    // Guards leave from the header's bottom, spread under it.
    let guard_count = arcs.iter().filter(|a| a.from.is_none()).count();
    let mut guard_seen = 0;
    struct Placed {
        x0: f64,
        x1: f64,
        lo: f64,
        hi: f64,
        label_w: f64,
        guard: bool,
    }
    let mut placed: Vec<Placed> = Vec::new();
    for (a, arc) in arcs.iter().enumerate() {
        let x1 = port(arc.to, (a, true));
        let x0 = match arc.from {
            Some(f) => port(f, (a, false)),
            None => {
                guard_seen += 1;
                let span = hw * 0.6;
                row_centre - span / 2.0 + span * (guard_seen as f64 - 0.5) / guard_count as f64
            }
        };
        let label_w = text_width(&arc.label, TEXT_FONT) + 8.0;
        let mid = (x0 + x1) / 2.0;
        placed.push(Placed {
            x0,
            x1,
            lo: x0.min(x1).min(mid - label_w / 2.0) - 6.0,
            hi: x0.max(x1).max(mid + label_w / 2.0) + 6.0,
            label_w,
            guard: arc.from.is_none(),
        });
    }
    // Lanes: short arcs nearest the row; guards above every phase transition (they come
    // down from the header). An arc takes the lowest lane where it overlaps nothing.
    let mut order: Vec<usize> = (0..placed.len()).collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (&placed[a], &placed[b]);
        (pa.guard, pa.hi - pa.lo)
            .partial_cmp(&(pb.guard, pb.hi - pb.lo))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut lanes: Vec<Vec<usize>> = Vec::new();
    let mut lane_of = vec![0; placed.len()];
    let phase_lanes = |lanes: &Vec<Vec<usize>>, placed: &Vec<Placed>| {
        lanes
            .iter()
            .filter(|l| l.iter().any(|&a| !placed[a].guard))
            .count()
    };
    for &a in &order {
        let first = if placed[a].guard {
            phase_lanes(&lanes, &placed)
        } else {
            0
        };
        let lane = (first..)
            .find(|&l| {
                lanes.get(l).is_none_or(|members: &Vec<usize>| {
                    members
                        .iter()
                        .all(|&b| placed[b].hi <= placed[a].lo || placed[a].hi <= placed[b].lo)
                })
            })
            .unwrap_or(first);
        if lanes.len() <= lane {
            lanes.resize(lane + 1, Vec::new());
        }
        lanes[lane].push(a);
        lane_of[a] = lane;
    }

    // A label slides along its lane, off the verticals of higher arcs that pass through
    // it, and clear of the room the lane's other arcs keep.
    let label_x: Vec<f64> = (0..placed.len())
        .map(|a| {
            let p = &placed[a];
            let half = p.label_w / 2.0 + 3.0;
            let crossing: Vec<f64> = (0..placed.len())
                .filter(|&b| lane_of[b] > lane_of[a])
                .flat_map(|b| {
                    // A guard's first vertical comes down from the header, above every
                    // phase transition's lane.
                    let from = (!placed[b].guard).then_some(placed[b].x0);
                    from.into_iter().chain([placed[b].x1])
                })
                .collect();
            let neighbours: Vec<(f64, f64)> = lanes[lane_of[a]]
                .iter()
                .filter(|&&b| b != a)
                .map(|&b| (placed[b].lo, placed[b].hi))
                .collect();
            let mid = (p.x0 + p.x1) / 2.0;
            let fits = |c: f64| {
                c - half >= 0.0
                    && c + half <= row_width + 2.0 * FRAME
                    && neighbours
                        .iter()
                        .all(|&(lo, hi)| c + half <= lo || hi <= c - half)
                    && crossing.iter().all(|&x| (x - c).abs() >= half)
            };
            // A pixel clear of the vertical, so rounding cannot put it back on.
            let candidates = crossing
                .iter()
                .flat_map(|&x| [x - half - 1.0, x + half + 1.0]);
            std::iter::once(mid)
                .chain(candidates)
                .filter(|&c| fits(c))
                .min_by(|a, b| {
                    (a - mid)
                        .abs()
                        .partial_cmp(&(b - mid).abs())
                        .unwrap_or(std::cmp::Ordering::Equal)
                })
                .unwrap_or(mid)
        })
        .collect();

    let arc_room = LANE * lanes.len() as f64 + LANE / 2.0;
    let header_top = FRAME;
    let row_top = header_top + hh + arc_room + DROP / 2.0;
    let tallest = columns
        .iter()
        .map(|c| c.box_size.1 + c.below.as_ref().map_or(0.0, |b| DROP + b.height))
        .fold(0.0, f64::max);
    let width = (row_width.max(hw)) + 2.0 * FRAME;
    let height = row_top + tallest + FRAME;
    let mut items = vec![Item::Frame {
        rect: [0.0, 0.0, width, height],
    }];
    let header_x = width / 2.0;
    items.push(Item::Box {
        kind: BoxKind::Node(Role::Machine),
        rect: [header_x - hw / 2.0, header_top, hw, hh],
        title: node.kind.clone(),
        lines: node.params.clone(),
    });
    let dx = (width - 2.0 * FRAME - row_width) / 2.0;
    for (i, c) in columns.iter().enumerate() {
        let cx = centre(i) + dx;
        let (bw, bh) = c.box_size;
        items.push(Item::Box {
            kind: c.kind,
            rect: [cx - bw / 2.0, row_top, bw, bh],
            title: c.title.clone(),
            lines: match c.kind {
                BoxKind::Phase(true) => vec!["start".to_owned()],
                _ => Vec::new(),
            },
        });
        if let Some(b) = &c.below {
            let bx = cx - b.width / 2.0;
            let by = row_top + bh + DROP;
            items.push(Item::Edge {
                points: [(cx, row_top + bh), (bx + b.anchor, by)],
                dotted: true,
            });
            b.place(bx, by, &mut items);
        }
    }
    for (a, arc) in arcs.iter().enumerate() {
        let p = &placed[a];
        let lane_y = row_top - LANE * (lane_of[a] as f64 + 1.0);
        let start_y = if arc.from.is_some() {
            row_top
        } else {
            header_top + hh
        };
        let (x0, x1) = (p.x0 + dx, p.x1 + dx);
        let points = vec![(x0, start_y), (x0, lane_y), (x1, lane_y), (x1, row_top)];
        items.push(Item::Transition {
            points,
            label: arc.label.clone(),
            at: (label_x[a] + dx, lane_y - 4.0),
            guard: arc.from.is_none(),
        });
    }
    Block {
        items,
        width,
        height,
        anchor: header_x,
    }
}

/// The column of outcome `name`, added after the phases the first time it is named.
fn outcome_index(outcomes: &mut Vec<String>, name: &str, phases: usize) -> usize {
    match outcomes.iter().position(|o| o == name) {
        Some(i) => phases + i,
        None => {
            outcomes.push(name.to_owned());
            phases + outcomes.len() - 1
        }
    }
}
