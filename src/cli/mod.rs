//! What the subcommands' options share: the model a command works on and the supports that
//! move it (`model.rs`), `--json` (`format.rs`), the direction of the support motion
//! (`axis.rs`), `--damping` (`damping.rs`), the quantity of a frequency response
//! (`quantity.rs`), the spectrum of a random input and the band integrated (`spectrum.rs`), the subject of the anthropometric commands (`subject.rs`), the plot
//! options of `report` and `fit --report` (`plot.rs`), and the numbers given on the
//! command line (`values.rs`). Each command's own options, their help
//! texts and its JSON are in its file under `commands/`; nothing here imports a command.

pub mod axis;
pub mod damping;
pub mod format;
pub mod model;
pub mod plot;
pub mod quantity;
pub mod spectrum;
pub mod subject;
pub mod values;
