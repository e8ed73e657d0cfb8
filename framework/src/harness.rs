//! A harness to unit-test one node or one detector with no plant: scripted percepts in,
//! effort, status and events out, over simulated time.

use crate::effort::Effort;
use crate::events::Detector;
use crate::node::{Node, Status, TickContext, TickLog};
use crate::percepts::Percepts;
use crate::time::Nanos;

/// What the node did in one tick.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Tick time.
    pub time_ns: Nanos,
    /// Status the node reported.
    pub status: Status,
    /// Effort it produced.
    pub effort: Effort,
}

/// Drives one node through its life cycle at a fixed control period.
pub struct Harness<N: Node> {
    node: N,
    period_ns: Nanos,
    now_ns: Nanos,
    log: TickLog,
    started: bool,
}

impl<N: Node> Harness<N> {
    /// A harness ticking `node` every `period_ns` (> 0), starting at time 0.
    pub fn new(node: N, period_ns: Nanos) -> Self {
        Harness {
            node,
            period_ns: period_ns.max(1),
            now_ns: 0,
            log: TickLog::default(),
            started: false,
        }
    }

    /// Ticks once with `percepts` (starting the node first if needed), then advances
    /// time by one period.
    pub fn tick(&mut self, percepts: &Percepts) -> Step {
        let mut p = *percepts;
        p.time_ns = self.now_ns;
        self.log.clear();
        let ctx = TickContext {
            now_ns: self.now_ns,
            period_ns: self.period_ns,
            percepts: &p,
            log: &self.log,
        };
        if !self.started {
            self.node.start(&ctx);
            self.started = true;
        }
        let mut effort = Effort::new();
        let status = self.node.tick(&ctx, &mut effort);
        let step = Step {
            time_ns: self.now_ns,
            status,
            effort,
        };
        self.now_ns += self.period_ns;
        step
    }

    /// Ticks `ticks` times; before each tick `script` fills the percepts for that time.
    /// The percepts persist between ticks, so a script only changes what changes.
    pub fn run(&mut self, ticks: usize, mut script: impl FnMut(Nanos, &mut Percepts)) -> Vec<Step> {
        let mut percepts = Percepts::default();
        (0..ticks)
            .map(|_| {
                script(self.now_ns, &mut percepts);
                self.tick(&percepts)
            })
            .collect()
    }

    /// Halts the node (it may be ticked again after, which starts it anew).
    pub fn halt(&mut self) {
        if self.started {
            let p = Percepts::default();
            let ctx = TickContext {
                now_ns: self.now_ns,
                period_ns: self.period_ns,
                percepts: &p,
                log: &self.log,
            };
            self.node.halt(&ctx);
            self.started = false;
        }
    }

    /// The node under test.
    pub fn node(&self) -> &N {
        &self.node
    }

    /// Current time.
    pub fn now_ns(&self) -> Nanos {
        self.now_ns
    }
}

/// Drives one detector over scripted percepts; `reset` is called at time 0.
pub fn run_detector(
    detector: &mut dyn Detector,
    period_ns: Nanos,
    ticks: usize,
    mut script: impl FnMut(Nanos, &mut Percepts) -> Status,
) -> Vec<bool> {
    let log = TickLog::default();
    let mut percepts = Percepts::default();
    let mut fired = Vec::with_capacity(ticks);
    for i in 0..ticks {
        let now_ns = i as Nanos * period_ns;
        let status = script(now_ns, &mut percepts);
        percepts.time_ns = now_ns;
        let ctx = TickContext {
            now_ns,
            period_ns,
            percepts: &percepts,
            log: &log,
        };
        if i == 0 {
            detector.reset(&ctx);
        }
        fired.push(detector.detect(&ctx, status));
    }
    fired
}
