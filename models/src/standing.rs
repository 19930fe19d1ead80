//! The source thesis's 15-segment standing body (Fig. 3.1 and Table 3.4, after Nigam and
//! Malik), compiled from the model file `examples/models/standing-15seg.hvm`.
//!
//! Head, neck, upper, central and lower torso form a chain; each upper arm hangs from the
//! upper torso and carries its lower arm; each upper leg hangs from the lower torso and
//! carries its lower leg; the feet stand on the floor (the model's one support) and move
//! with it. The 14 springs are Table 3.4's joint springs, each between the two segments of
//! its joint (K1 head-neck, K2 neck-upper torso, K3 upper-central torso, K4/K5 shoulders,
//! K6/K7 elbows, K8 central-lower torso, K9/K10 hips, K11/K12 knees, K13/K14 ankles).
//! Parameters `m1` ... `m15` are Table 3.2's segment masses M1 ... M15, `k1v` ... `k14v`
//! and `k1h` ... `k14h` Table 3.4's vertical and horizontal joint springs (not Table 3.6's
//! model springs of the seated family, which share some names). `docs/models.md` has the
//! picture.
//!
//! [`Standing15Seg`] (`standing-15seg`) moves vertically: 13 coordinates on the vertical
//! springs. [`Standing15SegPlanar`] (`standing-15seg-planar`) adds the fore-and-aft motion
//! on the horizontal springs; the springs are axis-aligned, so its frequencies are the
//! vertical model's and the fore-and-aft chain's together.
//!
//! ```
//! use humanvib::Model;
//! use humanvib_models::standing::Standing15Seg;
//!
//! assert_eq!(Standing15Seg.info().name, "standing-15seg");
//! assert_eq!(Standing15Seg.info().dof(), 13);
//! // The feet ride on the floor: their masses load the floor, not the modes.
//! assert_eq!(Standing15Seg::MASS[(0, 0)], 2.247);
//! ```

use humanvib::human_model;

// Written once, in the model file that `humanvib modes FILE` also reads.
human_model!(file = "../examples/models/standing-15seg.hvm");
