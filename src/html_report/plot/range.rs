//! The frequency range of a plot: `--from` and `--to`, each by default the data's or the
//! model's.

/// The frequency range of `--from` and `--to`, each by default the end of `default`
/// (`default_words` names it in the error): an error unless the lowest is below the
/// highest.
pub fn frequency_range(
    from: Option<f64>,
    to: Option<f64>,
    default: (f64, f64),
    default_words: &str,
) -> Result<(f64, f64), String> {
    let (lo, hi) = (from.unwrap_or(default.0), to.unwrap_or(default.1));
    if lo < hi {
        return Ok((lo, hi));
    }
    Err(match (from, to) {
        (Some(_), Some(_)) => format!("--from {lo} Hz must be below --to {hi} Hz"),
        (Some(_), None) => format!(
            "--from {lo} Hz must be below the highest frequency plotted, {hi} Hz ({default_words}; \
             give --to)"
        ),
        (None, Some(_)) => format!(
            "--to {hi} Hz must be above the lowest frequency plotted, {lo} Hz ({default_words}; \
             give --from)"
        ),
        (None, None) => format!("{default_words} has no width: give --from and --to"),
    })
}
