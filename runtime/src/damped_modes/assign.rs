//! The assignment of a group's state eigenvalues to its undamped modes: two slots per mode,
//! the participations' sum made largest (Hungarian method), then every conjugate pair
//! reunited in one mode.

/// One eigenvalue of the group with its participation in each of the group's modes and its
/// conjugate's index (`None` for a real eigenvalue).
pub(super) struct Entry {
    /// Participation in each mode of the group, summing to 1.
    pub weights: Vec<f64>,
    /// The index of its complex conjugate among the entries.
    pub partner: Option<usize>,
}

/// The mode (index into the group) of each entry: each mode receives exactly two entries,
/// a conjugate pair or two real ones. `entries.len()` is twice the number of modes.
pub(super) fn assign(entries: &[Entry]) -> Vec<usize> {
    let slots = entries.len();
    let cost: Vec<Vec<f64>> = entries
        .iter()
        .map(|e| (0..slots).map(|slot| -e.weights[slot / 2]).collect())
        .collect();
    let mut mode: Vec<usize> = hungarian(&cost).into_iter().map(|s| s / 2).collect();
    reunite(entries, &mut mode);
    mode
}

/// Moves conjugate halves together. For a pair `a` (in mode `i`) and `b` (in mode `j`) with
/// `c` the other entry of `i` and `d` that of `j`, either `b` and `c` or `a` and `d` change
/// places, whichever keeps the larger sum. Neither `c` nor `d` is half of a pair that is
/// together already, so every move makes one more pair whole: at most one move a pair.
fn reunite(entries: &[Entry], mode: &mut [usize]) {
    let other_in = |mode: &[usize], m: usize, not: usize| {
        (0..mode.len())
            .find(|&e| e != not && mode[e] == m)
            .expect("each mode has two entries")
    };
    while let Some(a) =
        (0..entries.len()).find(|&a| entries[a].partner.is_some_and(|b| mode[b] != mode[a]))
    {
        let b = entries[a].partner.expect("found with a partner");
        let (i, j) = (mode[a], mode[b]);
        let (c, d) = (other_in(mode, i, a), other_in(mode, j, b));
        let w = |e: usize, m: usize| entries[e].weights[m];
        let gain_bc = w(b, i) + w(c, j) - w(b, j) - w(c, i);
        let gain_ad = w(a, j) + w(d, i) - w(a, i) - w(d, j);
        if gain_bc >= gain_ad {
            mode.swap(b, c);
        } else {
            mode.swap(a, d);
        }
    }
}

/// The column of each row in the assignment of least total cost of a square cost matrix
/// (the Hungarian method with potentials, O(n^3)).
fn hungarian(cost: &[Vec<f64>]) -> Vec<usize> {
    let n = cost.len();
    // 1-based rows and columns; column 0 is the start of each augmenting path.
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let mut row_of = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    for row in 1..=n {
        row_of[0] = row;
        let mut col0 = 0;
        let mut min = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[col0] = true;
            let r = row_of[col0];
            let (mut delta, mut col1) = (f64::INFINITY, 0);
            for col in 1..=n {
                if used[col] {
                    continue;
                }
                let reduced = cost[r - 1][col - 1] - u[r] - v[col];
                if reduced < min[col] {
                    min[col] = reduced;
                    way[col] = col0;
                }
                if min[col] < delta {
                    delta = min[col];
                    col1 = col;
                }
            }
            for col in 0..=n {
                if used[col] {
                    u[row_of[col]] += delta;
                    v[col] -= delta;
                } else {
                    min[col] -= delta;
                }
            }
            col0 = col1;
            if row_of[col0] == 0 {
                break;
            }
        }
        while col0 != 0 {
            let col1 = way[col0];
            row_of[col0] = row_of[col1];
            col0 = col1;
        }
    }
    let mut col_of = vec![0; n];
    for col in 1..=n {
        col_of[row_of[col] - 1] = col - 1;
    }
    col_of
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every permutation's cost, the least found by trying them all.
    fn brute_force(cost: &[Vec<f64>]) -> f64 {
        fn go(cost: &[Vec<f64>], row: usize, used: &mut Vec<bool>) -> f64 {
            if row == cost.len() {
                return 0.0;
            }
            let mut best = f64::INFINITY;
            for col in 0..cost.len() {
                if !used[col] {
                    used[col] = true;
                    best = best.min(cost[row][col] + go(cost, row + 1, used));
                    used[col] = false;
                }
            }
            best
        }
        go(cost, 0, &mut vec![false; cost.len()])
    }

    #[test]
    fn hungarian_finds_the_least_cost_of_all_permutations() {
        // A small deterministic generator: the costs of 50 matrices of 1 to 6 rows.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for trial in 0..50 {
            let n = 1 + trial % 6;
            let cost: Vec<Vec<f64>> = (0..n).map(|_| (0..n).map(|_| next()).collect()).collect();
            let cols = hungarian(&cost);
            let mut seen = cols.clone();
            seen.sort_unstable();
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "a permutation");
            let total: f64 = cols.iter().enumerate().map(|(r, &c)| cost[r][c]).sum();
            assert!((total - brute_force(&cost)).abs() < 1e-12, "trial {trial}");
        }
    }

    #[test]
    fn a_conjugate_pair_split_by_the_sum_is_put_together() {
        // Two reals that each belong to one mode and a pair shared equally: the largest sum
        // (3) splits the pair; a valid assignment puts the pair in one mode (sum 2).
        let entries = [
            Entry {
                weights: vec![0.5, 0.5],
                partner: Some(1),
            },
            Entry {
                weights: vec![0.5, 0.5],
                partner: Some(0),
            },
            Entry {
                weights: vec![1.0, 0.0],
                partner: None,
            },
            Entry {
                weights: vec![0.0, 1.0],
                partner: None,
            },
        ];
        let mode = assign(&entries);
        assert_eq!(mode[0], mode[1], "{mode:?}");
        assert_eq!(mode[2], mode[3], "{mode:?}");
        assert_ne!(mode[0], mode[2], "{mode:?}");
    }
}
