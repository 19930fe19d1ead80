//! `--damping`: the damping of a linear response, as given and as the runtime's choice.

use humanvib::response::Damping;

/// A `--damping` value: the text as given and the runtime's choice it means.
#[derive(Clone, Debug, PartialEq)]
pub struct DampingArg {
    /// The text given, e.g. `modal:0.2`.
    pub text: String,
    /// What it means.
    pub damping: Damping,
}

impl DampingArg {
    /// What the damping is for `model`, in words: the model's own dampers by name (or that
    /// it has none) for `none`, else the value as given.
    pub fn label(&self, model: &dyn humanvib::Model) -> String {
        if self.damping != Damping::Model {
            return self.text.clone();
        }
        crate::model_text::own_damping_words(model)
    }
}

/// Parses `--damping`: `none` is the model's own dampers (none in the thesis's models),
/// `rayleigh:ALPHA,BETA` and `modal:ZETA` (or one ratio per mode, `modal:Z1,Z2,...`)
/// replace them.
pub fn parse_damping(text: &str) -> Result<DampingArg, String> {
    let trimmed = text.trim();
    // `zero` (no damping at all, the model's own dampers removed) is the runtime's, not a
    // choice of the command line.
    let damping = match trimmed.parse::<Damping>() {
        Ok(Damping::Zero) | Err(_) => {
            return Err(
                "expected `none` (the model's own dampers), `rayleigh:ALPHA,BETA` or \
                 `modal:ZETA`"
                    .to_string(),
            );
        }
        Ok(d) => d,
    };
    Ok(DampingArg {
        text: trimmed.to_string(),
        damping,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn none_damping_keeps_the_model_dampers() {
        assert_eq!(parse_damping("none").unwrap().damping, Damping::Model);
        assert_eq!(
            parse_damping("modal:0.2").unwrap().damping,
            Damping::Modal(0.2)
        );
        assert!(parse_damping("foo").is_err());
        assert!(parse_damping("zero").is_err());
    }
}
