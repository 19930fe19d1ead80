//! The wording shared by the resolver's messages: the closest declared name ("did you
//! mean"), and a model's default public name.

use super::Resolver;

impl Resolver<'_> {
    /// "did you mean `x`?" for the declared name closest to `name`, if one is near
    /// ([`humanvib_core::names::closest`]).
    pub(super) fn suggest(&self, name: &str) -> Option<String> {
        humanvib_core::names::did_you_mean(name, self.names.keys().map(String::as_str))
    }

    /// "did you mean `x`?" for the parameter closest to `name`, if one is near.
    pub(super) fn suggest_parameter(&self, name: &str) -> Option<String> {
        humanvib_core::names::did_you_mean(name, self.params.iter().map(|p| p.id.name.as_str()))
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
