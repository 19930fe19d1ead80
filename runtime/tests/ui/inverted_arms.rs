use humanvib::human_model;

// The thesis's 11-DOF model with the arms as eqs. 4.5-4.6 print them, pointing up from the
// shoulder (centres at +l1/2 and +l2/2, elbow at +l1): an inverted double pendulum, whose
// equilibrium at th1 = th2 = 0 is unstable.
human_model! {
    model ArmsUp {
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
            shoulder: pin(th1, absolute) from upper_torso to upper_arms, centre (0 m, l1 / 2);
            elbow: pin(th2, absolute) from upper_arms at (0 m, l1) to lower_arms, centre (0 m, l2 / 2);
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

fn main() {}
