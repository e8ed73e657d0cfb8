//! The phase graph's checks before a machine runs: which phases can be entered, and
//! which transitions can never fire because an earlier one waits on the same event.

use std::collections::VecDeque;

/// Which phases can be entered from `start`, following phase transitions and, from any
/// entered phase, the guards (`edges[p]`: the phases `p`'s transitions lead to).
pub fn reachable(start: usize, edges: &[Vec<usize>], guard_targets: &[usize]) -> Vec<bool> {
    let mut seen = vec![false; edges.len()];
    let mut queue = VecDeque::from([start]);
    seen[start] = true;
    for &g in guard_targets {
        if !seen[g] {
            seen[g] = true;
            queue.push_back(g);
        }
    }
    while let Some(p) = queue.pop_front() {
        for &n in &edges[p] {
            if !seen[n] {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    seen
}

/// Where a transition that can never fire is shadowed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shadow {
    /// An earlier transition of the same phase, by index.
    Earlier(usize),
    /// A guard, by index: guards are asked first, so they win.
    Guard(usize),
}

/// For each of a phase's transitions, whether an earlier transition or a guard waits on
/// an equal event and is always taken first (the phase machine takes the first event
/// that fires, guards before the phase's own).
pub fn shadowed<E: PartialEq>(on: &[E], guards: &[E]) -> Vec<Option<Shadow>> {
    on.iter()
        .enumerate()
        .map(|(i, event)| {
            guards
                .iter()
                .position(|g| g == event)
                .map(Shadow::Guard)
                .or_else(|| on[..i].iter().position(|e| e == event).map(Shadow::Earlier))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guards_make_every_phase_they_lead_to_reachable() {
        let edges = vec![vec![1], vec![], vec![]];
        assert_eq!(reachable(0, &edges, &[]), [true, true, false]);
        assert_eq!(reachable(0, &edges, &[2]), [true, true, true]);
    }

    #[test]
    fn an_equal_earlier_event_or_guard_shadows_a_transition() {
        assert_eq!(
            shadowed(&["done", "after", "done"], &[]),
            [None, None, Some(Shadow::Earlier(0))]
        );
        assert_eq!(
            shadowed(&["force", "done"], &["force"]),
            [Some(Shadow::Guard(0)), None]
        );
    }
}
