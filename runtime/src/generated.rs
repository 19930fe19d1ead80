//! What a `human_model!` model is to the runtime besides a [`Model`]: its parameter struct,
//! and the place its declaration's run-time compilation is kept (once per process), through
//! which its sensitivities and fits take it as a model file
//! ([`Parametric`](crate::sensitivity::Parametric)).

use crate::{Model, ParameterValues};

/// A `human_model!` model: generated code implements it (not part of the public API).
pub trait Generated: Model {
    /// The model's parameter struct, `NameParams`.
    type Params: ParameterValues + Default;
    /// Where the model's declaration compiled at run time is kept.
    fn recompiled(&self) -> &'static Recompiled;
}

/// A generated model's declaration compiled at run time, once, when a sensitivity or a fit
/// first needs it (nothing without the feature `model-files`).
#[derive(Debug, Default)]
pub struct Recompiled {
    #[cfg(feature = "model-files")]
    cell: std::sync::OnceLock<Result<crate::model_file::FileModel, String>>,
}

impl Recompiled {
    /// Nothing compiled yet.
    pub const fn new() -> Self {
        Recompiled {
            #[cfg(feature = "model-files")]
            cell: std::sync::OnceLock::new(),
        }
    }

    /// The model `model` compiled from its declaration's text, the first call compiling it,
    /// or the compiler's message.
    #[cfg(feature = "model-files")]
    pub(crate) fn get(&self, model: &dyn Model) -> Result<&crate::model_file::FileModel, &str> {
        self.cell
            .get_or_init(|| crate::model_file::of_model(model).map_err(|e| e.to_string()))
            .as_ref()
            .map_err(String::as_str)
    }
}
