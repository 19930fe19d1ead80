use humanvib::human_model;

// A body is placed relative to another with a joint, not with `at`.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, z2 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); head: point(3 kg) at (0 m, body.z + z2); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
