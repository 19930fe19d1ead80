//! The name closest to a misspelt one, for the "did you mean `k3`?" of every message that
//! refuses a name: the model compiler's, the runtime's and the command line's.

/// The candidate closest to `name` when one is near: at most a third of the shorter name's
/// characters (and at least one) differ (an edit is a character put in, taken out, replaced
/// or swapped with its neighbour), and fewer than all of `name`'s; or the candidate
/// is `name` with a suffix after `_` (`head_z` for `head`). Ties go to the one first in
/// alphabetical order.
///
/// ```
/// use humanvib_core::names::closest;
///
/// assert_eq!(closest("k33", ["k1", "k3", "m1"]), Some("k3"));
/// assert_eq!(closest("head", ["head_z", "pelvis_z"]), Some("head_z"));
/// assert_eq!(closest("torso", ["head_z", "pelvis_z"]), None);
/// assert_eq!(closest("x", ["y"]), None);
/// ```
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let mut best: Option<(usize, &'a str)> = None;
    for k in candidates {
        let d = strsim::osa_distance(k, name);
        let near =
            d <= 1.max(k.chars().count().min(name.chars().count()) / 3) && d < name.chars().count();
        // `head` for `head_z`, `phase` for `phase_deg`: the name without its suffix.
        let suffixed = k
            .strip_prefix(name)
            .is_some_and(|rest| rest.starts_with('_'));
        let near = near || (suffixed && !name.is_empty());
        if near && best.is_none_or(|b| (d, k) < b) {
            best = Some((d, k));
        }
    }
    best.map(|(_, k)| k)
}

/// `did you mean `k3`?` for the candidate [`closest`] to `name`, if one is near.
///
/// ```
/// use humanvib_core::names::did_you_mean;
///
/// assert_eq!(did_you_mean("k33", ["k1", "k3"]).as_deref(), Some("did you mean `k3`?"));
/// assert_eq!(did_you_mean("zzz", ["k1", "k3"]), None);
/// ```
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    closest(name, candidates).map(|k| format!("did you mean `{k}`?"))
}

/// ` (did you mean `k3`?)` after a refused name, or nothing when no candidate is near: for
/// a message that goes on to list the candidates.
///
/// ```
/// use humanvib_core::names::did_you_mean_aside;
///
/// assert_eq!(did_you_mean_aside("k33", ["k1", "k3"]), " (did you mean `k3`?)");
/// assert_eq!(did_you_mean_aside("zzz", ["k1", "k3"]), "");
/// ```
pub fn did_you_mean_aside<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    did_you_mean(name, candidates).map_or_else(String::new, |s| format!(" ({s})"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_edit_in_a_short_name_and_a_third_in_a_long_one() {
        assert_eq!(closest("k33", ["k3", "k21"]), Some("k3"));
        assert_eq!(closest("boddy", ["body", "bodies"]), Some("body"));
        assert_eq!(closest("pelvs_z", ["head_z", "pelvis_z"]), Some("pelvis_z"));
        // Three edits in a name of eight: too far.
        assert_eq!(closest("pelxyz_z", ["pelvis_z"]), None);
        // Every character differs: not a misspelling.
        assert_eq!(closest("a", ["b"]), None);
        assert_eq!(closest("k", ["k1"]), None);
        assert_eq!(closest("phase", ["phase_deg", "weight"]), Some("phase_deg"));
        assert_eq!(
            closest("upper", ["upper_torso_x", "upper_torso_z"]),
            Some("upper_torso_x")
        );
        assert_eq!(closest("k4", ["k5", "k3"]), Some("k3"));
        // Two characters swapped are one edit.
        assert_eq!(closest("seta", ["seat", "floor"]), Some("seat"));
    }
}
