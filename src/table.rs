//! The mode-shape table: rows are coordinates, columns are modes, wrapped into blocks of
//! columns that fit the width.

use humanvib::modal::Modes;

use crate::text::fixed3;

/// Label of the header row holding the mode numbers.
const MODE_LABEL: &str = "mode";
/// Label of the header row holding the natural frequencies.
const FREQUENCY_LABEL: &str = "f (Hz)";
/// Blank columns before each cell.
const GAP: usize = 2;

/// The lines of the table of `modes`' unit-max shapes (3 decimals, fixed width), one row per
/// entry of `row_labels`, each line starting with `indent` and at most `width` columns wide
/// (unless even one mode column does not fit). Columns are headed by the mode number,
/// counted from one, and the frequency in Hz; when they do not all fit, they are split into
/// blocks of about equal size, separated by an empty line.
pub fn mode_table(row_labels: &[String], modes: &Modes, indent: &str, width: usize) -> Vec<String> {
    let numbers: Vec<String> = (1..=modes.len()).map(|i| i.to_string()).collect();
    let frequencies: Vec<String> = modes.frequencies_hz().into_iter().map(fixed3).collect();
    let cells: Vec<Vec<String>> = (0..row_labels.len())
        .map(|row| {
            modes
                .modes
                .iter()
                .map(|m| {
                    m.unit_shape
                        .get(row)
                        .map_or_else(String::new, |&x| fixed3(x))
                })
                .collect()
        })
        .collect();

    let label_width = row_labels
        .iter()
        .map(|l| l.chars().count())
        .chain([MODE_LABEL.len(), FREQUENCY_LABEL.len()])
        .max()
        .unwrap_or(0);
    let cell_width = GAP
        + numbers
            .iter()
            .chain(&frequencies)
            .chain(cells.iter().flatten())
            .map(String::len)
            .max()
            .unwrap_or(0);
    let room = width.saturating_sub(indent.chars().count() + label_width);
    let per_block = block_size(modes.len(), (room / cell_width).max(1));

    let mut lines = Vec::new();
    for start in (0..modes.len()).step_by(per_block) {
        let end = (start + per_block).min(modes.len());
        if start > 0 {
            lines.push(String::new());
        }
        let mut push_row = |label: &str, row: &[String]| {
            let mut line = format!("{indent}{label:<label_width$}");
            for cell in &row[start..end] {
                line.push_str(&format!("{cell:>cell_width$}"));
            }
            lines.push(line);
        };
        push_row(MODE_LABEL, &numbers);
        push_row(FREQUENCY_LABEL, &frequencies);
        for (label, row) in row_labels.iter().zip(&cells) {
            push_row(label, row);
        }
    }
    lines
}

/// Columns per block for `n` columns with at most `max` per block: as few blocks as
/// possible, of about equal size (11 columns, 10 at most: 6 and 5, not 10 and 1).
fn block_size(n: usize, max: usize) -> usize {
    let max = max.max(1);
    let blocks = n.div_ceil(max).max(1);
    n.div_ceil(blocks).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use humanvib::modal::solve;
    use nalgebra::DMatrix;

    /// Three uncoupled unit masses on springs 1, 4 and 9 N/m: ω = 1, 2, 3 rad/s.
    fn three_modes() -> Modes {
        let mass = DMatrix::identity(3, 3);
        let stiffness = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![9.0, 1.0, 4.0]));
        solve(&mass, &stiffness).expect("solvable")
    }

    fn labels() -> Vec<String> {
        ["a [m]", "b [m]", "c [rad]"].map(String::from).to_vec()
    }

    #[test]
    fn block_sizes_are_balanced() {
        assert_eq!(block_size(11, 10), 6);
        assert_eq!(block_size(9, 10), 9);
        assert_eq!(block_size(20, 10), 10);
        assert_eq!(block_size(21, 10), 7);
        assert_eq!(block_size(0, 10), 1);
        assert_eq!(block_size(3, 0), 1);
    }

    #[test]
    fn one_block_when_it_fits() {
        let lines = mode_table(&labels(), &three_modes(), "  ", 100);
        assert_eq!(lines.len(), 5);
        assert!(lines[0].starts_with("  mode"));
        let f = 1.0 / std::f64::consts::TAU;
        let expected = format!(
            "  {:<7}{:>7.3}{:>7.3}{:>7.3}",
            "f (Hz)",
            f,
            2.0 * f,
            3.0 * f
        );
        assert_eq!(lines[1], expected);
        // The slowest mode moves b alone, the next c alone, the fastest a alone.
        assert_eq!(lines[2], "  a [m]    0.000  0.000  1.000");
        assert_eq!(lines[3], "  b [m]    1.000  0.000  0.000");
        assert_eq!(lines[4], "  c [rad]  0.000  1.000  0.000");
    }

    #[test]
    fn blocks_when_narrow_and_every_line_fits() {
        let width = 9 + 7 * 2;
        let lines = mode_table(&labels(), &three_modes(), "  ", width);
        // 2 columns fit; 3 columns make 2 blocks of 2 and 1, with an empty line between.
        assert_eq!(lines.len(), 11);
        assert_eq!(lines[5], "");
        assert!(lines[6].ends_with('3'));
        assert!(lines.iter().all(|l| l.len() <= width), "{lines:#?}");
    }
}
