//! A state of the equations of motion held as its five parts (coordinates, rates, support
//! displacements, their rates, their accelerations), and its view as a `MotionState`. The
//! engine's and the models' tests and benches include this one file.

#![allow(dead_code)]

use humanvib_core::motion::MotionState;

/// The state's parts: coordinates, rates, support displacements, rates, accelerations.
pub type Parts = [Vec<f64>; 5];

/// The parts of `x` as the state the equations of motion take.
pub fn view(x: &Parts) -> MotionState<'_> {
    MotionState {
        q: &x[0],
        qd: &x[1],
        u: &x[2],
        ud: &x[3],
        udd: &x[4],
    }
}
