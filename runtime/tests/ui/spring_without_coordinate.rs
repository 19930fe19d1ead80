use humanvib::human_model;

// `k_mat` acts between two supports: no coordinate stretches it.
human_model! {
    model Bouncer {
        parameters { m1 = 70 kg; k = 35 kN/m; k_mat = 10 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { seat, floor }
        bodies { body: point(m1) at (0 m, z1); }
        springs {
            k: body.z - seat.z;
            k_mat: seat.z - floor.z;
        }
    }
}

fn main() {}
