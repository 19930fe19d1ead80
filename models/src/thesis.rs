//! The source thesis's seated models (chapters 3 and 4) as one family, compiled from the
//! model file `examples/models/thesis-seated.hvm`.
//!
//! Options: `arms` (lumped into the upper torso, or a double pendulum hanging from it) and
//! `backrest` (with, or without). Masses are Table 3.7's, with m4 = M3 + M4 + M5 + M6 + M7 =
//! 14.76 kg for the lumped arms (not the printed 10.34 kg) and the upper torso alone,
//! M3 = 10.395 kg, when the arms are their own bodies (not Table 4.3's 14.76 kg). Springs are
//! Table 3.6's; the back springs K4v, K4h act between the upper torso and the fixed backrest
//! (the printed stiffness matrix has no z1-z4 or x1-x4 coupling, whatever eq. 4.12 writes),
//! and their values are S8v, S8h, whatever the table's formula column says.
//!
//! Without a backrest, the upper and central torso would float fore-and-aft (x3 and x4 are
//! held only by each other and by the backrest). The chain is closed through the lower
//! torso, with Table 3.4's central-to-lower-torso horizontal joint stiffness
//! K8h = 996.42 kN/m between x3 and x2: the same joint whose vertical stiffness K8v is the
//! model's k32.
//!
//! Damping. The thesis's models are undamped (its chapter 7 asks for damping). The `damped`
//! variants add a damper beside every spring with c = beta k (stiffness-proportional, hence
//! classical damping): beta = 2 zeta / omega_1 = 3.7186 ms gives zeta = 0.2 at the
//! fundamental vertical mode (17.12 Hz) and zeta_i = 0.2 f_i / 17.12 Hz at the others. The
//! arms' pendulum modes have no spring and stay undamped. This is an assumption of ours, not
//! a measured property: use the run-time damping options for other choices.

use humanvib::human_model;

// The model is written once, in the model file that `humanvib modes FILE` also reads.
human_model!(file = "../examples/models/thesis-seated.hvm");
