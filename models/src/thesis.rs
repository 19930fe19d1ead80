//! The source thesis's seated models (chapters 3 and 4), with its printed parameters.
//!
//! Masses (Table 3.7, with m4 = M3 + M4 + M5 + M6 + M7 = 14.76 kg for the lumped model, not
//! the printed 10.34 kg) and springs (Table 3.6). The back springs K4v, K4h act between the
//! upper torso and the fixed backrest (the printed stiffness matrix has no z1-z4 or x1-x4
//! coupling, whatever eq. 4.12 writes). In the multibody model the upper torso alone is
//! M3 = 10.395 kg and both arms hang from it as a double pendulum with absolute angles.

use humanvib::human_model;

human_model! {
    /// The thesis's 9-DOF lumped seated model with backrest (chapter 3): legs, pelvis,
    /// central torso, upper torso with the arms lumped in, and head, moving vertically and
    /// fore-and-aft on springs to the floor, the seat and the backrest.
    #[name = "thesis-9dof"]
    pub model Thesis9Dof {
        parameters {
            m1 = 18.13 kg;  m2 = 8.06 kg;  m3 = 9.70 kg;  m4 = 14.76 kg;  m5 = 2.80 kg;
            k1v = 209.86 kN/m;   k1h = 146.91 kN/m;
            k2v = 2140.37 kN/m;  k2h = 1599.42 kN/m;
            k21 = 327.28 kN/m;   k32 = 578.66 kN/m;   k42 = 714.77 kN/m;
            k43 = 456.04 kN/m;   k34 = 1306.99 kN/m;  k54 = 261.90 kN/m;
            k4v = 793.07 kN/m;   k4h = 2642.92 kN/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1, z2, x2, z3, x3, z4, x4, z5 }
        supports { seat, backrest, floor }
        bodies {
            legs: point(m1) at (x1, z1);
            pelvis: point(m2) at (x2, z2);
            central_torso: point(m3) at (x3, z3);
            upper_torso: point(m4) at (x4, z4);
            head: point(m5) at (0 m, z5);
        }
        springs {
            k1v: legs.z - floor.z;
            k1h: legs.x - floor.x;
            k2v: pelvis.z - seat.z;
            k2h: pelvis.x - seat.x;
            k21: pelvis.x - legs.x;
            k32: central_torso.z - pelvis.z;
            k42: upper_torso.z - pelvis.z;
            k43: upper_torso.z - central_torso.z;
            k34: central_torso.x - upper_torso.x;
            k54: head.z - upper_torso.z;
            k4v: upper_torso.z - backrest.z;
            k4h: upper_torso.x - backrest.x;
        }
    }
}

human_model! {
    /// The thesis's 11-DOF multibody seated model with backrest (chapter 4): the trunk of the
    /// 9-DOF model with the upper torso alone (10.395 kg) and both arms hanging from it as a
    /// double pendulum (shoulder angle th1, elbow angle th2, both measured from the vertical).
    #[name = "thesis-11dof"]
    pub model Thesis11Dof {
        parameters {
            m1 = 18.13 kg;  m2 = 8.06 kg;  m3 = 9.70 kg;  m4 = 10.395 kg;  m5 = 2.80 kg;
            m6 = 2.092 kg;  m7 = 2.276 kg;
            l1 = 31.2 cm;   l2 = 38.9 cm;
            k1v = 209.86 kN/m;   k1h = 146.91 kN/m;
            k2v = 2140.37 kN/m;  k2h = 1599.42 kN/m;
            k21 = 327.28 kN/m;   k32 = 578.66 kN/m;   k42 = 714.77 kN/m;
            k43 = 456.04 kN/m;   k34 = 1306.99 kN/m;  k54 = 261.90 kN/m;
            k4v = 793.07 kN/m;   k4h = 2642.92 kN/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1, z2, x2, z3, x3, z4, x4, z5, th1: angle, th2: angle }
        supports { seat, backrest, floor }
        bodies {
            legs: point(m1) at (x1, z1);
            pelvis: point(m2) at (x2, z2);
            central_torso: point(m3) at (x3, z3);
            upper_torso: point(m4) at (x4, z4);
            head: point(m5) at (0 m, z5);
            upper_arms: point(m6);
            lower_arms: point(m7);
        }
        joints {
            shoulder: pin(th1, absolute) from upper_torso to upper_arms, centre (0 m, -l1 / 2);
            elbow: pin(th2, absolute) from upper_arms at (0 m, -l1) to lower_arms, centre (0 m, -l2 / 2);
        }
        springs {
            k1v: legs.z - floor.z;
            k1h: legs.x - floor.x;
            k2v: pelvis.z - seat.z;
            k2h: pelvis.x - seat.x;
            k21: pelvis.x - legs.x;
            k32: central_torso.z - pelvis.z;
            k42: upper_torso.z - pelvis.z;
            k43: upper_torso.z - central_torso.z;
            k34: central_torso.x - upper_torso.x;
            k54: head.z - upper_torso.z;
            k4v: upper_torso.z - backrest.z;
            k4h: upper_torso.x - backrest.x;
        }
    }
}
