//! `--axis`: the direction of the support motion.

use clap::ValueEnum;
use humanvib::response::Axis;

/// A direction of support motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AxisArg {
    /// Horizontal, fore-and-aft
    X,
    /// Vertical
    Z,
}

impl From<AxisArg> for Axis {
    fn from(a: AxisArg) -> Axis {
        match a {
            AxisArg::X => Axis::X,
            AxisArg::Z => Axis::Z,
        }
    }
}
