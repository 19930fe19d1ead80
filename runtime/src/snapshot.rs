//! A model's matrices as stable text, for snapshot tests (`insta::assert_snapshot!`): a
//! change to a model file or to a model's parameters then shows up as a reviewed diff of
//! named, unit-labelled numbers.
//!
//! The text names the model, its coordinates (with their units), its support variables and
//! its outputs, then prints M, K, C, the support couplings Mu, Ku, Cu, the supports' own
//! blocks Muu, Kuu, Cuu and the output gradients Yq, Yu as tables with named rows and
//! columns. Each number is printed to 10 significant digits in its shortest form (`8`,
//! `-20000`, `0.001`), and an entry below 1e-12 of its matrix's largest is printed `0`, so
//! the text does not change with the last bits of floating-point rounding (another
//! platform, another order of operations), only with the model.
//!
//! ```
//! use humanvib::{human_model, Model};
//! use humanvib::snapshot::matrices_text;
//!
//! human_model! {
//!     #[name = "one-mass"]
//!     pub model OneMass {
//!         parameters { m = 55 kg; k = 60 kN/m; }
//!         coordinates { z }
//!         supports { seat }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - seat.z; }
//!     }
//! }
//!
//! let text = matrices_text(&OneMass.linear_system());
//! assert!(text.starts_with("model one-mass\ncoordinates: z [m]\n"));
//! // K: 60 kN/m on z, and -k coupling z to the seat's vertical motion.
//! assert!(text.contains("\nK (N/m)\n         z\n  z  60000\n"));
//! assert!(text.contains("\nKu (N/m)\n     seat.x  seat.z\n  z       0  -60000\n"));
//! // In a user crate's test: insta::assert_snapshot!(text);
//! ```

use std::fmt::Write as _;

use crate::{CoordinateKind, LinearSystem};
use nalgebra::DMatrix;

/// What the entries of a matrix are, for their units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixFamily {
    /// Inertia: `M`, `Mu`, `Muu`.
    Mass,
    /// Stiffness: `K`, `Ku`, `Kuu`.
    Stiffness,
    /// Damping: `C`, `Cu`, `Cuu`.
    Damping,
}

impl MatrixFamily {
    /// The SI unit of an entry between a row and a column of these kinds (support variables
    /// are lengths), by the number of angles among the two: kg, kg\*m, kg\*m^2 for mass;
    /// N/m, N/rad, N\*m/rad for stiffness; N\*s/m, N\*s/rad, N\*m\*s/rad for damping.
    ///
    /// ```
    /// use humanvib::CoordinateKind::{Angle, Length};
    /// use humanvib::snapshot::MatrixFamily;
    ///
    /// assert_eq!(MatrixFamily::Mass.unit(Angle, Angle), "kg*m^2");
    /// assert_eq!(MatrixFamily::Stiffness.unit(Length, Angle), "N/rad");
    /// ```
    pub fn unit(self, row: CoordinateKind, column: CoordinateKind) -> &'static str {
        let angles = [row, column]
            .iter()
            .filter(|k| **k == CoordinateKind::Angle)
            .count();
        self.units()[angles]
    }

    /// The units of an entry between two lengths, a length and an angle, two angles.
    fn units(self) -> [&'static str; 3] {
        match self {
            MatrixFamily::Mass => ["kg", "kg*m", "kg*m^2"],
            MatrixFamily::Stiffness => ["N/m", "N/rad", "N*m/rad"],
            MatrixFamily::Damping => ["N*s/m", "N*s/rad", "N*m*s/rad"],
        }
    }
}

