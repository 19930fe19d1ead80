use humanvib::human_model;

human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); }
        springs { k: body.z - floor.z; }
    }
}

fn main() {}
