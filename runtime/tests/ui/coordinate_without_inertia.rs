use humanvib::human_model;

// `x1` appears in a spring's stretch but places no body: nothing moves with it.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; kz = 35 kN/m; kx = 20 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1 }
        supports { floor }
        bodies { body: point(m1) at (0 m, z1); }
        springs {
            kz: body.z - floor.z;
            kx: x1 - floor.x;
        }
    }
}

fn main() {}
