use humanvib::human_model;

// A spring of zero stiffness is an element that does nothing: remove it instead.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; k_back = 0 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1 }
        supports { floor, backrest }
        bodies { body: point(m1) at (x1, z1); }
        springs {
            k: body.z - floor.z;
            k_back: body.x - backrest.x;
        }
    }
}

fn main() {}
