use humanvib::human_model;

// The head has neither `at` nor a joint.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; m5 = 3 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); head: point(m5); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