/// The stable text of `system`'s matrices (see the [module](self) for what it holds).
pub fn matrices_text(system: &LinearSystem) -> String {
    let info = &system.info;
    let coordinates: Vec<String> = info.coordinates.iter().map(|c| c.to_string()).collect();
    let variables: Vec<String> = info
        .supports
        .iter()
        .flat_map(|s| [format!("{s}.x"), format!("{s}.z")])
        .collect();
    let outputs: Vec<String> = info.outputs.iter().map(|o| o.to_string()).collect();
    let mut s = String::new();
    let _ = writeln!(s, "model {}", info.name);
    let labelled: Vec<String> = info
        .coordinates
        .iter()
        .zip(info.kinds.iter())
        .map(|(c, k)| format!("{c} [{}]", k.unit()))
        .collect();
    let _ = writeln!(s, "coordinates: {}", labelled.join(", "));
    let _ = writeln!(s, "support variables [m]: {}", or_none(&variables));
    let _ = writeln!(s, "outputs: {}", or_none(&outputs));
    let angles = info.kinds.contains(&CoordinateKind::Angle);
    let families = [
        (MatrixFamily::Mass, ["M", "Mu", "Muu"]),
        (MatrixFamily::Stiffness, ["K", "Ku", "Kuu"]),
        (MatrixFamily::Damping, ["C", "Cu", "Cuu"]),
    ];
    let m = &system.matrices;
    let blocks = [
        [&m.mass, &m.support_mass, &m.support_mass_uu],
        [&m.stiffness, &m.support_stiffness, &m.support_stiffness_uu],
        [&m.damping, &m.support_damping, &m.support_damping_uu],
    ];
    for ((family, names), [square, coupling, own]) in families.iter().zip(blocks) {
        let units = family.units();
        // The units that can occur: an angle among the coordinates adds one, two for a
        // square block; the support block has lengths only.
        let square_units = &units[..if angles { 3 } else { 1 }];
        let coupling_units = &units[..if angles { 2 } else { 1 }];
        table(
            &mut s,
            names[0],
            square_units,
            square,
            &coordinates,
            &coordinates,
        );
        table(
            &mut s,
            names[1],
            coupling_units,
            coupling,
            &coordinates,
            &variables,
        );
        table(&mut s, names[2], &units[..1], own, &variables, &variables);
    }
    let gradient = ["output per coordinate unit"];
    table(
        &mut s,
        "Yq",
        &gradient,
        &m.output_coordinates,
        &outputs,
        &coordinates,
    );
    let gradient = ["output per m"];
    table(
        &mut s,
        "Yu",
        &gradient,
        &m.output_supports,
        &outputs,
        &variables,
    );
    s
}

/// The names joined by `, `, or `none`.
fn or_none(names: &[String]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

/// Appends an empty line, `NAME (UNITS)`, then the table of `m` with its row and column
/// names, columns right-aligned; an empty matrix is `NAME: none`.
fn table(
    s: &mut String,
    name: &str,
    units: &[&str],
    m: &DMatrix<f64>,
    rows: &[String],
    columns: &[String],
) {
    s.push('\n');
    if m.is_empty() {
        let _ = writeln!(s, "{name}: none");
        return;
    }
    let _ = writeln!(s, "{name} ({})", units.join(", "));
    let largest = m.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let cells: Vec<Vec<String>> = (0..m.nrows())
        .map(|r| (0..m.ncols()).map(|c| number(m[(r, c)], largest)).collect())
        .collect();
    let label_width = rows.iter().map(|r| r.chars().count()).max().unwrap_or(0);
    let widths: Vec<usize> = (0..m.ncols())
        .map(|c| {
            cells
                .iter()
                .map(|row| row[c].len())
                .chain([columns[c].chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut line = format!("  {:label_width$}", "");
    for (c, column) in columns.iter().enumerate() {
        let _ = write!(line, "  {column:>width$}", width = widths[c]);
    }
    let _ = writeln!(s, "{}", line.trim_end());
    for (r, row) in rows.iter().enumerate() {
        let mut line = format!("  {row:<label_width$}");
        for (c, cell) in cells[r].iter().enumerate() {
            let _ = write!(line, "  {cell:>width$}", width = widths[c]);
        }
        let _ = writeln!(s, "{line}");
    }
}

/// `x` to 10 significant digits in its shortest form; `0` below 1e-12 of `largest` (and
/// never `-0`); `NaN`, `inf` as Rust prints them.
fn number(x: f64, largest: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x.abs() <= 1e-12 * largest || x == 0.0 {
        return "0".into();
    }
    let rounded: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    rounded.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_rounded_and_noise_is_zero() {
        assert_eq!(number(8.0, 8.0), "8");
        assert_eq!(number(-20000.0, 8e4), "-20000");
        assert_eq!(number(0.000_999_999_999_999_889_9, 1.0), "0.001");
        assert_eq!(number(1e-17, 1.0), "0");
        assert_eq!(number(-0.0, 1.0), "0");
        assert_eq!(number(1.0 / 3.0, 1.0), "0.3333333333");
        assert_eq!(number(f64::NAN, 1.0), "NaN");
    }
}
