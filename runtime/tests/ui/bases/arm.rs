use humanvib::human_model;

human_model! {
    model Arm {
        parameters { m4 = 10 kg; m6 = 2 kg; l1 = 31.2 cm; k4 = 800 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z4, th1: angle }
        supports { seat }
        bodies { torso: point(m4) at (0 m, z4); arm: point(m6); }
        joints { shoulder: pin(th1) from torso to arm, centre (0 m, -l1 / 2); }
        springs { k4: torso.z - seat.z; }
    }
}

fn main() {}
