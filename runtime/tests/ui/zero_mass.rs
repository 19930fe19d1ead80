use humanvib::human_model;

// A body without mass: its element would do nothing.
human_model! {
    model Bouncer {
        parameters { k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(0 kg) at (0 m, z1); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
