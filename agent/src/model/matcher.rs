//! Minimum-cost bipartite matching for DETR's set loss: every ground-truth
//! box gets the one query that predicts it best, no query twice.

/// Assigns every row to a distinct column so that the summed cost is
/// smallest (rows <= cols). `cost` is row-major `rows x cols`; the result
/// holds each row's column. Non-finite costs count as very large.
///
/// The Hungarian method in its shortest-augmenting-path form (Kuhn-Munkres
/// with potentials), O(rows^2 * cols): 16 boxes against 100 queries is a
/// few microseconds.
pub fn assign(cost: &[f64], rows: usize, cols: usize) -> Vec<usize> {
    assert!(
        rows <= cols,
        "{rows} rows cannot be matched to {cols} columns"
    );
    assert_eq!(cost.len(), rows * cols, "cost is not {rows} x {cols}");
    const LARGE: f64 = 1e12;
    let at = |r: usize, c: usize| {
        let v = cost[r * cols + c];
        if v.is_finite() { v } else { LARGE }
    };
    // 1-based rows and columns; column 0 is the augmenting path's root.
    let mut u = vec![0.0; rows + 1];
    let mut v = vec![0.0; cols + 1];
    let mut owner = vec![0usize; cols + 1]; // owner[c]: the row matched to column c (0: none)
    let mut way = vec![0usize; cols + 1];
    for row in 1..=rows {
        owner[0] = row;
        let mut col0 = 0;
        let mut min_slack = vec![f64::INFINITY; cols + 1];
        let mut used = vec![false; cols + 1];
        loop {
            used[col0] = true;
            let r0 = owner[col0];
            let (mut delta, mut col1) = (f64::INFINITY, 0);
            for c in 1..=cols {
                if used[c] {
                    continue;
                }
                let slack = at(r0 - 1, c - 1) - u[r0] - v[c];
                if slack < min_slack[c] {
                    min_slack[c] = slack;
                    way[c] = col0;
                }
                if min_slack[c] < delta {
                    delta = min_slack[c];
                    col1 = c;
                }
            }
            for c in 0..=cols {
                if used[c] {
                    u[owner[c]] += delta;
                    v[c] -= delta;
                } else {
                    min_slack[c] -= delta;
                }
            }
            col0 = col1;
            if owner[col0] == 0 {
                break;
            }
        }
        // Flip the augmenting path.
        while col0 != 0 {
            let prev = way[col0];
            owner[col0] = owner[prev];
            col0 = prev;
        }
    }
    let mut assignment = vec![0; rows];
    for c in 1..=cols {
        if owner[c] != 0 {
            assignment[owner[c] - 1] = c - 1;
        }
    }
    assignment
}

#[cfg(test)]
mod tests {
    use super::*;

    fn total(cost: &[f64], cols: usize, a: &[usize]) -> f64 {
        a.iter().enumerate().map(|(r, &c)| cost[r * cols + c]).sum()
    }

    /// The smallest total over every injective row -> column map.
    fn brute_force(cost: &[f64], rows: usize, cols: usize) -> f64 {
        fn go(cost: &[f64], rows: usize, cols: usize, r: usize, used: &mut [bool]) -> f64 {
            if r == rows {
                return 0.0;
            }
            let mut best = f64::INFINITY;
            for c in 0..cols {
                if !used[c] {
                    used[c] = true;
                    best = best.min(cost[r * cols + c] + go(cost, rows, cols, r + 1, used));
                    used[c] = false;
                }
            }
            best
        }
        go(cost, rows, cols, 0, &mut vec![false; cols])
    }

    #[test]
    fn a_hand_made_case_takes_the_cheap_diagonal() {
        // Greedy by row would take column 0 for row 0 (cost 1) and then pay 10.
        let cost = [1.0, 2.0, 9.0, 1.5, 10.0, 9.0];
        let a = assign(&cost, 2, 3);
        assert_eq!(a, vec![1, 0]);
        assert_eq!(total(&cost, 3, &a), 3.5);
    }

    #[test]
    fn matches_brute_force_on_random_rectangles() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 1000) as f64 / 100.0 - 3.0
        };
        for rows in 1..=5 {
            for cols in rows..=7 {
                for _ in 0..20 {
                    let cost: Vec<f64> = (0..rows * cols).map(|_| next()).collect();
                    let a = assign(&cost, rows, cols);
                    let mut seen = a.clone();
                    seen.sort();
                    seen.dedup();
                    assert_eq!(seen.len(), rows, "a column used twice: {a:?}");
                    assert!(a.iter().all(|&c| c < cols));
                    let want = brute_force(&cost, rows, cols);
                    assert!(
                        (total(&cost, cols, &a) - want).abs() < 1e-9,
                        "{rows}x{cols}"
                    );
                }
            }
        }
    }

    #[test]
    fn non_finite_costs_are_avoided_not_looped_on() {
        let cost = [f64::NAN, 1.0, 2.0, f64::INFINITY];
        assert_eq!(assign(&cost, 2, 2), vec![1, 0]);
    }
}
