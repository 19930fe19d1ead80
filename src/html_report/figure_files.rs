//! Every plot of a report as files of its own, in `figures/` in the report's directory: its
//! SVG, sized for a journal's single column, and the same as PDF.

use std::path::{Path, PathBuf};

use super::pdf::pdf;

/// The directory of the figure files, in the report's directory.
pub const DIR: &str = "figures";

/// One plot as a figure file: its name without extension, and its SVG document.
#[derive(Clone, Debug)]
pub struct FigureFile {
    /// The file name without extension ([`stem`]).
    pub stem: String,
    /// The SVG document ([`super::plot::figure_file`]).
    pub svg: String,
}

/// A file name from `parts` (the model's name, the quantity, ...): joined by `-`, with
/// spaces and every character other than letters, digits, `-`, `_` and `.` as `-`.
pub fn stem(parts: &[&str]) -> String {
    parts
        .iter()
        .filter(|p| !p.is_empty())
        .map(|p| {
            p.chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                        c
                    } else {
                        '-'
                    }
                })
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("-")
}

/// `stem`, or when `taken` has it, `stem-2`, `stem-3`, ...: the first that `taken` has not.
pub fn unique(stem: &str, taken: &[String]) -> String {
    let mut name = stem.to_string();
    let mut n = 1;
    while taken.contains(&name) {
        n += 1;
        name = format!("{stem}-{n}");
    }
    name
}

/// The files of `figures` under `dir`: `dir/figures/STEM.svg` and `STEM.pdf` for each (a
/// stem met before numbered `-2`, `-3`, ...), created in memory; the directory is
/// created.
pub fn files(dir: &Path, figures: &[FigureFile]) -> Result<Vec<(PathBuf, Vec<u8>)>, String> {
    let out = dir.join(DIR);
    let mut taken: Vec<String> = Vec::with_capacity(figures.len());
    let mut files = Vec::with_capacity(2 * figures.len());
    for figure in figures {
        let name = unique(&figure.stem, &taken);
        let pdf = pdf(&figure.svg).map_err(|e| format!("{name}.pdf: {e}"))?;
        files.push((
            out.join(format!("{name}.svg")),
            figure.svg.clone().into_bytes(),
        ));
        files.push((out.join(format!("{name}.pdf")), pdf));
        taken.push(name);
    }
    if !files.is_empty() {
        std::fs::create_dir_all(&out)
            .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stem_is_the_parts_joined_in_file_name_characters() {
        assert_eq!(
            stem(&["thesis-9dof", "apparent mass"]),
            "thesis-9dof-apparent-mass"
        );
        assert_eq!(stem(&["a/b", "head_z", "", "x:y"]), "a-b-head_z-x-y");
    }
}
