use humanvib::human_model;

// An arm held out horizontally from the upper torso, with nothing to hold it there: gravity
// pulls it down with a moment m6 g l1/2 = 2.092 kg * 9.81 m/s^2 * 0.156 m = 3.20 N*m.
human_model! {
    model HorizontalArm {
        parameters {
            m4 = 10.395 kg;  m6 = 2.092 kg;  l1 = 31.2 cm;
            k4v = 793.07 kN/m;  k4h = 2642.92 kN/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z4, x4, th1: angle }
        supports { backrest }
        bodies {
            upper_torso: point(m4) at (x4, z4);
            upper_arms: point(m6);
        }
        joints {
            shoulder: pin(th1, absolute) from upper_torso to upper_arms, centre (l1 / 2, 0 m);
        }
        springs {
            k4v: upper_torso.z - backrest.z;
            k4h: upper_torso.x - backrest.x;
        }
    }
}

fn main() {}
