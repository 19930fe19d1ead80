//! The wording shared by the resolver's messages: the closest declared name ("did you
//! mean"), and a model's default public name.

use super::Resolver;

impl Resolver<'_> {
    /// "did you mean `x`?" for the declared name closest to `name`, if one is near: at most
    /// a third of the shorter name's characters (and at least one) differ, and fewer than
    /// all of `name`'s.
    pub(super) fn suggest(&self, name: &str) -> Option<String> {
        let best = self
            .names
            .keys()
            .map(|k| (strsim::levenshtein(k, name), k))
            .filter(|(d, k)| *d <= 1.max(k.len().min(name.len()) / 3) && *d < name.len())
            .min();
        best.map(|(_, k)| format!("did you mean `{k}`?"))
    }
}

/// `Seated11Dof` -> `seated11-dof`: a hyphen before each capital but the first, all lower
/// case.
pub fn kebab(s: &str) -> String {
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if ch.is_uppercase() {
            if i > 0 {
                out.push('-');
            }
            out.extend(ch.to_lowercase());
        } else {
            out.push(ch);
        }
    }
    out
}
