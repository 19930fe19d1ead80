use humanvib::human_model;

// A slider's direction is a pair of pure numbers.
human_model! {
    model Arm {
        parameters { m4 = 10 kg; m6 = 2 kg; l1 = 31.2 cm; k4 = 800 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z4, s }
        supports { seat }
        bodies { torso: point(m4) at (0 m, z4); arm: point(m6); }
        joints { shoulder: slider(s) from torso along (0 m, 1 m) to arm; }
        springs { k4: torso.z - seat.z; }
    }
}

fn main() {}
